// Every program the project installs (puma and each analysis program) treats an unknown
// option and a non-finite number the same way: exit status 2, a message on stderr that names
// what was wrong, nothing on stdout; --help is exit 0 with the usage on stdout. The
// program-specific refusals are in tests/cli and tests/analysis/<program>; this file makes
// the table rows of README.md ("Bad input") hold for all programs, including new ones.
#include <gtest/gtest.h>

#include "programs_under_test.hpp"

namespace puma_bad_input_test {
namespace {

// `puma` takes its options after a command; the analysis programs take them directly
// (golden_traces after its mode).
std::vector<std::string> invocation(const std::string& program, std::vector<std::string> args) {
  if (program == "puma") args.insert(args.begin(), "fk");
  if (program == "golden_traces") args.insert(args.begin(), "compare");
  return args;
}

void expect_usage_error(const std::string& program, const std::string& path,
                        const std::vector<std::string>& args, const std::string& named) {
  const Outcome r = run_program(path, invocation(program, args));
  EXPECT_EQ(r.exit_code, 2) << program << " " << args[0] << "\nstdout: " << r.out
                            << "\nstderr: " << r.err;
  EXPECT_NE(r.err.find(named), std::string::npos)
      << program << ": stderr does not name '" << named << "'\nstderr: " << r.err;
  EXPECT_TRUE(r.out.empty()) << program << ": stdout: " << r.out;
}

TEST(BadInput, TheProgramListHasPumaAndTheAnalysisPrograms) {
  ASSERT_GE(kPrograms.size(), 2u);
  EXPECT_EQ(kPrograms.front().first, "puma");
}

TEST(BadInput, EveryProgramRejectsAnUnknownOptionWithExitTwoAndNamesIt) {
  for (const auto& [program, path] : kPrograms)
    EXPECT_NO_FATAL_FAILURE(
        expect_usage_error(program, path, {"--no-such-option"}, "--no-such-option"));
}

TEST(BadInput, EveryProgramEscapesTheControlCharactersOfAnArgumentItEchoes) {
  // ESC [ 2 J would clear the terminal, a newline forge a line of the log: shown as \xNN.
  for (const auto& [program, path] : kPrograms) {
    EXPECT_NO_FATAL_FAILURE(
        expect_usage_error(program, path, {"--no\x1b[2J\nsuch"}, "--no\\x1b[2J\\x0asuch"));
    const Outcome r = run_program(path, invocation(program, {"--no\x1b[2J\nsuch"}));
    EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << program << ": a raw escape";
    EXPECT_EQ(r.err.find("\nsuch"), std::string::npos) << program << ": a forged line";
  }
}

TEST(BadInput, EveryProgramRejectsAStrayArgumentWithExitTwo) {
  for (const auto& [program, path] : kPrograms) {
    const Outcome r = run_program(path, invocation(program, {"stray-argument"}));
    EXPECT_EQ(r.exit_code, 2) << program << "\nstdout: " << r.out << "\nstderr: " << r.err;
    EXPECT_FALSE(r.err.empty()) << program;
  }
}

TEST(BadInput, EveryProgramPrintsItsHelpAndExitsZero) {
  for (const auto& [program, path] : kPrograms) {
    const Outcome r = run_program(path, {"--help"});
    EXPECT_EQ(r.exit_code, 0) << program << "\nstderr: " << r.err;
    EXPECT_NE(r.out.find("usage"), std::string::npos) << program << "\nstdout: " << r.out;
  }
}

TEST(BadInput, EveryProgramRejectsANonFiniteOrMissingThreadCount) {
  for (const auto& [program, path] : kPrograms) {
    if (program == "puma") continue;  // `puma fk` has no --threads; tests/cli/test_args.cpp
    for (const char* bad : {"nan", "inf", "-1", "0", "two"})
      EXPECT_NO_FATAL_FAILURE(expect_usage_error(program, path, {"--threads", bad}, "--threads"));
    const Outcome r = run_program(path, invocation(program, {"--threads"}));
    EXPECT_EQ(r.exit_code, 2) << program << " --threads (no value)\nstderr: " << r.err;
  }
}

TEST(BadInput, EveryProgramTakesAnOptionValueAsAValueEvenHelpOrEmpty) {
  // `--threads -h` is a thread count of "-h" (bad), not a request for help; `--threads ""`
  // is no value. `puma`: Arguments.HelpGivenAsTheValueOfAnOptionIsAValueNotHelp,
  // Arguments.AnEmptyOptionValueIsRejected.
  for (const auto& [program, path] : kPrograms) {
    if (program == "puma") continue;
    for (const char* value : {"-h", ""})
      EXPECT_NO_FATAL_FAILURE(expect_usage_error(program, path, {"--threads", value}, "--threads"));
  }
}

}  // namespace
}  // namespace puma_bad_input_test
