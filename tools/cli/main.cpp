// puma: the command-line reference tool for the PUMA 560 model. Dispatches to one file per
// subcommand and turns every error into a message on stderr and an exit code:
// 0 the computation ran (verify: every check passed), 1 a verify check failed,
// 2 bad usage or bad input (and a write that failed: a full disk, a closed stdout), 3 an
// internal error.
#include <array>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "command.hpp"
#include "puma560/model/model.hpp"
#include "puma560/output/atomic_file.hpp"
#include "puma560/output/printable.hpp"
#include "puma560/output/standard_streams.hpp"
#include "puma560/scenario/scenario.hpp"

namespace {

using puma::cli::Command;

constexpr int kExitUsage = 2;
constexpr int kExitInternal = 3;

std::array<const Command*, 8> commands() {
  return {&puma::cli::fk_command(),     &puma::cli::ik_command(),      &puma::cli::jac_command(),
          &puma::cli::dyn_command(),    &puma::cli::sim_command(),     &puma::cli::verify_command(),
          &puma::cli::report_command(), &puma::cli::check_dh_command()};
}

const Command* find_command(const std::string& name) {
  for (const Command* c : commands())
    if (c->spec.name == name) return c;
  return nullptr;
}

std::string version_text() {
  return std::string("puma ") + PUMA_VERSION + " (commit " + PUMA_GIT_COMMIT + ")\n";
}

std::string main_help() {
  std::string s =
      "usage: puma <command> [options]\n"
      "       puma --help | --version\n\n"
      "Reference tool for the PUMA 560 model (modified DH, Craig; SI units, angles in\n"
      "radians unless --deg).\n\ncommands:\n";
  for (const Command* c : commands()) {
    std::string name = c->spec.name;
    name.resize(10, ' ');
    s += "  " + name + c->spec.summary + "\n";
  }
  s += "\noptions:\n"
       "  -h, --help     print this help (or `puma <command> --help` for a command)\n"
       "  --version      print the version and the git commit it was built from\n\n"
       "Exit status: 0 when the computation ran (whatever the IK status; verify: every\n"
       "check passed), 1 when a verify check failed, 2 on bad usage or bad input (message\n"
       "on stderr), 3 on an internal error.\n";
  return s;
}

// `program` is set to "puma" or "puma CMD", for the messages of main().
int run(int argc, char** argv, std::string& program) {
  program = "puma";
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << main_help();
    return kExitUsage;
  }
  const std::string& first = args[0];
  if (first == "--help" || first == "-h" || first == "help") {
    if (first == "help" && args.size() > 1) {
      if (const Command* c = find_command(args[1])) {
        std::cout << puma::cli::help_text(c->spec);
        return 0;
      }
      std::cerr << "puma: unknown command '" << puma::printable(args[1]) << "'\n";
      return kExitUsage;
    }
    std::cout << main_help();
    return 0;
  }
  if (first == "--version") {
    std::cout << version_text();
    return 0;
  }
  const Command* command = find_command(first);
  if (!command) {
    std::cerr << "puma: unknown " << (first.rfind('-', 0) == 0 ? "option '" : "command '")
              << puma::printable(first) << "'\nRun 'puma --help' for the list of commands.\n";
    return kExitUsage;
  }
  program = "puma " + command->spec.name;
  const std::string prefix = program + ": ";
  // Every message goes through printable_message: a path or an argument inside it cannot
  // send control characters to the terminal.
  auto message = [](const std::exception& e) { return puma::printable_message(e.what()); };
  try {
    const puma::cli::ParsedArgs parsed =
        puma::cli::parse_args(command->spec, std::span(args).subspan(1));
    if (parsed.help) {
      std::cout << puma::cli::help_text(command->spec);
      return 0;
    }
    return command->run(parsed);
  } catch (const puma::cli::UsageError& e) {
    std::cerr << prefix << "error: " << message(e) << "\nRun 'puma " << command->spec.name
              << " --help' for usage.\n";
    return kExitUsage;
  } catch (const puma::ScenarioError& e) {
    std::cerr << prefix << "invalid scenario: " << message(e) << "\n";
    return kExitUsage;
  } catch (const puma::ModelError& e) {
    std::cerr << prefix << "invalid model: " << message(e) << "\n";
    return kExitUsage;
  } catch (const puma::WriteError& e) {
    std::cerr << prefix << message(e) << "\n";
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << prefix << "invalid input: " << message(e) << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << prefix << "internal error: " << message(e) << "\n";
    return kExitInternal;
  }
}

// The exit code of the run, unless what it printed on stdout did not all get there (exit 2):
// a full disk or a closed stdout must not look like a delivered result.
int checked_standard_output(const std::string& program, int code) {
  if (const std::optional<std::string> error = puma::standard_output_error()) {
    std::cerr << program << ": cannot write to standard output: " << *error << "\n";
    return kExitUsage;
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  puma::prepare_checked_output();
  std::string program = "puma";
  try {
    return checked_standard_output(program, run(argc, argv, program));
  } catch (...) {
    std::cerr << program << ": internal error\n";
    return kExitInternal;
  }
}
