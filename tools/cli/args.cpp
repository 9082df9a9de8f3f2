#include "args.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "puma560/output/printable.hpp"

namespace puma::cli {

namespace {

bool is_option_token(const std::string& t) { return t.size() >= 2 && t.rfind("--", 0) == 0; }

const OptionSpec* find_option(const CommandSpec& spec, const std::string& name) {
  for (const OptionSpec& o : spec.options)
    if (o.name == name) return &o;
  return nullptr;
}

// An argument echoed in a message, its control characters escaped (output/printable.hpp).
std::string quoted(const std::string& s) { return "'" + printable(s) + "'"; }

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

std::string help_text(const CommandSpec& spec) {
  std::ostringstream out;
  out << "usage: puma " << spec.name;
  for (const OptionSpec& o : spec.options)
    if (o.kind == OptionKind::positional) out << " " << o.name;
  for (const OptionSpec& o : spec.options) {
    if (o.kind == OptionKind::positional) continue;
    std::string item = o.name;
    if (o.kind != OptionKind::flag) item += " " + o.metavar;
    out << " " << (o.required ? item : "[" + item + "]");
  }
  out << "\n\n" << spec.description << "\n\noptions:\n";
  std::size_t width = std::string("-h, --help").size();
  auto label = [](const OptionSpec& o) {
    return o.kind == OptionKind::flag || o.kind == OptionKind::positional
               ? o.name
               : o.name + " " + o.metavar;
  };
  for (const OptionSpec& o : spec.options) width = std::max(width, label(o).size());
  auto row = [&](const std::string& l, const std::string& help) {
    std::istringstream lines(help);
    std::string line;
    bool first = true;
    while (std::getline(lines, line)) {
      out << "  " << (first ? l : std::string())
          << std::string(width + 2 - (first ? l.size() : 0), ' ') << line << "\n";
      first = false;
    }
  };
  for (const OptionSpec& o : spec.options)
    row(label(o), o.help + (o.required ? "\n(required)" : ""));
  row("-h, --help", "print this help and exit");
  if (!spec.notes.empty()) out << "\n" << spec.notes << "\n";
  return out.str();
}

const std::string* ParsedArgs::value(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? nullptr : &it->second;
}

ParsedArgs parse_args(const CommandSpec& spec, std::span<const std::string> args) {
  // One pass in order, so that a token is read as what its position makes it: "-h" after
  // --out is the folder "-h", not a request for help. --help or -h where an option may stand
  // wins over every problem of the other arguments (the first of which is thrown otherwise).
  ParsedArgs out;
  std::optional<UsageError> problem;
  auto note = [&](std::string message) {
    if (!problem) problem.emplace(std::move(message));
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& token = args[i];
    if (token == "--help" || token == "-h") {
      out.help = true;
      return out;
    }
    if (!is_option_token(token)) {
      const auto positional =
          std::find_if(spec.options.begin(), spec.options.end(), [&](const OptionSpec& o) {
            return o.kind == OptionKind::positional && !out.has(o.name);
          });
      if (positional != spec.options.end())
        out.set(positional->name, token);
      else
        note("unexpected argument " + quoted(token) + " (options start with --)");
      continue;
    }
    std::string name = token;
    std::optional<std::string> inline_value;
    if (const auto eq = token.find('='); eq != std::string::npos) {
      name = token.substr(0, eq);
      inline_value = token.substr(eq + 1);
    }
    const OptionSpec* o = find_option(spec, name);
    if (!o || o->kind == OptionKind::positional) {
      note("unknown option " + quoted(name));
      continue;
    }
    if (out.has(name)) note("option " + name + " given more than once");
    if (o->kind == OptionKind::flag) {
      if (inline_value) note("option " + name + " takes no value");
      out.set(name, "");
      continue;
    }
    std::string v;
    if (inline_value) {
      v = *inline_value;
    } else if (i + 1 >= args.size() || is_option_token(args[i + 1])) {
      note("option " + name + " needs a value " + o->metavar);
      continue;
    } else {
      v = args[++i];
    }
    if (o->kind == OptionKind::numbers) {
      // `--q 0 0.1 0.2 0 0 0`: the following tokens up to the next --option (or -h, which
      // can only be help there) belong to it.
      while (i + 1 < args.size() && !is_option_token(args[i + 1]) && args[i + 1] != "-h")
        v += " " + args[++i];
    }
    // No option means anything by an empty value: `--out ""` is not "the current folder".
    if (v.empty()) note("option " + name + " needs a value " + o->metavar + ", got an empty one");
    out.set(name, std::move(v));
  }
  if (problem) throw *problem;
  for (const OptionSpec& o : spec.options)
    if (o.required && !out.has(o.name))
      throw UsageError(o.kind == OptionKind::positional
                           ? "missing " + o.name
                           : "missing required option " + o.name + " " + o.metavar);
  return out;
}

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
      throw UsageError(option + ": empty entry in " + quoted(text) +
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
    const std::string where = option + ": entry " + std::to_string(k + 1) + " " + quoted(tokens[k]);
    if (!x) throw UsageError(where + " is not a number (or is out of the range of a double)");
    if (!std::isfinite(*x)) throw UsageError(where + " is not a finite number");
    values.push_back(*x);
  }
  if (values.size() != count)
    throw UsageError(option + ": expected " + std::to_string(count) + " numbers, got " +
                     std::to_string(values.size()) + " in " + quoted(text));
  return values;
}

double parse_finite(const std::string& text, const std::string& option) {
  const std::string t = trim(text);
  const std::optional<double> x = to_double(t);
  if (!x) throw UsageError(option + ": " + quoted(text) + " is not a number");
  if (!std::isfinite(*x))
    throw UsageError(option + ": " + quoted(text) + " is not a finite number");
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
    throw UsageError(option + ": expected an integer in " + range.str() + ", got " + quoted(text));
  return v;
}

std::string parse_choice(const std::string& text, const std::vector<std::string>& choices,
                         const std::string& option) {
  if (std::find(choices.begin(), choices.end(), text) != choices.end()) return text;
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  throw UsageError(option + ": expected one of " + list + ", got " + quoted(text));
}

const std::string& required(const ParsedArgs& args, const std::string& name) {
  const std::string* v = args.value(name);
  if (!v) throw UsageError("missing required option " + name);
  return *v;
}

}  // namespace puma::cli
