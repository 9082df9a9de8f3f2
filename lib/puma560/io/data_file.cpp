#include "puma560/io/data_file.hpp"

#include <array>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace puma::io {

namespace {

namespace fs = std::filesystem;

// "a directory", ... : what the path is instead of a regular file.
std::string kind_of(fs::file_type t) {
  switch (t) {
    case fs::file_type::directory: return "a directory";
    case fs::file_type::fifo: return "a FIFO (named pipe)";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::socket: return "a socket";
    default: return "of an unknown kind";
  }
}

}  // namespace

std::string size_text(std::uintmax_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= 1024 && bytes % 1024 == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

DataFileText try_read_data_file(const std::string& path, std::uintmax_t max_bytes,
                                std::string_view what) {
  DataFileText r;
  const std::string w(what);
  // Checked before opening: opening a FIFO blocks until a writer comes, and a device such as
  // /dev/zero never ends.
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);  // follows symbolic links
  if (st.type() == fs::file_type::not_found || st.type() == fs::file_type::none) {
    const std::string why = ec ? ec.message() : std::generic_category().message(ENOENT);
    r.error = path + ": cannot open the " + w + ": " + why;
    return r;
  }
  if (st.type() != fs::file_type::regular) {
    r.error =
        path + ": is " + kind_of(st.type()) + ", not a regular file (a " + w + " must be a file)";
    return r;
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  const std::string too_large = "larger than the " + size_text(max_bytes) + " limit of a " + w;
  if (!ec && size > max_bytes) {
    r.error = path + ": is " + std::to_string(size) + " bytes, " + too_large;
    return r;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    r.error = path + ": cannot open the " + w + ": " + std::generic_category().message(errno);
    return r;
  }
  // Bounded even when the size above was wrong (a file that grows, a /proc file of size 0).
  std::array<char, 1 << 16> buf{};
  if (!ec) r.text.reserve(static_cast<std::size_t>(size));
  while (in) {
    in.read(buf.data(), buf.size());
    r.text.append(buf.data(), static_cast<std::size_t>(in.gcount()));
    if (r.text.size() > max_bytes) {
      r.text.clear();
      r.error = path + ": is " + too_large;
      return r;
    }
  }
  if (in.bad()) {
    r.text.clear();
    r.error = path + ": read error";
  }
  return r;
}

}  // namespace puma::io
