// --help documents every command and every option; --version names version and commit.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>

#include "run_puma.hpp"

namespace puma_cli_test {
namespace {

// The options of each command, as the contract lists them.
const std::map<std::string, std::vector<std::string>> kOptions = {
    {"fk", {"--q", "--deg", "--tool", "--model", "--json"}},
    {"ik",
     {"--pose", "--tool", "--limits", "--seed", "--seed-metric", "--deg", "--model", "--json"}},
    {"jac", {"--q", "--deg", "--tool", "--frame", "--point", "--model", "--json"}},
    {"dyn",
     {"--q", "--qd", "--qdd", "--deg", "--no-motor-inertia", "--no-friction", "--wrench", "--tool",
      "--model", "--json"}},
    {"verify", {"--samples", "--seed", "--model", "--json", "--out"}},
    {"report", {"--out", "--quick", "--threads", "--only", "--source", "--quiet"}},
    {"sim", {"--out", "--quiet", "--check"}},
    {"check-dh", {"--model", "--reference", "--json", "--out"}},
};

TEST(Help, MainHelpListsEveryCommandAndExitsZero) {
  for (const char* flag : {"--help", "-h"}) {
    const Outcome r = run_puma({flag});
    EXPECT_EQ(r.exit_code, 0);
    for (const auto& [cmd, opts] : kOptions)
      EXPECT_NE(r.out.find("  " + cmd + " "), std::string::npos) << cmd << "\n" << r.out;
    EXPECT_NE(r.out.find("--version"), std::string::npos);
  }
}

// The command list of `puma --help` is exactly the commands above: a new subcommand must be
// added here (and so gets the option checks below), and none is listed twice.
TEST(Help, MainHelpListsExactlyTheKnownCommands) {
  const std::string out = run_puma({"--help"}).out;
  const auto start = out.find("commands:\n");
  ASSERT_NE(start, std::string::npos) << out;
  const auto end = out.find("\n\n", start);
  std::istringstream lines(out.substr(start, end - start));
  std::string line;
  std::getline(lines, line);  // "commands:"
  std::vector<std::string> listed;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string name;
    words >> name;
    listed.push_back(name);
  }
  std::vector<std::string> known;
  known.reserve(kOptions.size());
  for (const auto& [cmd, opts] : kOptions) known.push_back(cmd);
  std::vector<std::string> sorted = listed;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, known) << out;
  // Every listed command answers its own --help.
  for (const std::string& cmd : listed) EXPECT_EQ(run_puma({cmd, "--help"}).exit_code, 0) << cmd;
}

TEST(Help, EveryCommandHelpMentionsEachOfItsOptions) {
  for (const auto& [cmd, opts] : kOptions) {
    const Outcome r = run_puma({cmd, "--help"});
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_EQ(r.out.rfind("usage: puma " + cmd, 0), 0u) << r.out;
    for (const std::string& o : opts) {
      // In the usage line and in the option list.
      const auto first = r.out.find(o);
      ASSERT_NE(first, std::string::npos) << cmd << " lacks " << o << "\n" << r.out;
      EXPECT_NE(r.out.find("\n  " + o, first), std::string::npos)
          << cmd << ": " << o << " is not described\n"
          << r.out;
    }
    EXPECT_NE(r.out.find("--help"), std::string::npos);
  }
}

TEST(Help, HelpWinsOverOtherArgumentsAndHelpCommandIsTheSame) {
  const Outcome a = run_puma({"fk", "--q", "garbage", "--help"});
  EXPECT_EQ(a.exit_code, 0);
  const Outcome b = run_puma({"help", "fk"});
  EXPECT_EQ(b.exit_code, 0);
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(run_puma({"help", "nosuch"}).exit_code, 2);
}

TEST(Help, DegreesHelpSaysOutputStaysInRadians) {
  for (const char* cmd : {"fk", "jac", "ik", "dyn"}) {
    const Outcome r = run_puma({cmd, "--help"});
    EXPECT_NE(r.out.find("radians"), std::string::npos) << cmd;
  }
}

TEST(Help, HelpDocumentsTheExitCodes) {
  for (const auto& [cmd, opts] : kOptions)
    EXPECT_NE(run_puma({cmd, "--help"}).out.find("Exit status"), std::string::npos) << cmd;
}

TEST(Version, PrintsVersionAndCommit) {
  const Outcome r = run_puma({"--version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, std::string("puma ") + PUMA_EXPECTED_VERSION + " (commit " +
                       PUMA_EXPECTED_COMMIT + ")\n");
}

TEST(Version, CommitIsAGitHashWhenBuiltFromACheckout) {
  // "unknown" only when the source was not a git checkout; a checkout gives 12 hex digits.
  const std::string commit = PUMA_EXPECTED_COMMIT;
  if (commit == "unknown") GTEST_SKIP() << "built outside a git checkout";
  EXPECT_EQ(commit.size(), 12u) << commit;
  EXPECT_EQ(commit.find_first_not_of("0123456789abcdef"), std::string::npos) << commit;
}

}  // namespace
}  // namespace puma_cli_test
