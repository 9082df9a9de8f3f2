#include "puma560/output/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "puma560/output/printable.hpp"

namespace puma {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& path, int error) {
  throw WriteError("cannot write '" + printable(path.string()) + "': " + std::strerror(error));
}

// Opens a temporary file that did not exist before, next to `path`.
int open_temporary(const fs::path& path, fs::path& temporary) {
  static std::atomic<unsigned long> counter{0};
  for (;;) {
    temporary = path.parent_path() / ("." + path.filename().string() + ".tmp-" +
                                      std::to_string(getpid()) + "-" + std::to_string(++counter));
    const int fd = open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
}

// Every byte of `text` to `fd`; 0 or the errno of the write that failed.
int write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = write(fd, text.data(), text.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

// A device, pipe or socket of that name: renaming over it would replace it by a regular file
// (/dev/null, a FIFO a reader waits on), so it is refused before anything is written.
void refuse_special_target(const fs::path& path) {
  struct stat target {};
  if (lstat(path.c_str(), &target) != 0) return;  // no such file yet, or the rename will say
  if (S_ISCHR(target.st_mode) || S_ISBLK(target.st_mode) || S_ISFIFO(target.st_mode) ||
      S_ISSOCK(target.st_mode))
    throw WriteError("cannot write '" + printable(path.string()) +
                     "': it is a device, pipe or socket, not a regular file");
}

}  // namespace

void write_file_atomically(const fs::path& path, std::string_view text) {
  refuse_special_target(path);
  fs::path temporary;
  const int fd = open_temporary(path, temporary);
  if (fd < 0) fail(path, errno);
  int error = write_all(fd, text);
  if (close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && std::rename(temporary.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    unlink(temporary.c_str());
    fail(path, error);
  }
}

}  // namespace puma
