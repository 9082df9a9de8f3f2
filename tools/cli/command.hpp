// A `puma` subcommand: its option table (which is also its --help) and its body. Each
// subcommand lives in its own file and exposes one function returning its Command.
#pragma once

#include "args.hpp"

namespace puma::cli {

struct Command {
  CommandSpec spec;
  // Runs the command on parsed arguments and returns the exit code. May throw UsageError,
  // puma::ModelError or std::invalid_argument (bad input: main() exits with 2).
  int (*run)(const ParsedArgs& args) = nullptr;
};

const Command& fk_command();
const Command& ik_command();
const Command& jac_command();
const Command& dyn_command();
const Command& verify_command();
const Command& report_command();
const Command& sim_command();
const Command& check_dh_command();

// Shared by `verify` and `report`: the options of the verification, and its body, which
// writes DIR/summary.json and DIR/report.md to --out or, without it, to `default_out_dir`
// (none when empty).
std::vector<OptionSpec> verification_options(const std::string& out_default);
int run_verification_command(const ParsedArgs& args, const std::string& default_out_dir);

}  // namespace puma::cli
