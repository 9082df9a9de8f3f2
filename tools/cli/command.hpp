// A `puma` subcommand: its name, its help texts and the declaration of its options, which
// binds each option to a setting of the command and returns the body that runs on those
// settings after the parse. Each subcommand lives in its own file and exposes one function
// returning its Command; main() makes a CLI11 subcommand of each.
#pragma once

#include <functional>
#include <string>

#include "options.hpp"

namespace puma::cli {

// Runs the command on its settings and returns the exit code. May throw UsageError,
// puma::ModelError or std::invalid_argument (bad input: main() exits with 2).
using CommandBody = std::function<int()>;

struct Command {
  std::string name;         // "fk"
  std::string summary;      // one line, for `puma --help`
  std::string description;  // paragraph(s) for `puma fk --help`
  std::string notes;        // printed after the option list (output format, exit codes)
  // Declares the options on `options`, each bound to a setting the returned body owns.
  std::function<CommandBody(CommandOptions& options)> declare;
};

Command fk_command();
Command ik_command();
Command jac_command();
Command dyn_command();
Command verify_command();
Command report_command();
Command sim_command();
Command check_dh_command();

}  // namespace puma::cli
