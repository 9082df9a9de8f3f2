// Shared command-line plumbing of the analysis programs (analysis/*/main.cpp): the exit
// status convention, the error that means "bad usage or bad input", the option loop and the
// parsers of the common numeric options (--samples, --seed, --threads, ...).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <set>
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

// Returns the value of the option being handled (the next argument); throws InputError
// "option <name> needs a value" when there is none.
using OptionValue = std::function<std::string()>;

// The help texts' last lines: the limits every data file a program reads is held to
// (lib/puma560/io/data_file.hpp, lib/puma560/io/strict_json.hpp).
std::string data_file_note();

// Walks argv[1..]: --help or -h where an option may stand (not as the value of one) prints
// `help` and data_file_note() on stdout and ends the run with exit status 0 (by throwing
// HelpShown, which run_main catches); every other argument is passed to `handle`, which reads
// its value through `value` and returns false for an argument it does not know (InputError
// "unknown argument '<a>' (see --help)"). A missing or empty value is an InputError naming the
// option: no option means anything by `--out ""`. An option given twice is an InputError
// ("option --samples given more than once"), unless it is one of `repeatable`.
struct HelpShown {};
void parse_arguments(
    int argc, char** argv, const char* help,
    const std::function<bool(const std::string& option, const OptionValue& value)>& handle,
    const std::set<std::string>& repeatable = {});

// An integer in [lo, hi]; else InputError "<option> expects an integer in [<lo>, <hi>], got '<v>'".
// Every count an option takes has an upper bound, stated in --help: a count of samples, boxes
// or grid cells is work and memory, and 1e11 was std::bad_alloc (exit 3) or hours.
long long parse_integer_in(const std::string& option, const std::string& v, long long lo,
                           long long hi);

// The comma-separated items of `v` ("a,b,c"), at most `max_items`, each non-empty and none
// repeated; else InputError naming the option ("--tasks: 'planar' given twice", "--heights:
// an empty item in '0,,1'", "--heights: at most 100 items, got 101"). An empty selection
// would run nothing and report success; a repeated one runs twice.
std::vector<std::string> parse_list(const std::string& option, const std::string& v,
                                    std::size_t max_items);

// The number `v` spells when all of it is one finite decimal number (std::stod), else
// nullopt; each program checks its own range and words its own message.
std::optional<double> parse_finite_number(const std::string& v);

// A non-negative 64-bit integer (the --seed); else InputError
// "--seed expects a non-negative integer, got '<v>'".
std::uint64_t parse_seed(const std::string& v);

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

}  // namespace puma::analysis
