// The equation_audit program as a user runs it: a tiny run (the smoke test of the default
// suite) with its files, byte-identical output across --threads, bad input refused with 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_program.hpp"

namespace {

using namespace puma::testing;

Outcome equation_audit(const std::vector<std::string>& args) {
  return run_program(EQUATION_AUDIT_BINARY, args);
}

TEST(EquationAuditProgram, SmokeRunWritesItsFilesAndTheErrata) {
  const TempDir dir;
  const auto errata = (dir.path() / "errata.md").string();
  const Outcome r = equation_audit(
      {"--samples", "5", "--seed", "2", "--out", dir.path().string(), "--errata", errata});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(1.2)-(1.76): 75/75"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unresolved: 0"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir.path() / "equation_audit.json"));
  EXPECT_EQ(j["format"], "puma560-equation-audit/1");
  EXPECT_EQ(j["settings"]["samples"], 5);
  EXPECT_GT(j["entries"].size(), 100u);
  EXPECT_NE(slurp(dir.path() / "equation_audit.md").find("| (1.56) |"), std::string::npos);
  EXPECT_NE(slurp(errata).find("GENERATED FILE"), std::string::npos);
}

TEST(EquationAuditProgram, OutputIsByteIdenticalForAnyThreadCount) {
  EXPECT_TRUE(same_files_for_any_thread_count(EQUATION_AUDIT_BINARY, {"--samples", "10", "--quiet"},
                                              {"equation_audit.json", "equation_audit.md"},
                                              {"1", "4"}));
}

TEST(EquationAuditProgram, RefusesBadInputWithExitStatusTwo) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--samples", "0"}, {"--threads", "x"}, {"--bogus"}}) {
    const Outcome r = equation_audit(args);
    EXPECT_EQ(r.exit_code, 2) << args[0];
    EXPECT_NE(r.err.find("equation_audit:"), std::string::npos) << r.err;
  }
}

}  // namespace
