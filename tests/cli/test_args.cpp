// Bad usage and bad input: exit code 2, a message on stderr naming the problem, nothing
// on stdout.
#include <filesystem>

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
  EXPECT_TRUE(contains(r.err, "usage"));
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
  // CLI11 reads these two as the bare flag; they are a value all the same.
  EXPECT_NO_FATAL_FAILURE(
      expect_usage_error({"fk", "--q", "0,0,0,0,0,0", "--json=true"}, "takes no value"));
  EXPECT_NO_FATAL_FAILURE(
      expect_usage_error({"fk", "--deg=", "--q", "0,0,0,0,0,0"}, "option --deg takes no value"));
}

TEST(Arguments, HelpGivenAsTheValueOfAnOptionIsAValueNotHelp) {
  // `-h` where a value is expected is that value: a bad joint vector, a bad count...
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"fk", "--q", "-h"}, "--q: entry 1 '-h'"));
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"verify", "--samples", "-h"}, "--samples"));
  EXPECT_NO_FATAL_FAILURE(
      expect_usage_error({"fk", "--q", "0,0,0,0,0,0", "--tool", "-h"}, "--tool: '-h'"));
  // ... or a folder named "-h".
  const TempDir dir;
  const Outcome r = run_puma({"check-dh", "--out", "-h"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("usage:"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "-h" / "check_dh.json"));
  // Where an option may stand it is still help.
  for (const char* help : {"-h", "--help"})
    EXPECT_NE(run_puma({"fk", "--q", "0", "0", "0", "0", "0", "0", help}).out.find("usage:"),
              std::string::npos);
}

TEST(Arguments, AnEmptyOptionValueIsRejected) {
  // No option means anything by an empty value: `verify --out ""` is not the current folder.
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"verify", "--samples", "5", "--out", ""}, "--out"));
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"check-dh", "--out="}, "--out"));
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"fk", "--q", "0,0,0,0,0,0", "--tool", ""}, "--tool"));
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"sim", "--check", "x.json", "--out", ""}, "--out"));
}

TEST(Arguments, ControlCharactersOfAnArgumentAreEscapedInMessages) {
  // An argument or a file name echoed in a message cannot drive the terminal (ESC [ 2 J
  // clears the screen) or forge a line of a log.
  struct Case {
    std::vector<std::string> args;
    std::string shown;
  };
  for (const Case& c :
       {Case{{"fk", "--q", "0 0 \x1b[2J 0 0 0"}, "'\\x1b[2J'"},
        Case{{"fk", "--frob\nnicate"}, "'--frob\\x0anicate'"},
        Case{{"dance\x1b[2J"}, "'dance\\x1b[2J'"},
        Case{{"check-dh", "--model", "/nonexistent/m\x1b]0;title\x07.json"}, "m\\x1b]0;title\\x07"},
        Case{{"sim", "/nonexistent/s\x1b[31m.json"}, "s\\x1b[31m.json"},
        Case{{"report", "--only", "verify,\x1b[2J"}, "'\\x1b[2J'"}}) {
    const Outcome r = run_puma(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args[0] << "\n" << r.err;
    EXPECT_NE(r.err.find(c.shown), std::string::npos) << c.args[0] << "\nstderr: " << r.err;
    for (const char control : {'\x1b', '\x07'})
      EXPECT_EQ(r.err.find(control), std::string::npos) << c.args[0] << ": a raw control character";
    // The message itself stays one line per line: no forged line from the argument.
    EXPECT_EQ(r.err.find("\nnicate"), std::string::npos) << r.err;
  }
}

TEST(Arguments, HelpInThePlaceOfAValueIsHelp) {
  // `--help` cannot be a value (it starts with --): the value is missing and help is asked.
  const Outcome r = run_puma({"fk", "--q", "--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("usage: puma fk", 0), 0u) << r.out;
}

TEST(Arguments, ANumberThatLooksLikeAnOptionInsideAListIsRefusedWithTheWayToWriteIt) {
  // After the first entry of a list, "-.5" reads as the short option "-." (CLI11).
  EXPECT_NO_FATAL_FAILURE(expect_usage_error({"fk", "--q", "0", "0", "0", "0", "0", "-.5"},
                                             "unexpected argument '-.5' (in a list"));
  EXPECT_EQ(run_puma({"fk", "--q", "0 0 0 0 0 -.5"}).exit_code, 0);
  EXPECT_EQ(run_puma({"fk", "--q", "-.5", "0", "0", "0", "0", "-0.5"}).exit_code, 0);
}

TEST(Arguments, NegativeNumbersAreValuesNotOptions) {
  const Outcome r = run_puma(
      {"fk", "--q", "-0.1", "-0.2", "-0.3", "-0.4", "-0.5", "-0.6", "--tool", "-0.05", "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace puma_cli_test
