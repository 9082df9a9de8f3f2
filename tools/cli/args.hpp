// Command-line parsing shared by every `puma` subcommand: the option table of a command
// (which also generates its --help), the parse of argv into raw option values, and typed,
// validated readers for numbers, joint vectors and choices. Every problem is a UsageError,
// which main() prints and turns into exit code 2.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace puma::cli {

// Bad usage or bad input: main() prints "puma CMD: <message>" and exits with 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class OptionKind {
  flag,        // --json: no value
  value,       // --tool 0.1: exactly one token (or --tool=0.1)
  numbers,     // --q 0,0.1,... : one token, or several tokens up to the next --option
  positional,  // FILE: a bare argument (name = metavar, stored under that name); at most one
};

struct OptionSpec {
  std::string name;  // "--q"
  OptionKind kind = OptionKind::flag;
  std::string metavar;  // "Q" (shown in the usage line and help)
  std::string help;     // one or more lines, already wrapped
  bool required = false;
};

struct CommandSpec {
  std::string name;         // "fk"
  std::string summary;      // one line, for `puma --help`
  std::string description;  // paragraph(s) for `puma fk --help`
  std::vector<OptionSpec> options;
  std::string notes;  // printed after the option list (output format, exit codes)
};

// The --help text of a command: usage line, description, every option, notes.
std::string help_text(const CommandSpec& spec);

// Raw option values of one invocation. Numbers options hold their tokens joined by spaces.
class ParsedArgs {
 public:
  // --help or -h was given where an option may stand (not as the value of an option: `--out
  // -h` is the folder "-h"); the other arguments are then ignored.
  bool help = false;
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  const std::string* value(const std::string& name) const;
  void set(const std::string& name, std::string v) { values_[name] = std::move(v); }

 private:
  std::map<std::string, std::string> values_;
};

// Parses the arguments after the subcommand name. Throws UsageError for an unknown
// option, a repeated option, a missing or empty value, or a stray positional argument (the
// argument quoted with its control characters escaped, output/printable.hpp).
ParsedArgs parse_args(const CommandSpec& spec, std::span<const std::string> args);

// Splits a list of numbers separated by commas and/or whitespace ("0,0.1, 0.2 0 0 0") and
// parses each entry as a finite double. Throws UsageError naming `option` when an entry
// is empty, not a number, NaN/Inf or out of double range, or when there are not exactly
// `count` entries.
std::vector<double> parse_numbers(const std::string& text, std::size_t count,
                                  const std::string& option);

// One finite double (e.g. --tool). Throws UsageError naming `option`.
double parse_finite(const std::string& text, const std::string& option);

// An integer in [lo, hi] (e.g. --samples, --seed). Throws UsageError naming `option`.
std::uint64_t parse_integer(const std::string& text, std::uint64_t lo, std::uint64_t hi,
                            const std::string& option);

// `text` when it is one of `choices`; throws UsageError listing them otherwise.
std::string parse_choice(const std::string& text, const std::vector<std::string>& choices,
                         const std::string& option);

// The value of a required option; throws UsageError when it is absent.
const std::string& required(const ParsedArgs& args, const std::string& name);

}  // namespace puma::cli
