// Fuzz target: the `puma` command line (tools/cli): the vector, number and integer readers
// (parse_numbers, parse_finite, parse_integer) and whole invocations of the fk, ik, jac and
// dyn subcommands — the command line as `puma` reads it (run_command_line: CLI11 over their
// real option declarations), then the command body, which reads joint vectors, the 12-number
// --pose (ik) and --tool, and hands them to the library (inverse_kinematics validates the
// pose).
//
// Input: the first byte chooses the reader or the subcommand, the rest is the text; for a
// subcommand it is split into argv tokens at '\n'. --model is dropped (it names a file; the
// model file parser has its own target). Output of the commands goes to /dev/null.
// Documented errors are exit 2 (UsageError, ModelError, std::invalid_argument: the parse_*
// readers throw UsageError); an internal error (exit 3: another exception), a crash or a
// sanitizer report is a bug.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "fuzz_input.hpp"
#include "puma560/model/model.hpp"
#include "typed_options.hpp"

namespace {

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> tokens;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t nl = text.find('\n', start);
    const std::size_t end = nl == std::string::npos ? text.size() : nl;
    std::string t = text.substr(start, end - start);
    if (t.rfind("--model", 0) != 0) tokens.push_back(std::move(t));
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  return tokens;
}

void run(const std::string& command, const std::string& text) {
  std::vector<std::string> args = {command};
  for (std::string& t : split_lines(text)) args.push_back(std::move(t));
  std::ostringstream err;
  std::string program;
  if (puma::cli::run_command_line(args, err, program) == puma::cli::kExitInternal) {
    std::fprintf(stderr, "%s", err.str().c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > puma::fuzz::kMaxInputBytes) return 0;
  static const bool quiet = std::freopen("/dev/null", "w", stdout) != nullptr;
  (void)quiet;
  const unsigned mode = data[0] % 8;
  const std::string text = puma::fuzz::as_text(data + 1, size - 1);
  try {
    switch (mode) {
      case 0: (void)puma::cli::parse_numbers(text, 6, "--q"); break;
      case 1: (void)puma::cli::parse_numbers(text, 12, "--pose"); break;
      case 2: (void)puma::cli::parse_finite(text, "--tool"); break;
      case 3: (void)puma::cli::parse_integer(text, 1, 1000000, "--samples"); break;
      case 4: run("fk", text); break;
      case 5: run("ik", text); break;
      case 6: run("jac", text); break;
      case 7: run("dyn", text); break;
    }
  } catch (const puma::cli::UsageError&) {
  } catch (const puma::ModelError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
