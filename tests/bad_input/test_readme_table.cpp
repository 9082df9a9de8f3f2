// The "Bad input" table of README.md names, in each row, the tests that back it; every
// name there must be a real test (a renamed or deleted test breaks the table, not silently).
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "support/run_program.hpp"

namespace puma_bad_input_test {
namespace {

namespace fs = std::filesystem;

using puma::testing::slurp;

// The section from "## Bad input" to the next "## ".
std::string bad_input_section() {
  const std::string readme = slurp(fs::path(PUMA_SOURCE_DIR) / "README.md");
  const auto start = readme.find("\n## Bad input\n");
  if (start == std::string::npos) return "";
  const auto end = readme.find("\n## ", start + 1);
  return readme.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

// Every "TEST(Suite, Name)" / "TEST_F(Suite, Name)" / "RC_GTEST_PROP(Suite, Name, ...)"
// under tests/, as "Suite.Name".
std::set<std::string> defined_tests() {
  std::set<std::string> names;
  const std::regex test_macro(
      R"(\b(?:TEST(?:_F|_P)?|RC_GTEST_PROP)\(\s*([A-Za-z0-9_]+)\s*,\s*([A-Za-z0-9_]+)\s*,?)");
  for (const auto& f : fs::recursive_directory_iterator(fs::path(PUMA_SOURCE_DIR) / "tests")) {
    if (!f.is_regular_file() || f.path().extension() != ".cpp") continue;
    const std::string text = slurp(f.path());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), test_macro);
         it != std::sregex_iterator(); ++it)
      names.insert((*it)[1].str() + "." + (*it)[2].str());
  }
  return names;
}

TEST(BadInput, EveryTestNamedInTheReadmeTableExists) {
  const std::string section = bad_input_section();
  ASSERT_FALSE(section.empty()) << "README.md has no '## Bad input' section";
  const std::set<std::string> defined = defined_tests();
  ASSERT_GT(defined.size(), 100u);
  // Table rows: "| class | example | behaviour | `Suite.Name`, ... |".
  const std::regex cited(R"(`([A-Z][A-Za-z0-9]*)\.([A-Z][A-Za-z0-9_]*)`)");
  int rows = 0, names = 0;
  std::istringstream lines(section);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| ", 0) != 0 || line.rfind("| bad input", 0) == 0) continue;
    const std::string tests_cell = line.substr(line.rfind(" | ", line.size() - 3));
    int in_row = 0;
    for (auto it = std::sregex_iterator(tests_cell.begin(), tests_cell.end(), cited);
         it != std::sregex_iterator(); ++it, ++in_row) {
      const std::string name = (*it)[1].str() + "." + (*it)[2].str();
      EXPECT_TRUE(defined.count(name)) << "README.md cites " << name << ", which is not a test";
    }
    EXPECT_GT(in_row, 0) << "a row backed by no test: " << line.substr(0, 80);
    names += in_row;
    ++rows;
  }
  EXPECT_GE(rows, 10) << section;
  EXPECT_GE(names, rows);
}

// tests/sanitizer_skip.txt lists the long runs tools/run-tests leaves out of its sanitizer
// run: each line must name a real test (a renamed test would silently come back, or a
// removed one linger) and name the shorter tests that keep its code under the sanitizers.
TEST(SanitizerSkipList, EveryNameIsAUnitOrPropertyTestWithAReason) {
  const std::set<std::string> defined = defined_tests();
  std::istringstream lines(slurp(fs::path(PUMA_SOURCE_DIR) / "tests" / "sanitizer_skip.txt"));
  const std::regex cited(R"(\b([A-Z][A-Za-z0-9]*)\.([A-Z][A-Za-z0-9_]*)\b)");
  int listed = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    ++listed;
    const std::string name = line.substr(0, line.find_first_of(" |"));
    EXPECT_TRUE(defined.count(name))
        << "tests/sanitizer_skip.txt lists " << name << ", which is not a test";
    const auto last_bar = line.rfind('|');
    ASSERT_NE(last_bar, std::string::npos) << "no reason on the line of " << name;
    const std::string covered_by = line.substr(last_bar + 1);
    int named = 0;
    for (auto it = std::sregex_iterator(covered_by.begin(), covered_by.end(), cited);
         it != std::sregex_iterator(); ++it, ++named) {
      const std::string other = (*it)[1].str() + "." + (*it)[2].str();
      EXPECT_TRUE(defined.count(other)) << name << ": " << other << " is not a test";
      EXPECT_EQ(covered_by.find(name), std::string::npos) << name << " covers itself";
    }
    EXPECT_GT(named, 0) << name << ": no shorter test named that keeps its code covered";
  }
  EXPECT_GE(listed, 10);
}

}  // namespace
}  // namespace puma_bad_input_test
