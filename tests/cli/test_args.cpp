// Bad usage and bad input: exit code 2, a message on stderr naming the problem, nothing
// on stdout.
#include <gtest/gtest.h>

#include "run_puma.hpp"

namespace puma_cli_test {
namespace {

void expect_usage_error(const std::vector<std::string>& args, const std::string& message) {
  const Outcome r = run_puma(args);
  std::string cmd;
  for (const std::string& a : args) cmd += a + " ";
  EXPECT_EQ(r.exit_code, 2) << cmd << "\nstdout: " << r.out;
  EXPECT_NE(r.err.find(message), std::string::npos) << cmd << "\nstderr: " << r.err;
  EXPECT_TRUE(r.out.empty()) << cmd << "\nstdout: " << r.out;
}

TEST(Arguments, NanOrInfInAJointVectorIsRejected) {
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "Infinity"}) {
    EXPECT_NO_FATAL_FAILURE(expect_usage_error({"fk", "--q", std::string("0,0,") + bad + ",0,0,0"},
                                               "not a finite number"));
    EXPECT_NO_FATAL_FAILURE(
        expect_usage_error({"jac", "--q", std::string("0 0 0 0 0 ") + bad}, "--q"));
  }
}

TEST(Arguments, GarbageInAJointVectorIsRejected) {
  for (const char* bad : {"abc", "0x1", "1.2.3", "1e", "--", "0.5rad", "1e999"})
    EXPECT_NO_FATAL_FAILURE(
        expect_usage_error({"fk", "--q", std::string("0,0,0,0,0,") + bad}, "--q: entry 6"));
}

TEST(Arguments, WrongNumberOfJointAnglesIsRejected) {
  EXPECT_NO_FATAL_FAILURE(
      expect_usage_error({"fk", "--q", "0,0,0,0,0"}, "expected 6 numbers, got 5"));
  EXPECT_NO_FATAL_FAILURE(
      expect_usage_error({"fk", "--q", "0 0 0 0 0 0 0"}, "expected 6 numbers, got 7"));
  EXPECT_NO_FATAL_FAILURE(
      expect_usage_error({"jac", "--q", "0", "0", "0", "0", "0", "0", "0"}, "got 7"));
}

TEST(Arguments, EmptyEntryIsRejected) {
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"fk", "--q", "0,,0,0,0,0,0"}, "empty entry"));
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"fk", "--q", "0,0,0,0,0,0,"}, "empty entry"));
}

TEST(Arguments, SeedOfIkIsValidatedLikeQ) {
  EXPECT_NO_FATAL_FAILURE(expect_usage_error(
      {"ik", "--pose", "1 0 0 0.5 0 1 0 0.2 0 0 1 0.3", "--seed", "0 0 nan 0 0 0"}, "--seed"));
  EXPECT_NO_FATAL_FAILURE(expect_usage_error(
      {"ik", "--pose", "1 0 0 0.5 0 1 0 0.2 0 0 1 0.3", "--seed", "0 0 0"}, "expected 6 numbers"));
  // 1e16 rad once looped for ever in the angle wrap at a wrist-singular pose (theta4 is taken
  // from the seed there): seeds are bounded, in radians and in degrees.
  for (const char* seed : {"0 0 0 1e16 0 0", "0 0 0 1000.001 0 0", "-1e10 0 0 0 0 0"})
    EXPECT_NO_FATAL_FAILURE(expect_usage_error(
        {"ik", "--pose", "1 0 0 0.5 0 1 0 0.2 0 0 1 0.3", "--seed", seed}, "beyond +-1000 rad"));
  EXPECT_NO_FATAL_FAILURE(expect_usage_error(
      {"ik", "--pose", "1 0 0 0.5 0 1 0 0.2 0 0 1 0.3", "--deg", "--seed", "0 0 0 60000 0 0"},
      "--seed: entry 4 is beyond +-1000 rad"));
}

TEST(Arguments, UnknownOptionIsRejected) {
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"fk", "--q", "0,0,0,0,0,0", "--frobnicate"},
                                             "unknown option '--frobnicate'"));
  EXPECT_NO_FATAL_FAILURE(
      expect_usage_error({"jac", "--q", "0,0,0,0,0,0", "--limits"}, "unknown option '--limits'"));
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"--frobnicate"}, "unknown option '--frobnicate'"));
}

TEST(Arguments, UnknownSubcommandIsRejected) {
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"dance"}, "unknown command 'dance'"));
}

TEST(Arguments, NoArgumentsIsBadUsage) {
  const Outcome r = run_puma({});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("usage"), std::string::npos) << r.err;
}

TEST(Arguments, MissingRequiredOptionIsRejected) {
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"fk", "--json"}, "missing required option --q"));
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"ik", "--json"}, "missing required option --pose"));
}

TEST(Arguments, MissingValueIsRejected) {
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"fk", "--q"}, "needs a value"));
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"fk", "--q", "--json"}, "needs a value"));
  EXPECT_NO_FATAL_FAILURE(
      expect_usage_error({"fk", "--q", "0,0,0,0,0,0", "--tool"}, "needs a value"));
}

TEST(Arguments, RepeatedOptionIsRejected) {
  EXPECT_NO_FATAL_FAILURE(
      expect_usage_error({"fk", "--q", "0,0,0,0,0,0", "--q", "1,1,1,1,1,1"}, "more than once"));
}

TEST(Arguments, BadToolLengthIsRejected) {
  EXPECT_NO_FATAL_FAILURE(
      expect_usage_error({"fk", "--q", "0,0,0,0,0,0", "--tool", "nan"}, "--tool"));
  EXPECT_NO_FATAL_FAILURE(
      expect_usage_error({"fk", "--q", "0,0,0,0,0,0", "--tool", "ten"}, "--tool"));
}

TEST(Arguments, StrayPositionalArgumentIsRejected) {
  EXPECT_NO_FATAL_FAILURE(expect_usage_error(
      {"jac", "--frame", "base", "extra", "--q", "0,0,0,0,0,0"}, "unexpected argument"));
}

TEST(Arguments, FlagWithAValueIsRejected) {
  EXPECT_NO_FATAL_FAILURE(
      expect_usage_error({"fk", "--q", "0,0,0,0,0,0", "--json=yes"}, "takes no value"));
}

TEST(Arguments, NegativeNumbersAreValuesNotOptions) {
  const Outcome r = run_puma(
      {"fk", "--q", "-0.1", "-0.2", "-0.3", "-0.4", "-0.5", "-0.6", "--tool", "-0.05", "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace puma_cli_test
