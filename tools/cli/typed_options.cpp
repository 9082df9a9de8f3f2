#include "typed_options.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "puma560/output/printable.hpp"

namespace puma::cli {

namespace {

// An argument echoed in a message, its control characters escaped (output/printable.hpp).
std::string in_quotes(const std::string& s) { return "'" + printable(s) + "'"; }

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && is_space(s[b])) ++b;
  while (e > b && is_space(s[e - 1])) --e;
  return s.substr(b, e - b);
}

// Parses the whole of `token` as a double. Accepts an optional leading '+'. Returns nullopt
// for garbage (including trailing characters) and for values out of double range.
std::optional<double> to_double(const std::string& token) {
  std::string t = token;
  if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') t.erase(0, 1);
  double x = 0;
  const char* first = t.data();
  const char* last = t.data() + t.size();
  const auto [ptr, ec] = std::from_chars(first, last, x, std::chars_format::general);
  if (ec != std::errc() || ptr != last || t.empty()) return std::nullopt;
  return x;
}

}  // namespace

std::vector<double> parse_numbers(const std::string& text, std::size_t count,
                                  const std::string& option) {
  // Entries are separated by commas (an empty entry between two commas is an error) and,
  // inside a comma-separated field, by whitespace.
  std::vector<std::string> tokens;
  std::size_t start = 0;
  const std::string all = trim(text);
  if (all.empty())
    throw UsageError(option + ": expected " + std::to_string(count) + " numbers, got none");
  while (true) {
    const std::size_t comma = all.find(',', start);
    const std::string field =
        trim(all.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (field.empty())
      throw UsageError(option + ": empty entry in " + in_quotes(text) +
                       " (separate numbers by one comma or by spaces)");
    std::istringstream words(field);
    std::string w;
    while (words >> w) tokens.push_back(w);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::vector<double> values;
  for (std::size_t k = 0; k < tokens.size(); ++k) {
    const std::optional<double> x = to_double(tokens[k]);
    const std::string where =
        option + ": entry " + std::to_string(k + 1) + " " + in_quotes(tokens[k]);
    if (!x) throw UsageError(where + " is not a number (or is out of the range of a double)");
    if (!std::isfinite(*x)) throw UsageError(where + " is not a finite number");
    values.push_back(*x);
  }
  if (values.size() != count)
    throw UsageError(option + ": expected " + std::to_string(count) + " numbers, got " +
                     std::to_string(values.size()) + " in " + in_quotes(text));
  return values;
}

double parse_finite(const std::string& text, const std::string& option) {
  const std::string t = trim(text);
  const std::optional<double> x = to_double(t);
  if (!x) throw UsageError(option + ": " + in_quotes(text) + " is not a number");
  if (!std::isfinite(*x))
    throw UsageError(option + ": " + in_quotes(text) + " is not a finite number");
  return *x;
}

std::uint64_t parse_integer(const std::string& text, std::uint64_t lo, std::uint64_t hi,
                            const std::string& option) {
  const std::string t = trim(text);
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v, 10);
  std::ostringstream range;  // (not operator+: GCC 12 gives a false -Wrestrict there)
  range << "[" << lo << ", " << hi << "]";
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || v < lo || v > hi)
    throw UsageError(option + ": expected an integer in " + range.str() + ", got " +
                     in_quotes(text));
  return v;
}

std::string parse_choice(const std::string& text, const std::vector<std::string>& choices,
                         const std::string& option) {
  if (std::find(choices.begin(), choices.end(), text) != choices.end()) return text;
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  throw UsageError(option + ": expected one of " + list + ", got " + in_quotes(text));
}

CLI::Option* add_text_option(CommandOptions& options, const std::string& name,
                             const std::string& metavar, const std::string& help,
                             std::optional<std::string>& value) {
  return options.value(name, metavar, help, [&value](const std::string& text) { value = text; });
}

CLI::Option* add_numbers_option(CommandOptions& options, const std::string& name,
                                const std::string& metavar, const std::string& help,
                                std::size_t count, std::vector<double>& values) {
  return options.list(name, metavar, help, [&values, count, name](const std::string& text) {
    values = parse_numbers(text, count, name);
  });
}

CLI::Option* add_integer_option(CommandOptions& options, const std::string& name,
                                const std::string& metavar, const std::string& help,
                                std::uint64_t lo, std::uint64_t hi, std::uint64_t& value) {
  return options.value(name, metavar, help, [&value, lo, hi, name](const std::string& text) {
    value = parse_integer(text, lo, hi, name);
  });
}

CLI::Option* add_choice_option(CommandOptions& options, const std::string& name,
                               const std::vector<std::string>& choices, const std::string& help,
                               std::string& value) {
  std::string metavar;
  for (const std::string& c : choices) metavar += (metavar.empty() ? "" : "|") + c;
  return options.value(name, metavar, help, [&value, choices, name](const std::string& text) {
    value = parse_choice(text, choices, name);
  });
}

}  // namespace puma::cli
