#include "text_output.hpp"

#include <algorithm>
#include <cmath>

#include "puma560/output/number_format.hpp"

namespace puma::cli {

std::string number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "+inf" : "-inf";
  x = without_negative_zero(x);
  return (std::signbit(x) ? "" : "+") + round_trip(x);  // printf's "%+.17g"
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
