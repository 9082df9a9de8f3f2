#include "markdown_table.hpp"

#include <stdexcept>
#include <utility>

namespace puma::analysis {

namespace {

void append_row(std::string& out, const std::vector<std::string>& cells, std::size_t columns) {
  out += "|";
  for (const std::string& c : cells) out += " " + c + " |";
  for (std::size_t i = cells.size(); i < columns; ++i) out += " |";
  out += "\n";
}

const char* separator(MarkdownTable::Align a) {
  switch (a) {
    case MarkdownTable::Align::left: return ":---|";
    case MarkdownTable::Align::right: return "---:|";
    case MarkdownTable::Align::centre: return ":---:|";
    case MarkdownTable::Align::none: break;
  }
  return "---|";
}

}  // namespace

MarkdownTable::MarkdownTable(std::vector<std::string> header, Align align)
    : header_(std::move(header)), align_(align) {}

MarkdownTable& MarkdownTable::add_row(std::vector<std::string> cells) {
  if (cells.size() > header_.size())
    throw std::invalid_argument("Markdown table: a row of " + std::to_string(cells.size()) +
                                " cells under a header of " + std::to_string(header_.size()));
  rows_.push_back(std::move(cells));
  return *this;
}

std::string MarkdownTable::str() const {
  std::string out;
  append_row(out, header_, header_.size());
  out += "|";
  for (std::size_t i = 0; i < header_.size(); ++i) out += separator(align_);
  out += "\n";
  for (const auto& row : rows_) append_row(out, row, header_.size());
  return out;
}

}  // namespace puma::analysis
