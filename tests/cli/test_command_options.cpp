// The option layer of `puma` over CLI11 (tools/cli/options.hpp, typed_options.hpp,
// help_format.hpp), on a command of its own: how arguments become values, which problems it
// refuses and in what words, and the --help it generates.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "help_format.hpp"
#include "options.hpp"
#include "typed_options.hpp"

namespace puma_cli_test {
namespace {

using puma::cli::CommandOptions;
using puma::cli::UsageError;

// A command "try" with a list --q (2 numbers, required), a value --out, a flag --json, an
// integer --n in [1, 10] and a choice --frame; parse() reads a command line into them.
struct TryCommand {
  CLI::App app{"", "try"};
  CommandOptions options{app};
  std::vector<double> q;
  std::optional<std::string> out;
  bool json = false;
  std::uint64_t n = 0;
  std::string frame = "base";

  TryCommand() {
    app.set_help_flag();
    puma::cli::add_numbers_option(options, "--q", "Q", "two numbers", 2, q)->required();
    puma::cli::add_text_option(options, "--out", "DIR", "a folder\nof two lines", out);
    options.flag("--json", "print JSON", json);
    puma::cli::add_integer_option(options, "--n", "N", "a count", 1, 10, n);
    puma::cli::add_choice_option(options, "--frame", {"base", "tool"}, "a frame", frame);
  }

  // Parses and reads `args`; the message of the UsageError when one is thrown, else "".
  std::string parse(const std::vector<std::string>& args) {
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
      app.parse(reversed);
      options.read();
    } catch (const UsageError& e) {
      return e.what();
    }
    return "";
  }
};

TEST(CommandOptions, AListTakesTheArgumentsUpToTheNextOptionNegativeNumbersIncluded) {
  TryCommand c;
  EXPECT_EQ(c.parse({"--q", "-0.5", "-2e-3", "--json"}), "");
  EXPECT_EQ(c.q, (std::vector<double>{-0.5, -2e-3}));
  EXPECT_TRUE(c.json);
  TryCommand one_argument;
  EXPECT_EQ(one_argument.parse({"--q", "1,-2"}), "");
  EXPECT_EQ(one_argument.q, (std::vector<double>{1, -2}));
}

TEST(CommandOptions, AValueIsTheNextArgumentEvenOneThatStartsWithADash) {
  TryCommand c;
  EXPECT_EQ(c.parse({"--out", "-h", "--q", "0", "0"}), "");
  EXPECT_EQ(c.out, "-h");
  TryCommand equals;
  EXPECT_EQ(equals.parse({"--out=-x", "--q", "0", "0"}), "");
  EXPECT_EQ(equals.out, "-x");
}

TEST(CommandOptions, AnOptionGivenTwiceIsRefusedNamingIt) {
  TryCommand value;
  EXPECT_EQ(value.parse({"--q", "0", "0", "--out", "a", "--out", "b"}),
            "option --out given more than once");
  TryCommand list;
  EXPECT_EQ(list.parse({"--q", "0", "0", "--q", "1", "1"}), "option --q given more than once");
  TryCommand flag;
  EXPECT_EQ(flag.parse({"--q", "0", "0", "--json", "--json"}),
            "option --json given more than once");
}

TEST(CommandOptions, AnEmptyValueOrAnOptionInPlaceOfTheValueIsRefused) {
  TryCommand empty;
  EXPECT_EQ(empty.parse({"--q", "0", "0", "--out", ""}),
            "option --out needs a value DIR, got an empty one");
  TryCommand option;
  EXPECT_EQ(option.parse({"--q", "0", "0", "--out", "--json"}), "option --out needs a value DIR");
}

TEST(CommandOptions, AFlagGivenAValueIsRefused) {
  TryCommand c;
  EXPECT_EQ(c.parse({"--q", "0", "0", "--json=yes"}), "option --json takes no value");
}

TEST(CommandOptions, BadValuesAreRefusedByTheirReadersNamingTheOption) {
  TryCommand count;
  EXPECT_EQ(count.parse({"--q", "0", "1", "2"}), "--q: expected 2 numbers, got 3 in '0 1 2'");
  TryCommand range;
  EXPECT_EQ(range.parse({"--q", "0", "0", "--n", "11"}),
            "--n: expected an integer in [1, 10], got '11'");
  TryCommand choice;
  EXPECT_EQ(choice.parse({"--q", "0", "0", "--frame", "world"}),
            "--frame: expected one of base, tool, got 'world'");
  TryCommand nan;
  EXPECT_EQ(nan.parse({"--q", "0", "nan"}), "--q: entry 2 'nan' is not a finite number");
}

TEST(CommandOptions, AnOptionNotGivenKeepsItsDefault) {
  TryCommand c;
  EXPECT_EQ(c.parse({"--q", "0", "0"}), "");
  EXPECT_EQ(c.frame, "base");
  EXPECT_EQ(c.n, 0u);
  EXPECT_FALSE(c.out.has_value());
  EXPECT_FALSE(c.json);
}

TEST(CommandOptions, MissingRequiredAndMissingValueMessagesNameTheOption) {
  TryCommand c;
  EXPECT_THROW(c.app.parse(std::vector<std::string>{"--json"}), CLI::RequiredError);
  EXPECT_EQ(c.options.missing_required_message(), "missing required option --q Q");
  EXPECT_EQ(c.options.missing_value_message("--out"), "option --out needs a value DIR");
  EXPECT_EQ(c.options.missing_value_message("--out="),
            "option --out needs a value DIR, got an empty one");
  EXPECT_EQ(c.options.missing_value_message("--json"), "");
  TryCommand end;
  EXPECT_THROW(end.app.parse(std::vector<std::string>{"--out", "0", "0", "--q"}),
               CLI::ArgumentMismatch);
}

TEST(CommandOptions, AnUnknownOptionIsLeftForTheCallerToName) {
  TryCommand c;
  std::vector<std::string> args = {"--frobnicate", "0", "0", "--q"};  // reversed
  EXPECT_THROW(c.app.parse(args), CLI::ExtrasError);
  EXPECT_EQ(c.app.remaining(), (std::vector<std::string>{"--frobnicate"}));
}

TEST(HelpFormatter, UsageLineOptionRowsAndNotesComeFromTheDeclarations) {
  CLI::App root{"", "puma"};
  CLI::App* sub = root.add_subcommand("try", "one line");
  sub->formatter(std::make_shared<puma::cli::HelpFormatter>("What it does."));
  sub->footer("Exit status: 0.");
  sub->set_help_flag();  // CLI11's own, replaced by the one below (as tools/cli does)
  CommandOptions options(*sub);
  std::vector<double> q;
  std::optional<std::string> out;
  bool json = false;
  puma::cli::add_numbers_option(options, "--q", "Q", "two numbers", 2, q)->required();
  puma::cli::add_text_option(options, "--out", "DIR", "a folder\nof two lines", out);
  options.flag("--json", "print JSON", json);
  bool help = false;
  sub->add_flag("-h,--help", help, "print this help and exit");
  EXPECT_EQ(sub->help(),
            "usage: puma try --q Q [--out DIR] [--json]\n"
            "\n"
            "What it does.\n"
            "\n"
            "options:\n"
            "  --q Q       two numbers\n"
            "              (required)\n"
            "  --out DIR   a folder\n"
            "              of two lines\n"
            "  --json      print JSON\n"
            "  -h, --help  print this help and exit\n"
            "\n"
            "Exit status: 0.\n");
}

}  // namespace
}  // namespace puma_cli_test
