// The Markdown table of the analysis programs' .md outputs (analysis/common/markdown_table.hpp)
// prints the bytes the hand-written tables printed before it.
#include <stdexcept>

#include <gtest/gtest.h>

#include "markdown_table.hpp"

namespace puma::analysis {
namespace {

TEST(MarkdownTable, HeaderSeparatorAndRowsArePipeDelimitedWithOneSpacePadding) {
  MarkdownTable t({"task", "structure", "gains"});
  t.add_row({"planar", "DNL", "K_p 100"}).add_row({"sphere", "passive", "K_D diag(1, 2)"});
  EXPECT_EQ(t.str(),
            "| task | structure | gains |\n|---|---|---|\n| planar | DNL | K_p 100 |\n"
            "| sphere | passive | K_D diag(1, 2) |\n");
}

TEST(MarkdownTable, AnEmptyCellKeepsItsPaddingAndAShortRowEndsInBareEmptyCells) {
  MarkdownTable t({"a", "b", "c", "d"});
  t.add_row({"x", ""});
  EXPECT_EQ(t.str(), "| a | b | c | d |\n|---|---|---|---|\n| x |  | | |\n");
}

TEST(MarkdownTable, WithoutRowsItIsTheHeaderAndTheSeparator) {
  EXPECT_EQ(MarkdownTable({"class", "entries"}).str(), "| class | entries |\n|---|---|\n");
}

TEST(MarkdownTable, AlignmentShowsInTheSeparatorRow) {
  EXPECT_EQ(MarkdownTable({"n", "m"}, MarkdownTable::Align::right).str(),
            "| n | m |\n|---:|---:|\n");
  EXPECT_EQ(MarkdownTable({"n"}, MarkdownTable::Align::left).str(), "| n |\n|:---|\n");
  EXPECT_EQ(MarkdownTable({"n"}, MarkdownTable::Align::centre).str(), "| n |\n|:---:|\n");
}

TEST(MarkdownTable, ARowWithMoreCellsThanColumnsIsRefused) {
  MarkdownTable t({"a", "b"});
  EXPECT_THROW(t.add_row({"1", "2", "3"}), std::invalid_argument);
  EXPECT_EQ(t.str(), "| a | b |\n|---|---|\n");
}

}  // namespace
}  // namespace puma::analysis
