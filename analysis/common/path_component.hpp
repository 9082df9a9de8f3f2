// Output paths built from names read out of data files (a scenario's "name" becomes the
// folder of its run): such a name must stay one plain component under the output folder.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

namespace puma::analysis {

// True when `name` is a portable file name (POSIX's portable filename character set): 1 to
// 255 bytes of A-Z a-z 0-9 . _ -, not starting with '.' or '-'. Nothing else: no '/', no
// control or bidirectional characters, no look-alike Unicode, no "." or "..".
bool is_plain_path_component(std::string_view name) noexcept;

// True when a and b name the same file on a case-insensitive file system.
bool same_file_name_ignoring_case(std::string_view a, std::string_view b) noexcept;

// dir / name, for a `name` read from the file `origin` at key `key`. Throws InputError
// naming the file and the key when the name is not a portable file name or is one of
// `reserved` (the names of the other outputs in `dir`, compared ignoring case), so that no
// name from a file writes outside `dir` or over another output.
std::filesystem::path output_path_for_name(const std::filesystem::path& dir,
                                           const std::string& name, const std::string& origin,
                                           const std::string& key,
                                           std::initializer_list<std::string_view> reserved = {});

}  // namespace puma::analysis
