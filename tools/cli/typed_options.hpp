// Typed options shared by every `puma` subcommand: a text, a vector of numbers, a finite
// number, an integer in a range, a choice. Each add_*_option declares the option once (name,
// metavar, help, the setting it fills) on a command's CommandOptions; its reader refuses a
// bad value with a UsageError that names the option and quotes the value (its control
// characters escaped, output/printable.hpp). The parse_* readers are also used alone.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "options.hpp"

namespace puma::cli {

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

// --name METAVAR: any non-empty text (a file, a folder, a list the command splits itself).
CLI::Option* add_text_option(CommandOptions& options, const std::string& name,
                             const std::string& metavar, const std::string& help,
                             std::optional<std::string>& value);

// --name METAVAR: exactly `count` numbers (parse_numbers), given as one or several arguments.
CLI::Option* add_numbers_option(CommandOptions& options, const std::string& name,
                                const std::string& metavar, const std::string& help,
                                std::size_t count, std::vector<double>& values);

// --name METAVAR: an integer in [lo, hi] (parse_integer).
CLI::Option* add_integer_option(CommandOptions& options, const std::string& name,
                                const std::string& metavar, const std::string& help,
                                std::uint64_t lo, std::uint64_t hi, std::uint64_t& value);

// --name A|B|...: one of `choices` (parse_choice); the metavar lists them.
CLI::Option* add_choice_option(CommandOptions& options, const std::string& name,
                               const std::vector<std::string>& choices, const std::string& help,
                               std::string& value);

}  // namespace puma::cli
