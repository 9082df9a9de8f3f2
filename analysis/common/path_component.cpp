#include "path_component.hpp"

#include <algorithm>

#include "program_options.hpp"

namespace puma::analysis {

bool is_plain_path_component(std::string_view name) noexcept {
  if (name.empty() || name.size() > 255 || name.front() == '.') return false;
  return std::none_of(name.begin(), name.end(), [](char c) {
    const auto b = static_cast<unsigned char>(c);
    return c == '/' || c == '\\' || b < 0x20 || b == 0x7f;
  });
}

std::filesystem::path output_path_for_name(const std::filesystem::path& dir,
                                           const std::string& name, const std::string& origin,
                                           const std::string& key,
                                           std::initializer_list<std::string_view> reserved) {
  const bool has_control = std::any_of(name.begin(), name.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) == 0x7f;
  });
  // The name is echoed only when it cannot move the terminal's cursor.
  const std::string shown = has_control ? "(a name with control characters)" : "'" + name + "'";
  const std::string where = origin + ": key '" + key + "': ";
  if (!is_plain_path_component(name))
    throw InputError(where + shown +
                     " cannot name an output folder: expected one path component of 1 to 255 "
                     "bytes, without '/', '\\', control characters or a leading '.'");
  if (std::find(reserved.begin(), reserved.end(), name) != reserved.end())
    throw InputError(where + shown + " is the name of one of the program's own outputs");
  return dir / name;
}

}  // namespace puma::analysis
