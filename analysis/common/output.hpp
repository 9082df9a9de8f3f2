// The output folder and files of the analysis programs.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>

namespace puma::analysis {

// Creates `out` (and its parents); InputError "cannot create the output folder '<out>'[: why]"
// when that fails or it is not a folder.
void create_output_folder(const std::filesystem::path& out);

// Proves `out` writable by writing and removing the file out/<probe_name> (before a long run);
// InputError "the output folder '<out>' is not writable" otherwise.
void check_output_writable(const std::filesystem::path& out, const std::string& probe_name);

// `s` with every character listed in `escapes` replaced by its text there (the escaping of a
// text format: Markdown cells, XML/SVG text), the other characters kept.
std::string escape_characters(const std::string& s,
                              std::initializer_list<std::pair<char, std::string_view>> escapes);

// `s` as the text of one Markdown table cell: '|' escaped, newlines as spaces.
std::string markdown_table_cell(const std::string& s);

// Writes `text` to `path` byte for byte, atomically (puma::write_file_atomically: a reader
// sees the previous file or the whole new one); puma::WriteError "cannot write '<path>':
// <reason>" on failure, which run_main reports with exit status 2.
void write_file(const std::filesystem::path& path, const std::string& text);

}  // namespace puma::analysis
