// The rules on CLI11 that `puma` and the analysis programs share (README.md, "Bad input"): what
// ends the options, what a flag is, and the refusal of a flag given a value, which CLI11 itself
// reads as the bare flag.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace puma::cli11_rules {

// The token that ends the options (POSIX): what follows it are positional values.
inline constexpr std::string_view kEndOfOptions = "--";

// An option that takes no value (--quiet, --json).
bool is_flag(const CLI::Option& opt);

// Every option of `app` and of its subcommands.
std::vector<const CLI::Option*> all_options(const CLI::App& app);

// CLI11 reads `--quiet=true` and `--quiet=` as the bare flag: a flag given a value, whatever
// the value, is refused like `--quiet=yes`. The refusal ("option --quiet takes no value") of
// the first argument of `args` (before "--") that gives a flag of `app` or of its subcommands
// a value; nullopt when none does.
std::optional<std::string> flag_value_refusal(const CLI::App& app,
                                              const std::vector<std::string>& args);

}  // namespace puma::cli11_rules
