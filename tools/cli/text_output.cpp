#include "text_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace puma::cli {

std::string number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "+inf" : "-inf";
  if (x == 0) x = 0;  // no "-0"
  char buf[40];
  std::snprintf(buf, sizeof buf, "%+.17g", x);
  return buf;
}

std::string number_row(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::string entry = number(v[i]);
    if (i + 1 < v.size()) entry.resize(std::max<std::size_t>(entry.size(), kNumberWidth), ' ');
    s += (i ? " " : "") + entry;
  }
  return s;
}

}  // namespace puma::cli
