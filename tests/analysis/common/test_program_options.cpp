// analysis/common/program_options.hpp: the shared options of the analysis programs on CLI11.
// Each refusal is checked word for word, as README.md ("Bad input") and the programs' tests
// quote them; a CLI11 upgrade that rewords its errors fails here first.
#include "program_options.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace pa = puma::analysis;

// The message parse() refuses `args` with; "" when it accepts them, "HELP" after --help.
std::string refusal(CLI::App& app, std::vector<std::string> args) {
  args.insert(args.begin(), "prog");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  try {
    pa::parse(app, static_cast<int>(argv.size()), argv.data());
  } catch (const pa::InputError& e) {
    return e.what();
  } catch (const pa::HelpShown&) {
    return "HELP";
  }
  return "";
}

// A program with one option of each kind.
struct Program {
  CLI::App app{"Does things.", "prog"};
  std::filesystem::path out = "reports/prog";
  int samples = 5;
  std::uint64_t seed = 1;
  double tool_m = 0.1;
  std::string model;
  std::string tasks = "planar,sphere";
  bool quiet = false;
  Program() {
    pa::set_help(app, "Exit status: 0 when it ran.\n");
    pa::add_out_option(app, out);
    pa::add_samples_option(app, samples, 1, 100, "random states");
    pa::add_seed_option(app, seed);
    pa::add_number_option(app, "--tool", tool_m,
                          {.lo = 0, .hi = 5, .what = "a tool length", .unit = "m"}, "L6",
                          "the tool length");
    pa::add_model_option(app, model);
    pa::add_value_option(app,
                         {.name = "--tasks",
                          .placeholder = "LIST",
                          .help = "the tasks",
                          .check = pa::list_of(2, pa::one_of({"planar", "sphere"}))},
                         [this](const std::string& v) { tasks = v; });
    pa::add_quiet_option(app, quiet);
  }
};

// A command line and the message parse() refuses it with.
struct Refusal {
  std::vector<std::string> args;
  std::string message;
};

// Parses each case's command line on a fresh Program: success when every case is refused with
// exactly its message; otherwise every case that was not, with the message it got.
::testing::AssertionResult refused_as_stated(const std::vector<Refusal>& cases) {
  std::string wrong;
  for (const Refusal& c : cases) {
    Program p;
    std::string line = "prog";
    for (const std::string& a : c.args) line += " " + a;
    const std::string got = refusal(p.app, c.args);
    if (got != c.message)
      wrong += "\n  " + line + ": got \"" + got + "\", expected \"" + c.message + "\"";
  }
  if (wrong.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "refusals not as stated:" << wrong;
}

TEST(ProgramOptions, AcceptedValuesAreStoredAsDecimalNumbers) {
  Program p;
  EXPECT_EQ(refusal(p.app, {"--samples", "010", "--seed", "18446744073709551615", "--tool", "0.3",
                            "--out", "x", "--quiet"}),
            "");
  EXPECT_EQ(p.samples, 10);  // not octal 8 (CLI11's own conversion reads base 0)
  EXPECT_EQ(p.seed, UINT64_MAX);
  EXPECT_EQ(p.tool_m, std::stod("0.3"));  // exactly std::stod's double, not a long double's
  EXPECT_EQ(p.out, "x");
  EXPECT_TRUE(p.quiet);
}

TEST(ProgramOptions, DefaultsStayWhenAnOptionIsNotGiven) {
  Program p;
  EXPECT_EQ(refusal(p.app, {}), "");
  EXPECT_EQ(p.samples, 5);
  EXPECT_EQ(p.out, "reports/prog");
  EXPECT_FALSE(p.quiet);
}

TEST(ProgramOptions, AValueOutOfRangeIsRefusedNamingTheOptionAndTheRange) {
  for (const char* bad : {"0", "101", "many", "12x", "0x10", "1e2", " "}) {
    Program p;
    EXPECT_EQ(refusal(p.app, {"--samples", bad}),
              std::string("--samples expects an integer in [1, 100], got '") + bad + "'");
  }
  for (const char* bad : {"1e300", "-0.1", "5.001", "nan", "inf", "x"}) {
    Program p;
    EXPECT_EQ(refusal(p.app, {"--tool", bad}),
              std::string("--tool expects a tool length in [0, 5] m, got '") + bad + "'");
  }
  Program p;
  EXPECT_EQ(refusal(p.app, {"--seed", "-4"}), "--seed expects a non-negative integer, got '-4'");
}

TEST(ProgramOptions, AnOptionGivenTwiceIsRefused) {
  EXPECT_TRUE(refused_as_stated({
      {{"--out", "x", "--out", "x"}, "option --out given more than once"},
      {{"--quiet", "--quiet"}, "option --quiet given more than once"},
      {{"--samples", "3", "--samples", "4"}, "option --samples given more than once"},
  }));
}

TEST(ProgramOptions, AnOptionDeclaredRepeatableMayBeGivenTwice) {
  CLI::App app{"", "prog"};
  pa::set_help(app, "");
  std::vector<std::string> labels;
  app.add_option("--label", labels, "a label")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  EXPECT_EQ(refusal(app, {"--label", "a", "--label", "b"}), "");
  EXPECT_EQ(labels, (std::vector<std::string>{"a", "b"}));
}

TEST(ProgramOptions, ARepeatableOptionOfTwoValuesNeedsBothEachTime) {
  CLI::App app{"", "prog"};
  pa::set_help(app, "");
  std::vector<std::pair<std::string, std::string>> variants;
  app.add_option("--variant", variants, "a folder and its label")
      ->type_name("DIR LABEL")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  EXPECT_EQ(refusal(app, {"--variant", "a", "label a", "--variant", "b"}),
            "option --variant needs 2 values DIR LABEL");
  variants.clear();
  EXPECT_EQ(refusal(app, {"--variant", "a", "-h", "--variant", "b", "label b"}), "");
  EXPECT_EQ(variants,
            (std::vector<std::pair<std::string, std::string>>{{"a", "-h"}, {"b", "label b"}}));
}

TEST(ProgramOptions, AMissingOrEmptyValueIsRefusedNamingTheOption) {
  EXPECT_TRUE(refused_as_stated({
      {{"--samples"}, "option --samples needs a value N"},
      {{"--out", ""}, "option --out needs a value DIR, got an empty one"},
      {{"--samples", ""}, "option --samples needs a value N, got an empty one"},
      {{"--quiet=yes"}, "option --quiet takes no value"},
      // CLI11 reads these two as the bare flag; they are a value all the same.
      {{"--quiet=true"}, "option --quiet takes no value"},
      {{"--quiet="}, "option --quiet takes no value"},
  }));
}

TEST(ProgramOptions, AnUnknownOrStrayArgumentIsRefusedNamingIt) {
  EXPECT_TRUE(refused_as_stated({
      {{"--frobnicate"}, "unknown argument '--frobnicate' (see --help)"},
      {{"--out", "x", "stray", "--frobnicate"}, "unknown argument 'stray' (see --help)"},
      {{"--no\x1b[2J\nsuch"}, "unknown argument '--no\\x1b[2J\\x0asuch' (see --help)"},
      {{"-x"}, "unknown argument '-x' (see --help)"},
      {{"--"}, "unknown argument '--' (see --help)"},
      {{"--out", "x", "--", "--samples", "3"}, "unknown argument '--' (see --help)"},
  }));
}

TEST(ProgramOptions, HelpAsTheValueOfAnOptionIsThatValue) {
  Program a;
  EXPECT_EQ(refusal(a.app, {"--out", "-h"}), "");
  EXPECT_EQ(a.out, "-h");
  Program b;
  EXPECT_EQ(refusal(b.app, {"--samples", "--help"}),
            "--samples expects an integer in [1, 100], got '--help'");
}

TEST(ProgramOptions, AListRefusesEmptyRepeatedSurplusAndUnknownItems) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"planar,", "--tasks: an empty item in 'planar,'"},
      {",planar", "--tasks: an empty item in ',planar'"},
      {"planar,planar", "--tasks: 'planar' given twice"},
      {"planar,sphere,circle", "--tasks: at most 2 items, got 3"},
      {"circle", "--tasks expects planar or sphere, got 'circle'"},
  };
  for (const auto& [value, message] : cases) {
    Program p;
    EXPECT_EQ(refusal(p.app, {"--tasks", value}), message) << value;
  }
  Program p;
  EXPECT_EQ(refusal(p.app, {"--tasks", "sphere"}), "");
  EXPECT_EQ(pa::split_list(p.tasks), (std::vector<std::string>{"sphere"}));
  EXPECT_EQ(pa::split_list("a,b,c"), (std::vector<std::string>{"a", "b", "c"}));
}

TEST(ProgramOptions, ExcludedOptionsAreRefusedTogether) {
  CLI::App app{"", "prog"};
  pa::set_help(app, "");
  std::string variants;
  bool none = false;
  CLI::Option* v = pa::add_path_option(app, "--variants", variants, "DIR", "variants");
  app.add_flag("--no-variants", none, "none")->excludes(v);
  EXPECT_EQ(refusal(app, {"--variants", "x", "--no-variants"}),
            "--variants and --no-variants exclude each other");
}

TEST(ProgramOptions, HelpNamesEveryOptionWithItsPlaceholderRangeAndDefault) {
  Program p;
  testing::internal::CaptureStdout();
  EXPECT_EQ(refusal(p.app, {"--help"}), "HELP");
  const std::string help = testing::internal::GetCapturedStdout();
  for (const char* part :
       {"Does things.\n", "usage: prog [OPTIONS]", "--out DIR", "(default reports/prog)",
        "--samples N", "random states (in [1, 100], default 5)", "--seed S", "--tool L6",
        "the tool length (in [0, 5] m, default 0.1)", "--model FILE", "--quiet", "-h,--help",
        "Exit status: 0 when it ran.\n", "Every data file read"})
    EXPECT_NE(help.find(part), std::string::npos) << part << "\n" << help;
  EXPECT_EQ(help.find("--model FILE="), std::string::npos) << help;  // no empty default
  std::size_t begin = 0;
  for (std::size_t end; (end = help.find('\n', begin)) != std::string::npos; begin = end + 1)
    EXPECT_LE(end - begin, 100u) << help.substr(begin, end - begin);
}

TEST(ProgramOptions, RangesAreStatedWithTheirOpenEndsAndTheFewestDigits) {
  EXPECT_EQ(pa::range_text({.lo = 1e-3, .hi = 1000, .unit = "s"}), "[0.001, 1000] s");
  EXPECT_EQ(pa::range_text({.lo = -0.4, .hi = 1e-4}), "[-0.4, 0.0001]");
  EXPECT_EQ(pa::range_text({.lo = 1e-7, .hi = 123456789}), "[1e-07, 123456789]");
  EXPECT_EQ(pa::range_text({.lo = 0.1 + 0.2, .hi = 1}), "[0.30000000000000004, 1]");
  EXPECT_EQ(pa::range_text({.lo = 1e-12, .hi = 0.1, .hi_open = true, .unit = "rad"}),
            "[1e-12, 0.1) rad");
  EXPECT_EQ(pa::range_text({.lo = 0, .lo_open = true}), "greater than 0");
  std::string v = "0.1";
  EXPECT_NE(pa::number_in({.lo = 1e-12, .hi = 0.1, .hi_open = true})(v), "");
  v = "0";
  EXPECT_EQ(pa::number_in({.lo = 0, .lo_open = true})(v),
            "expects a number greater than 0, got '0'");
  v = "1e-300";
  EXPECT_EQ(pa::number_in({.lo = 0, .lo_open = true})(v), "");
}

}  // namespace

TEST(ProgramOptions, TheExitStatusNoteStatesEachStatusWrappedIn89Columns) {
  EXPECT_EQ(pa::exit_status_note(),
            "Exit status: 0 when it ran, 2 on bad usage or bad input, 3 on an internal error.\n");
  EXPECT_EQ(pa::exit_status_note({.ran = "(whatever it found)"}),
            "Exit status: 0 when it ran (whatever it found), 2 on bad usage or bad input, 3 on an\n"
            "internal error.\n");
  EXPECT_EQ(pa::exit_status_note({.check_failed = "when a check fails", .bad_input = "input"}),
            "Exit status: 0 when it ran, 1 when a check fails, 2 on bad usage or input, 3 on an\n"
            "internal error.\n");
}

TEST(ProgramOptions, AProgramsHelpEndsWithWhatItPrintsItsExitStatusAndTheDataFileNote) {
  pa::ProgramApp app("prog", "Does things.\n",
                     {.prints = "Prints a summary.", .exit_statuses = {.ran = "(always)"}});
  const std::string help = app.help();
  EXPECT_EQ(help.rfind("usage: prog [OPTIONS]\n\nDoes things.\n", 0), 0u) << help;
  const std::string end =
      "Prints a summary.\nExit status: 0 when it ran (always), 2 on bad usage or "
      "bad input, 3 on an internal error.\n" +
      pa::data_file_note();
  ASSERT_GE(help.size(), end.size());
  EXPECT_EQ(help.substr(help.size() - end.size()), end) << help;
}

TEST(ProgramOptions, ANameListRefusesEmptyAndRepeatedNamesAndStatesItsDefault) {
  std::vector<std::string> names;
  auto parsed = [&names](std::vector<std::string> args) {
    CLI::App app("Does things.", "prog");
    pa::set_help(app, "");
    pa::add_name_list_option(app, "--experiments", names, 3, "NAME,...", "only these",
                             "every scenario");
    EXPECT_NE(app.help().find("only these (at most 3 names, default every scenario)"),
              std::string::npos)
        << app.help();
    return refusal(app, std::move(args));
  };
  EXPECT_EQ(parsed({"--experiments", "a,b"}), "");
  EXPECT_EQ(names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(parsed({"--experiments", "a,a"}), "--experiments: 'a' given twice");
  EXPECT_EQ(parsed({"--experiments", "a,,b"}), "--experiments: an empty item in 'a,,b'");
  EXPECT_EQ(parsed({"--experiments", "a,b,c,d"}), "--experiments: at most 3 items, got 4");
}
