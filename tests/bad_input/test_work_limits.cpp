// README.md, "Bad input", row "unbounded work or memory", the analysis programs' side: every
// count an option takes (samples, boxes, grid cells, list items) has a stated upper bound, and
// the options that are lengths of time or space a stated range. Beyond it is bad usage (exit 2
// naming the option) before any work: `ik_verify --samples 1e11` was std::bad_alloc (exit 3),
// `lyapunov_check --end-time 1e300` std::terminate in a worker thread (SIGABRT),
// `ik_verify --tool 1e300` a report of nulls with exit 0. Every option a program's --help
// names is one it accepts (worst_case listed --simulation-log-interval and refused it).
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "programs_under_test.hpp"

namespace puma_bad_input_test {
namespace {

struct Refused {
  std::string program;
  std::vector<std::string> args;
  std::string message;  // a part of the error message
};

// Exit 2, the message, nothing on stdout; else the failure, naming the command line.
::testing::AssertionResult refused(const Refused& c, const TempDir& dir) {
  std::vector<std::string> args = c.args;
  const std::string out = (dir.path() / (c.program + "_out")).string();
  args.insert(args.end(), {"--out", out});
  const std::string program = path_of(c.program);
  if (program.empty()) return ::testing::AssertionFailure() << "no program " << c.program;
  const Outcome r = run_program(program, args);
  std::string line = c.program;
  for (const std::string& a : c.args) line += " " + a;
  if (r.exit_code != 2)
    return ::testing::AssertionFailure() << line << ": exit " << r.exit_code << "\n" << r.err;
  if (r.err.find(c.message) == std::string::npos)
    return ::testing::AssertionFailure() << line << ": stderr lacks '" << c.message << "'\n"
                                         << r.err;
  if (!r.out.empty())
    return ::testing::AssertionFailure() << line << ": printed a result\n" << r.out;
  return ::testing::AssertionSuccess();
}

TEST(BadInput, EveryCountAnAnalysisProgramTakesHasAStatedUpperBound) {
  const TempDir dir;
  const std::vector<Refused> cases = {
      {"ik_verify", {"--samples", "100000001"}, "--samples expects an integer in [1, 100000000]"},
      {"ik_verify", {"--samples", "100000000000"}, "--samples expects an integer in"},
      {"ik_verify", {"--numeric-samples", "1000001"}, "--numeric-samples expects an integer in"},
      {"ik_verify", {"--numeric-starts", "100001"}, "--numeric-starts expects an integer in"},
      {"ik_verify", {"--threads", "1025"}, "--threads expects an integer in [1, 1024]"},
      {"lyapunov_check", {"--samples", "10000001"}, "--samples expects an integer in"},
      {"lyapunov_check", {"--bound-samples", "10000001"}, "--bound-samples expects an integer in"},
      {"lyapunov_check",
       {"--certify-divisions", "9"},
       "--certify-divisions expects an integer in [2, 8]"},
      {"lyapunov_check",
       {"--certify-divisions", "1"},
       "--certify-divisions expects an integer in [2, 8]"},
      {"lyapunov_check",
       {"--certify-max-boxes", "1000001"},
       "--certify-max-boxes expects an integer in [1, 1000000]"},
      {"lyapunov_check", {"--identity-samples", "1000001"}, "--identity-samples expects"},
      {"workspace", {"--samples", "100000", "--levels", "5"}, "N 4^(L-1), must be at most 1e7"},
      {"workspace", {"--samples", "10000", "--levels", "8"}, "N 4^(L-1), must be at most 1e7"},
      {"workspace",
       {"--orientations", "100000", "--dexterity-positions", "10000000"},
       "K M must be at most 1e8 tests"},
      {"ik_verify",
       {"--numeric-samples", "1000000", "--numeric-starts", "100000"},
       "M K must be at most 1e7 solves"},
      {"singularity_map", {"--grid", "4001"}, "--grid expects an integer in [8, 4000]"},
      {"normal_mobility", {"--samples", "100000001"}, "--samples expects an integer in"},
      {"equation_audit", {"--samples", "1000001"}, "--samples expects an integer in"},
      {"worst_case", {"--box-evaluations", "10000001"}, "--box-evaluations expects an integer in"},
      {"worst_case", {"--refine", "100001"}, "--refine expects an integer in"},
  };
  for (const Refused& c : cases) EXPECT_TRUE(refused(c, dir));
}

TEST(BadInput, LengthsOfTimeAndSpaceAnAnalysisProgramTakesHaveAStatedRange) {
  const TempDir dir;
  const std::vector<Refused> cases = {
      {"ik_verify", {"--tool", "1e300"}, "--tool expects a tool length in [0, 5] m"},
      {"ik_verify", {"--tool", "5.001"}, "--tool expects a tool length in [0, 5] m"},
      {"lyapunov_check",
       {"--end-time", "1e300"},
       "--end-time expects a run length in [0.001, 1000] s"},
      {"lyapunov_check", {"--end-time", "1e-300"}, "--end-time expects a run length"},
      {"worst_case", {"--simulation-log-interval", "1e-9"}, "--simulation-log-interval expects"},
  };
  for (const Refused& c : cases) EXPECT_TRUE(refused(c, dir));
}

// An empty selection runs nothing and reports success; a repeated one runs twice; a list
// without bound is unbounded work.
TEST(BadInput, AnEmptyRepeatedOrOverlongListIsBadUsageNamingTheOption) {
  const TempDir dir;
  std::string many_heights = "0";
  for (int i = 1; i <= 100; ++i) many_heights += "," + std::to_string(i * 0.01);
  const std::vector<Refused> cases = {
      {"worst_case", {"--tasks", "planar,planar"}, "--tasks: 'planar' given twice"},
      {"worst_case", {"--tasks", "planar,"}, "--tasks: an empty item in 'planar,'"},
      {"worst_case", {"--box-percents", "50,50"}, "--box-percents: '50' given twice"},
      {"worst_case", {"--box-percents", "50,5e1"}, "--box-percents: 5e1 given twice"},
      {"worst_case", {"--box-percents", ",10"}, "--box-percents: an empty item"},
      {"workspace", {"--heights", "0,0"}, "--heights: '0' given twice"},
      {"workspace", {"--heights", "0,0.0"}, "--heights: a height given twice"},
      {"workspace", {"--heights", "0,,0.1"}, "--heights: an empty item in '0,,0.1'"},
      {"workspace", {"--heights", many_heights}, "--heights: at most 100 items, got 101"},
  };
  for (const Refused& c : cases) EXPECT_TRUE(refused(c, dir));
}

// Each option of a program's --help is given with a placeholder value and followed by an
// unknown argument, so that the run stops at parsing whatever the option does: exit 2, and
// the refusal must not be the option itself ("unknown argument '--x'").
TEST(BadInput, EveryOptionAnAnalysisProgramsHelpNamesIsOneItAccepts) {
  const std::regex option_re("--[a-z][a-z0-9-]*");
  int checked = 0;
  for (const auto& [program, path] : kPrograms) {
    if (program == "puma") continue;  // its commands' options: tests/cli (Arguments.*)
    const Outcome help = run_program(path, {"--help"});
    ASSERT_EQ(help.exit_code, 0) << program;
    std::set<std::string> options;
    for (auto it = std::sregex_iterator(help.out.begin(), help.out.end(), option_re);
         it != std::sregex_iterator(); ++it)
      options.insert(it->str());
    options.erase("--help");
    EXPECT_FALSE(options.empty()) << program;
    for (const std::string& option : options) {
      // golden_traces takes a mode first; its --variant DIR takes a LABEL too.
      std::vector<std::string> args = {option, "placeholder-value", "--frobnicate", "--frobnicate"};
      if (program == "golden_traces") args.insert(args.begin(), "compare");
      const Outcome r = run_program(path, args);
      EXPECT_EQ(r.exit_code, 2) << program << " " << option << "\nstderr: " << r.err;
      EXPECT_EQ(r.err.find("unknown argument '" + option + "'"), std::string::npos)
          << program << " --help names " << option << ", which it refuses\n"
          << r.err;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

// The last of two values silently won ("--samples 10 --samples 20" ran 20): an option given
// twice is bad usage in every analysis program, as in puma.
TEST(BadInput, EveryAnalysisProgramRefusesAnOptionGivenTwice) {
  const TempDir dir;
  const std::string out = (dir.path() / "out").string();
  for (const auto& [program, path] : kPrograms) {
    if (program == "puma") continue;  // Arguments.RepeatedOptionIsRejected
    std::vector<std::string> args = {"--out", out, "--out", out};
    if (program == "golden_traces") args.insert(args.begin(), "compare");
    const Outcome r = run_program(path, args);
    EXPECT_EQ(r.exit_code, 2) << program << "\nstderr: " << r.err;
    EXPECT_NE(r.err.find("option --out given more than once"), std::string::npos)
        << program << "\nstderr: " << r.err;
  }
}

}  // namespace
}  // namespace puma_bad_input_test
