#include "path_component.hpp"

#include <algorithm>

#include "program_options.hpp"

namespace puma::analysis {

bool is_plain_path_component(std::string_view name) noexcept {
  if (name.empty() || name.size() > 255 || name.front() == '.' || name.front() == '-') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '_' || c == '-';
  });
}

bool same_file_name_ignoring_case(std::string_view a, std::string_view b) noexcept {
  const auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c + 32) : c; };
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                            [&](char x, char y) { return lower(x) == lower(y); });
}

std::filesystem::path output_path_for_name(const std::filesystem::path& dir,
                                           const std::string& name, const std::string& origin,
                                           const std::string& key,
                                           std::initializer_list<std::string_view> reserved) {
  const bool printable = std::all_of(name.begin(), name.end(), [](char c) {
    return static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f;
  });
  // The name is echoed only when it is plain ASCII: nothing that moves the terminal's cursor.
  const std::string shown = printable ? "'" + name + "'" : "(a name with non-ASCII bytes)";
  const std::string where = origin + ": key '" + key + "': ";
  if (!is_plain_path_component(name))
    throw InputError(where + shown +
                     " cannot name an output folder: expected a portable file name, 1 to 255 "
                     "characters A-Z a-z 0-9 . _ -, not starting with '.' or '-'");
  for (std::string_view r : reserved)
    if (same_file_name_ignoring_case(name, r))
      throw InputError(where + shown + " is the name of another output in that folder");
  return dir / name;
}

}  // namespace puma::analysis
