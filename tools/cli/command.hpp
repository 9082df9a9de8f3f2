// A `puma` subcommand: its help texts and the declaration of its options, which binds each
// option to a setting of the command and returns the body that runs on those settings after
// the parse. Each subcommand lives in its own file and exposes one function returning its
// Command; command_line.cpp makes a CLI11 subcommand of each.
//
// A new command `x` (fk.cpp is the shortest example) is, in its file x.cpp:
//   constexpr CommandHelp kHelp{.summary = "...", .description = R"(...)", .notes = {...}};
//   struct XSettings { ... };                                 // what its options set
//   void declare_x_options(CommandOptions& o, XSettings& s);  // binds each option to s
//   int run_x(const XSettings& s);                            // runs; returns the exit code
//   Command x_command() { return make_command("x", kHelp, declare_x_options, run_x); }
// with x_command() declared below and listed in commands() of command_line.cpp.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string_view>

#include "options.hpp"

namespace puma::cli {

// Runs the command on its settings and returns the exit code. May throw UsageError,
// puma::ModelError or std::invalid_argument (bad input: main() exits with 2).
using CommandBody = std::function<int()>;

// What `puma --help` and `puma <command> --help` say of a command besides its options: the
// texts as printed (raw string literals read as the help shows them).
struct CommandHelp {
  std::string_view summary;      // one line, for `puma --help`
  std::string_view description;  // paragraph(s) above the option list of `puma fk --help`
  // Paragraphs after the option list (output format, vector syntax, exit codes), printed
  // with a blank line between them; unused ones empty.
  std::array<std::string_view, 3> notes;
};

struct Command {
  std::string_view name;  // "fk": `puma fk`
  CommandHelp help;
  // Declares the options on `options`, each bound to a setting the returned body owns.
  std::function<CommandBody(CommandOptions& options)> declare;
};

// The command whose options `declare_options` binds to the fields of one Settings, and whose
// body is `run` on that Settings once the options are read.
template <class Settings>
Command make_command(std::string_view name, const CommandHelp& help,
                     void (*declare_options)(CommandOptions&, Settings&),
                     int (*run)(const Settings&)) {
  return {.name = name,
          .help = help,
          .declare = [declare_options, run](CommandOptions& options) -> CommandBody {
            auto settings = std::make_shared<Settings>();
            declare_options(options, *settings);
            return [settings, run] { return run(*settings); };
          }};
}

Command fk_command();
Command ik_command();
Command jac_command();
Command dyn_command();
Command verify_command();
Command report_command();
Command sim_command();
Command check_dh_command();

}  // namespace puma::cli
