// The readable tables of fk, ik, jac and dyn print every number with 17 significant digits
// (README: "numbers are printed with 17 significant digits"), like their JSON: a value read
// off a table is the double that was computed, at any magnitude (1e200 is not a 200-digit
// integer, 5e-13 is not +0.000000000001).
#include <cstdio>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "run_puma.hpp"

namespace puma_cli_test {
namespace {

std::string signed17(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%+.17g", x);
  return buf;
}

// The numbers after "label" on the line that starts with it (after its indentation).
std::vector<double> line_numbers(const std::string& text, const std::string& label) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t start = line.find_first_not_of(' ');
    if (start == std::string::npos || line.compare(start, label.size(), label) != 0) continue;
    std::istringstream rest(line.substr(start + label.size()));
    std::vector<double> v;
    for (std::string token; rest >> token;) {
      try {
        v.push_back(std::stod(token));
      } catch (const std::exception&) {
        break;  // the comment after the numbers
      }
    }
    return v;
  }
  ADD_FAILURE() << "no line '" << label << "' in\n" << text;
  return {};
}

TEST(CliText, EveryNumberOfTheTablesHasSeventeenSignificantDigits) {
  const std::string q = "0.1 0.2 0.3 0.4 0.5 0.6";
  const std::vector<std::vector<std::string>> runs = {
      {"fk", "--q", q},
      {"jac", "--q", q},
      {"dyn", "--q", q, "--qd", "0.3 -0.2 0.1 0 0.5 -1", "--qdd", "1 2 3 4 5 6"},
      {"ik", "--pose", "1 0 0 0.5 0 -1 0 0.1 0 0 -1 0.3"}};
  // A signed number: the tables' own numbers (equation numbers and labels carry no sign).
  const std::regex number(R"([+-](\d+(\.\d+)?([eE][-+]\d+)?|inf))");
  for (const std::vector<std::string>& args : runs) {
    const Outcome r = run_puma(args);
    ASSERT_EQ(r.exit_code, 0) << args[0] << ": " << r.err;
    int tokens = 0;
    for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), number);
         it != std::sregex_iterator(); ++it, ++tokens)
      EXPECT_EQ(it->str(), signed17(std::stod(it->str()))) << args[0] << ": not %+.17g";
    EXPECT_GE(tokens, 20) << args[0] << "\n" << r.out;
  }
}

TEST(CliText, HugeAndTinyValuesReadBackAsTheValuesOfTheJson) {
  // A joint rate of 1e100 rad/s: torques near 1e200 N m, once printed as 200-digit integers.
  const std::vector<std::string> huge = {
      "dyn", "--q", "0.1 0.2 0.3 0.4 0.5 0.6", "--qd", "0 1e100 0 0 0 0", "--qdd", "0 0 0 0 0 0"};
  std::vector<std::string> huge_json = huge;
  huge_json.push_back("--json");
  const Outcome text = run_puma(huge), json = run_puma(huge_json);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_EQ(line_numbers(text.out, "tau (N m), RNE:"), numbers(json.json()["tau"])) << text.out;
  EXPECT_TRUE(contains(text.out, "e+199"));

  const Outcome dyn = run_puma(
      {"dyn", "--q", "0 0 0 0 0 0", "--qd", "5e-13 -1e-300 0 0 0 0", "--qdd", "0 0 0 0 0 0"});
  ASSERT_EQ(dyn.exit_code, 0) << dyn.err;
  const std::vector<double> qd = line_numbers(dyn.out, "qd (rad/s):");
  ASSERT_EQ(qd.size(), 6u) << dyn.out;
  EXPECT_EQ(qd[0], 5e-13);
  EXPECT_EQ(qd[1], -1e-300);
}

}  // namespace
}  // namespace puma_cli_test
