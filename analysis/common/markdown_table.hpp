// A GitHub-flavoured Markdown table, the one the analysis programs write into their .md
// outputs: a header row, the separator row and a row per add_row, each cell padded by one
// space ("| a | b |", an empty cell "|  |"); the cells a short row leaves out print as "| |".
#pragma once

#include <string>
#include <vector>

namespace puma::analysis {

class MarkdownTable {
 public:
  // Column alignment in the separator row: none "---", left ":---", right "---:", centre ":---:".
  enum class Align { none, left, right, centre };

  // One column per header cell, every column aligned `align`.
  explicit MarkdownTable(std::vector<std::string> header, Align align = Align::none);

  // Appends a row of at most one cell per column (a shorter row ends in empty cells). Throws
  // std::invalid_argument on more cells than columns.
  MarkdownTable& add_row(std::vector<std::string> cells);

  // The table, each row ended by '\n'.
  std::string str() const;

 private:
  std::vector<std::string> header_;
  Align align_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace puma::analysis
