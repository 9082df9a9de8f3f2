// The command line of `puma`: one CLI11 subcommand per command (command.hpp), each with the
// options it declares; `puma --help`, `puma --version`, `puma help COMMAND`, and the mapping of
// every error to a message and an exit code.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace puma::cli {

constexpr int kExitUsage = 2;
constexpr int kExitInternal = 3;

// Runs `puma` on `args` (argv after the program name): reads the command line, runs the
// command and returns its exit code. Help and version go to std::cout (as the commands'
// output does); every refusal goes to `err` with exit 2: bad usage ("puma fk: error: option
// --out given more than once" and "Run 'puma fk --help' for usage."), an unknown command or
// option, bad input (UsageError, ModelError, ScenarioError, WriteError,
// std::invalid_argument); any other exception is an internal error, exit 3. Every message has
// its control characters escaped (puma::printable_message). `program` is set to "puma" or
// "puma CMD", the prefix of the messages.
int run_command_line(const std::vector<std::string>& args, std::ostream& err, std::string& program);

}  // namespace puma::cli
