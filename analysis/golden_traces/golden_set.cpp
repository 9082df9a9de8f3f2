#include "golden_set.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "puma560/output/number_format.hpp"

namespace puma::golden {

int column(const GoldenSet& s, const std::string& signal) {
  for (std::size_t i = 0; i < s.signals.size(); ++i)
    if (s.signals[i] == signal) return static_cast<int>(i);
  throw std::invalid_argument(s.name + ": no signal '" + signal + "'");
}

bool is_trace(const GoldenSet& s) { return !s.signals.empty() && s.signals[0] == "t_s"; }

int window_of(const GoldenSet& s, std::size_t row, double window_s) {
  if (!is_trace(s)) return 0;
  return static_cast<int>(std::floor(s.rows[row][0] / window_s + 1e-9));
}

int window_count(const GoldenSet& s, double window_s) {
  int n = 1;
  for (std::size_t r = 0; r < s.rows.size(); ++r) n = std::max(n, window_of(s, r, window_s) + 1);
  return n;
}

namespace {

double parse_field(const std::string& f, const std::string& where) {
  double v = 0;
  const char* end = f.data() + f.size();
  const auto res = std::from_chars(f.data(), end, v);
  if (res.ec != std::errc() || res.ptr != end || !std::isfinite(v))
    throw std::invalid_argument(where + ": '" + f + "' is not a finite number");
  return v;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string f;
  std::istringstream in(line);
  while (std::getline(in, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

std::string to_csv(const GoldenSet& s) {
  std::string out;
  for (const auto& [k, v] : s.provenance) {
    out += "# ";
    out += k;
    out += ": ";
    out += v;
    out += "\n";
  }
  out += "# status: " + s.status + "\n";
  out += "# end_time_s: " + round_trip(without_negative_zero(s.end_time_s)) + "\n";
  for (std::size_t i = 0; i < s.signals.size(); ++i) out += (i ? "," : "") + s.signals[i];
  out += "\n";
  for (const std::vector<double>& row : s.rows) {
    for (std::size_t i = 0; i < row.size(); ++i)
      out += (i ? "," : "") + round_trip(without_negative_zero(row[i]));
    out += "\n";
  }
  return out;
}

GoldenSet parse_csv(const std::string& text, const std::string& name, const std::string& origin) {
  // As for the JSON data files (lib/puma560/io/strict_json.hpp): a NUL byte, a repeated "# key:"
  // and a repeated column name are errors (else the last "# status:" or the first of two equal
  // columns would silently win).
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
    throw std::invalid_argument(origin + ": a NUL byte at byte " + std::to_string(nul) +
                                " (not a text file)");
  GoldenSet s;
  s.name = name;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  bool have_end = false;
  std::map<std::string, int> header_line;  // "# key:" -> the line it is on
  while (std::getline(in, line)) {
    ++n;
    const std::string where = origin + ":" + std::to_string(n);
    if (line.empty()) continue;
    if (line[0] == '#') {
      const std::size_t colon = line.find(": ");
      if (line.size() < 3 || line[1] != ' ' || colon == std::string::npos)
        throw std::invalid_argument(where + ": expected '# key: value'");
      const std::string key = line.substr(2, colon - 2), value = line.substr(colon + 2);
      if (const auto [it, added] = header_line.emplace(key, n); !added)
        throw std::invalid_argument(where + ": '# " + key + ":' given twice (first on line " +
                                    std::to_string(it->second) + ")");
      if (key == "status") {
        s.status = value;
      } else if (key == "end_time_s") {
        s.end_time_s = parse_field(value, where);
        have_end = true;
      } else {
        s.provenance.emplace_back(key, value);
      }
      continue;
    }
    if (s.signals.empty()) {
      s.signals = split(line);
      std::set<std::string> seen;
      for (const std::string& sig : s.signals) {
        if (sig.empty()) throw std::invalid_argument(where + ": empty column name");
        if (!seen.insert(sig).second)
          throw std::invalid_argument(where + ": column '" + sig + "' given twice");
      }
      continue;
    }
    const std::vector<std::string> f = split(line);
    if (f.size() != s.signals.size())
      throw std::invalid_argument(where + ": " + std::to_string(f.size()) +
                                  " fields, the header has " + std::to_string(s.signals.size()));
    std::vector<double> row;
    row.reserve(f.size());
    for (const std::string& x : f) row.push_back(parse_field(x, where));
    s.rows.push_back(std::move(row));
  }
  if (s.signals.empty()) throw std::invalid_argument(origin + ": no header line");
  if (s.rows.empty()) throw std::invalid_argument(origin + ": no data rows");
  if (!have_end) throw std::invalid_argument(origin + ": no '# end_time_s:' line");
  return s;
}

}  // namespace puma::golden
