#include "puma560/model/data_directory.hpp"

#include <system_error>

#ifndef PUMA_SOURCE_DIR
#error "PUMA_SOURCE_DIR (the source tree) is set by lib/CMakeLists.txt"
#endif

namespace puma {

namespace fs = std::filesystem;

fs::path installed_data_directory(const fs::path& executable) {
  return executable.parent_path().parent_path() / "share" / "puma560";
}

fs::path build_source_directory() { return fs::path(PUMA_SOURCE_DIR); }

fs::path data_directory() {
  std::error_code ec;
  // Linux: the running program's own file, whatever the current folder or argv[0].
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    fs::path installed = installed_data_directory(exe);
    if (fs::is_directory(installed / "scenarios", ec)) return installed;
  }
  return build_source_directory();
}

}  // namespace puma
