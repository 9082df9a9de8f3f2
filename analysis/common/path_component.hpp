// Output paths built from names read out of data files (a scenario's "name" becomes the
// folder of its run): such a name must stay one plain component under the output folder.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

namespace puma::analysis {

// True when `name` can be used as one file or folder name: 1 to 255 bytes, no '/' or '\',
// no control character (bytes below 0x20 and 0x7f), not starting with '.' (so neither "."
// nor ".." nor a hidden file).
bool is_plain_path_component(std::string_view name) noexcept;

// dir / name, for a `name` read from the file `origin` at key `key`. Throws InputError
// naming the file and the key when the name is not a plain path component or is one of
// `reserved` (the program's own output names in `dir`), so that no name from a file writes
// outside `dir` or over another output.
std::filesystem::path output_path_for_name(const std::filesystem::path& dir,
                                           const std::string& name, const std::string& origin,
                                           const std::string& key,
                                           std::initializer_list<std::string_view> reserved = {});

}  // namespace puma::analysis
