// puma: the command-line reference tool for the PUMA 560 model (command_line.hpp). Exit
// status: 0 the computation ran (verify: every check passed), 1 a verify check failed,
// 2 bad usage or bad input (and a write that failed: a full disk, a closed stdout), 3 an
// internal error.
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "puma560/output/standard_streams.hpp"

namespace {

// The exit code of the run, unless what it printed on stdout did not all get there (exit 2):
// a full disk or a closed stdout must not look like a delivered result.
int checked_standard_output(const std::string& program, int code) {
  if (const std::optional<std::string> error = puma::standard_output_error()) {
    std::cerr << program << ": cannot write to standard output: " << *error << "\n";
    return puma::cli::kExitUsage;
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  puma::prepare_checked_output();
  std::string program = "puma";
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    return checked_standard_output(program, puma::cli::run_command_line(args, std::cerr, program));
  } catch (...) {
    std::cerr << program << ": internal error\n";
    return puma::cli::kExitInternal;
  }
}
