// Shared command-line plumbing of the analysis programs (analysis/*/main.cpp): the exit
// status convention, the error that means "bad usage or bad input", the option loop and the
// parsers of the common numeric options (--samples, --seed, --threads, ...).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "model/model.hpp"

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
// (lib/io/data_file.hpp, lib/io/strict_json.hpp).
std::string data_file_note();

// Walks argv[1..]: --help or -h prints `help` and data_file_note() on stdout and exits 0; every
// other argument is passed to `handle`, which reads its value through `value` and returns false for
// an argument it does not know (InputError "unknown argument '<a>' (see --help)").
void parse_arguments(
    int argc, char** argv, const char* help,
    const std::function<bool(const std::string& option, const OptionValue& value)>& handle);

// An integer >= min; else InputError "<option> expects an integer of at least <min>, got '<v>'".
long long parse_integer_at_least(const std::string& option, const std::string& v, long long min);

// An integer in [lo, hi]; else InputError "<option> expects an integer in [<lo>, <hi>], got '<v>'".
long long parse_integer_in(const std::string& option, const std::string& v, long long lo,
                           long long hi);

// The number `v` spells when all of it is one finite decimal number (std::stod), else
// nullopt; each program checks its own range and words its own message.
std::optional<double> parse_finite_number(const std::string& v);

// A non-negative 64-bit integer (the --seed); else InputError
// "--seed expects a non-negative integer, got '<v>'".
std::uint64_t parse_seed(const std::string& v);

// The model of --model FILE, or the embedded model when `file` is empty; a bad file is an
// InputError with the loader's message.
puma::Model load_model(const std::string& file);

// Runs `run` and maps its outcome to the exit status: its return value; InputError: the
// message on stderr as "<program>: <message>", 2; any other exception:
// "<program>: internal error: <what>", 3.
int run_main(const char* program, const std::function<int()>& run);

}  // namespace puma::analysis
