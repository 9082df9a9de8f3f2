// The options of a `puma` subcommand, declared once on its CLI11 app (command_line.cpp makes
// one per command): name, metavar, help (which --help shows) and the reader that turns the
// value into the command's typed setting. CLI11 splits the arguments (--x=v, negative numbers
// as values, unknown options); this layer keeps the rules the README promises, which CLI11
// does not have: an option given twice, an empty value or an option where a value belongs is
// bad usage, and every problem is a UsageError (exit 2) in our words, found after the whole
// command line was read, so that --help anywhere an option may stand still wins.
#pragma once

#include <CLI/CLI.hpp>
#include <deque>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace puma::cli {

// Bad usage or bad input: main() prints "puma CMD: error: <message>" and exits with 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads the text of an option's value into the command's setting; throws UsageError naming
// the option when the text is not a valid value.
using ValueReader = std::function<void(const std::string& text)>;

class CommandOptions {
 public:
  explicit CommandOptions(CLI::App& command) : command_(command) {}
  CommandOptions(const CommandOptions&) = delete;
  CommandOptions& operator=(const CommandOptions&) = delete;

  // --name METAVAR: the next argument (or the text after "--name=") is the value, even one
  // that starts with '-' (`--out -h` is the folder "-h", `--tool -0.05` a length).
  CLI::Option* value(const std::string& name, const std::string& metavar, const std::string& help,
                     ValueReader read);

  // --name METAVAR: the next argument and those after it up to the next option or -h, joined
  // by spaces (`--q 0 -0.1 0.2 0 0 0` is "0 -0.1 0.2 0 0 0"; negative numbers are values).
  CLI::Option* list(const std::string& name, const std::string& metavar, const std::string& help,
                    ValueReader read);

  // --name: no value; `given` is set when it is on the command line.
  CLI::Option* flag(const std::string& name, const std::string& help, bool& given);

  // METAVAR: a bare argument (the first one that is not an option or its value).
  CLI::Option* positional(const std::string& metavar, const std::string& help, ValueReader read);

  // After the parse: throws UsageError for the first option, in the order of declaration,
  // given twice, with an empty value, with an option in place of its value or a flag with a
  // value ("option --out given more than once").
  void check_given() const;

  // check_given(), then the readers of the options given (which throw UsageError for a bad
  // value), in the order of declaration.
  void read() const;

  // "missing required option --q Q" ("missing FILE" for a positional) for the first required
  // option not given; empty when every one was.
  std::string missing_required_message() const;

  // The message of an option at the end of the command line that has no value:
  // "option --q needs a value Q"; empty when `last_argument` is not such an option.
  std::string missing_value_message(const std::string& last_argument) const;

 private:
  struct Declared {
    std::string name;     // "--q", or the metavar of a positional
    std::string metavar;  // "Q"; empty for a flag
    ValueReader read;     // none for a flag
    bool* flag = nullptr;
    bool positional = false;
    CLI::Option* option = nullptr;
    int times_given = 0;
    std::string text;  // the value's arguments, joined by spaces
    std::vector<std::string> problems;
  };
  Declared& declare(const std::string& name, const std::string& metavar, ValueReader read,
                    bool* flag);
  CLI::Option* add(Declared& d, const std::string& cli_name, const std::string& help);
  static void record(Declared& d, const CLI::results_t& values);

  CLI::App& command_;
  std::deque<Declared> declared_;  // a deque: CLI11's callbacks keep a reference to each
};

}  // namespace puma::cli
