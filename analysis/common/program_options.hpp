// Shared command-line plumbing of the analysis programs (analysis/*/main.cpp), on CLI11: the
// exit status convention, the error that means "bad usage or bad input", the options every
// program shares (--out, --samples, --seed, --threads, --model, --scenarios, --quiet), the
// validators that word a refused value, and the parse that holds every option to the
// conventions of README.md ("Bad input") and words CLI11's errors as that table promises.
//
// A program declares each option once, in one function, with its placeholder, help, range
// and default; the --help text is generated from those declarations:
//   void declare_options(CLI::App& app, Options& o) {
//     pa::add_samples_option(app, o.samples, 1, 100'000'000, "random states");
//     pa::add_integer_option(app, "--grid", o.grid, 8, 4000, "N", "cells a side");
//   }
//   const Options o = pa::parse_program<Options>(argc, argv, "singularity_map", kDescription,
//       {.prints = "Prints a summary on stdout.", .exit_statuses = {.ran = "(whatever it found)"}},
//       declare_options);
#pragma once

#include <CLI/CLI.hpp>
#include <concepts>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "puma560/model/model.hpp"
#include "puma560/output/printable.hpp"  // puma::printable, for the messages that echo an argument

namespace puma::analysis {

// Exit status: 0 when the program ran (whatever it found), 2 on bad usage or bad input,
// 3 on an internal error.
constexpr int kExitOk = 0;
constexpr int kExitUsage = 2;
constexpr int kExitInternal = 3;

// Bad usage or bad input: run_main reports it as "<program>: <message>" and exits 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Thrown by parse() once --help is printed; run_main ends the run with exit status 0.
struct HelpShown {};

// The help texts' last lines: the limits every data file a program reads is held to
// (lib/puma560/io/data_file.hpp, lib/puma560/io/strict_json.hpp).
std::string data_file_note();

// ---------------------------------------------------------------------------------------
// The command line

// Call on a fresh app, before adding its options or subcommands (they inherit it): --help
// prints the app's description, "usage: <program> [OPTIONS]", every option with its
// placeholder, help, range and default (word-wrapped in 100 columns), then `footer` and
// data_file_note().
void set_help(CLI::App& app, const std::string& footer);

// What a program's exit statuses mean, each with the program's own qualification; README.md
// ("Bad input") promises the three, 0 ran, 2 bad usage or input, 3 internal, and status 1
// where a program documents a failed check.
struct ExitStatuses {
  std::string ran = "";           // after "0 when it ran": "(whatever it found)"
  std::string check_failed = "";  // status 1, where there is one: "when a draw's residual ..."
  std::string bad_input = "bad input";  // after "2 on bad usage or ": "input", "bad input (...)"
};

// The help's sentence on the exit status, word-wrapped in 89 columns and ended by a newline:
// "Exit status: 0 when it ran (whatever it found), 2 on bad usage or bad input, 3 on an\n"
// "internal error.\n".
std::string exit_status_note(const ExitStatuses& statuses = {});

// The last lines of a program's help before data_file_note(): what it prints where (one
// line, or empty), then its exit statuses.
struct HelpFooter {
  std::string prints = "";  // "Prints a summary on stdout and progress on stderr."
  ExitStatuses exit_statuses = {};
};
// `footer` as the help prints it: the `prints` line(s), then exit_status_note().
std::string footer_text(const HelpFooter& footer);

// The command line of one analysis program: a CLI::App named `name` (its usage line) with
// `description` and the help of set_help, ended by `footer`. The program adds its options to
// it and calls parse().
class ProgramApp : public CLI::App {
 public:
  ProgramApp(const std::string& name, const std::string& description, const HelpFooter& footer);
};

// Parses argv[1..] into the options of `app` and of its subcommands, held to the conventions
// of every analysis program:
// - -h or --help where an option may stand prints the help on stdout and throws HelpShown;
//   as the value of an option it is that value (`--out -h` is a folder named -h);
// - an option given twice is refused ("option --out given more than once"); one that takes
//   a list of values (CLI::MultiOptionPolicy::TakeAll) may be repeated;
// - a missing or empty value is refused naming the option ("option --out needs a value
//   DIR", "..., got an empty one"): no option means anything by `--out ""`; a flag given a
//   value ("--quiet=yes") is refused ("option --quiet takes no value");
// - an unknown option or a stray argument is refused naming it ("unknown argument
//   '--frobnicate' (see --help)");
// - a value a validator refuses is refused with the validator's message after the option's
//   name ("--samples expects an integer in [1, 100000000], got 'x'");
// - CLI::ExcludesError is worded "--a and --b exclude each other".
// Every refusal is an InputError (exit 2).
void parse(CLI::App& app, int argc, char** argv);

// The command line of program `name`, parsed into `o` (holding the defaults): a ProgramApp of
// `name`, `description` and `footer`, the options `declare(app, o)` adds (in --help order),
// then parse(). A program's options are declared in its `declare` alone.
template <class Options, class Declare>
Options parse_program(int argc, char** argv, const std::string& name,
                      const std::string& description, const HelpFooter& footer, Declare declare,
                      Options o = {}) {
  ProgramApp app(name, description, footer);
  declare(app, o);
  parse(app, argc, argv);
  return o;
}

// The InputError that words `e`, a parse error of `app` (parse() throws it). Exposed for
// tests/analysis/common.
InputError usage_error(const CLI::App& app, const CLI::ParseError& e);

// ---------------------------------------------------------------------------------------
// Validators. A validator's message is the rest of the sentence after the option's name:
// "expects an integer in [1, 8], got '9'" is joined with a space ("--grid expects ..."), a
// message that starts with ':' as it is ("--heights: an empty item in '0,,1'"). Each echoes
// the value with its control characters escaped (puma::printable).

// An integer (decimal, the whole value) in [lo, hi].
// Every count an option takes has an upper bound, stated in --help: a count of samples, boxes
// or grid cells is work and memory, and 1e11 was std::bad_alloc (exit 3) or hours.
CLI::Validator integer_in(long long lo, long long hi);

// A non-negative 64-bit integer (the --seed): "expects a non-negative integer, got '-4'".
CLI::Validator non_negative_integer();

// A finite decimal number in [lo, hi] (or with an open end), worded with what it is and its
// unit: "expects a tool length in [0, 5] m, got '1e300'".
struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;  // (lo, ... and ..., hi)
  std::string what = "a number";          // "a tool length", "a run length", "seconds"
  std::string unit = "";                  // "m", "s", "rad"; empty: none
};
CLI::Validator number_in(const NumberRange& range);
// "[0, 5] m", "(0, 1] m", "greater than 0": how --help and the messages state `range`.
std::string range_text(const NumberRange& range);

// One of `words`: "expects planar or sphere, got 'circle'".
CLI::Validator one_of(const std::vector<std::string>& words);

// A comma-separated list ("a,b,c") of at most `max_items` items, each non-empty, none
// repeated and each accepted by `item` (its message then names the item): "--tasks:
// 'planar' given twice", "--heights: an empty item in '0,,1'", "--heights: at most 100
// items, got 101". An empty selection would run nothing and report success; a repeated one
// runs twice.
CLI::Validator list_of(std::size_t max_items, const CLI::Validator& item = CLI::Validator());
// The items of a list list_of accepted.
std::vector<std::string> split_list(const std::string& v);

// The number std::stod reads from all of `v` (which number_in accepted).
double to_number(const std::string& v);

// ---------------------------------------------------------------------------------------
// Options. Each adds `name PLACEHOLDER` described by `help`, the range and the default (the
// value of the variable when the option is added); the value, once accepted, is converted and
// stored into the variable. The options are listed in --help in the order they are added.

// The general form: `name PLACEHOLDER`, described in --help by `help` followed by "(range,
// default default_text)"; `store` receives the value once `check` accepted it.
struct ValueOption {
  std::string name;                         // "--grid"
  std::string placeholder;                  // "N"
  std::string help;                         // "cells a side of the grid"
  std::string range = "";                   // "in [8, 4000]"; empty: none stated
  std::string default_text = "";            // "1000"; empty: none stated
  CLI::Validator check = CLI::Validator();  // every value passes
};
CLI::Option* add_value_option(CLI::App& app, const ValueOption& spec,
                              const std::function<void(const std::string&)>& store);

template <std::integral T>
CLI::Option* add_integer_option(CLI::App& app, const std::string& name, T& value, long long lo,
                                long long hi, const std::string& placeholder,
                                const std::string& help) {
  return add_value_option(
      app,
      {.name = name,
       .placeholder = placeholder,
       .help = help,
       .range = "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
       .default_text = std::to_string(value),
       .check = integer_in(lo, hi)},
      [&value](const std::string& v) { value = static_cast<T>(std::stoll(v)); });
}

CLI::Option* add_number_option(CLI::App& app, const std::string& name, double& value,
                               const NumberRange& range, const std::string& placeholder,
                               const std::string& help);
// The same for a number whose default is a rule, not a value: --help states `default_text`
// ("each scenario's own"), and `value` keeps the program's sentinel until the option is given.
CLI::Option* add_number_option(CLI::App& app, const std::string& name, double& value,
                               const NumberRange& range, const std::string& placeholder,
                               const std::string& help, const std::string& default_text);

// A file or folder name (any non-empty text).
CLI::Option* add_path_option(CLI::App& app, const std::string& name, std::filesystem::path& value,
                             const std::string& placeholder, const std::string& help);
CLI::Option* add_path_option(CLI::App& app, const std::string& name, std::string& value,
                             const std::string& placeholder, const std::string& help);

// --name A,B,...: a list (list_of) of `words`, each at most once.
CLI::Option* add_word_list_option(CLI::App& app, const std::string& name,
                                  std::vector<std::string>& items,
                                  const std::vector<std::string>& words,
                                  const std::string& placeholder, const std::string& help);
// --name A,B,...: a list (list_of) of at most `max_items` names, any text but empty or
// repeated; --help states `default_text` (what runs without the option).
CLI::Option* add_name_list_option(CLI::App& app, const std::string& name,
                                  std::vector<std::string>& items, std::size_t max_items,
                                  const std::string& placeholder, const std::string& help,
                                  const std::string& default_text);
// --name X1,X2,...: a list (list_of) of at most `max_items` numbers, each in `range`.
CLI::Option* add_number_list_option(CLI::App& app, const std::string& name,
                                    std::vector<double>& items, std::size_t max_items,
                                    const NumberRange& range, const std::string& placeholder,
                                    const std::string& help);

// --out DIR: the output folder.
template <class Path>
CLI::Option* add_out_option(CLI::App& app, Path& out) {
  return add_path_option(app, "--out", out, "DIR", "the output folder");
}

// --samples N in [lo, hi]: how many random draws `what` are.
template <std::integral T>
CLI::Option* add_samples_option(CLI::App& app, T& samples, long long lo, long long hi,
                                const std::string& what) {
  return add_integer_option(app, "--samples", samples, lo, hi, "N", what);
}

// --seed S: the seed of every random draw (a non-negative 64-bit integer).
CLI::Option* add_seed_option(CLI::App& app, std::uint64_t& seed);

// --threads T in [1, max]: worker threads; the results do not depend on T.
CLI::Option* add_threads_option(CLI::App& app, int& threads, int max);

// --model FILE: a model data file in place of the embedded model (file stays empty without).
CLI::Option* add_model_option(CLI::App& app, std::string& file);

// --scenarios DIR: the scenario folder (default scenarios/ of the data folder: the installed
// share/puma560 or the source tree this binary was built from).
template <class Path>
CLI::Option* add_scenarios_option(CLI::App& app, Path& dir) {
  return add_path_option(app, "--scenarios", dir, "DIR", "the scenario folder");
}

// --quiet: no summary or progress.
CLI::Option* add_quiet_option(CLI::App& app, bool& quiet, const std::string& help = "");

// ---------------------------------------------------------------------------------------

// The model of --model FILE, or the embedded model when `file` is empty; a bad file is an
// InputError with the loader's message.
puma::Model load_model(const std::string& file);

// Call first in main() (puma::prepare_checked_output). Runs `run` and maps its outcome to
// the exit status: its return value (0 after HelpShown); InputError or puma::WriteError: the
// message on stderr as "<program>: <message>", 2; any other exception: "<program>: internal
// error: <what>", 3. Then 2 with "<program>: cannot write to standard output: <reason>" when
// what the run printed did not all reach stdout (a full disk, a closed stdout). Messages
// are printed with their control characters escaped (puma::printable_message).
int run_main(const char* program, const std::function<int()>& run);

// run_main for a program whose analysis refuses its settings or its model itself: a
// std::invalid_argument (a setting out of the analysis' range) or puma::ModelError (a DH
// table without the PUMA 560 structure) from `run` is bad input (exit 2) too.
int run_main_refusing_settings(const char* program, const std::function<int()>& run);

}  // namespace puma::analysis
