#include "puma560/output/standard_streams.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace puma {

void prepare_checked_output() noexcept {
  for (int fd = 0; fd <= 2; ++fd)
    if (fcntl(fd, F_GETFD) < 0 && errno == EBADF) {
      // open() returns the lowest free descriptor: this one, the lower ones being open.
      const int opened = open("/dev/null", O_RDONLY);
      if (opened >= 0 && opened != fd) close(opened);
    }
  std::signal(SIGXFSZ, SIG_IGN);
}

std::optional<std::string> standard_output_error() {
  // A write that failed earlier left its errno (the output being written at the end of a
  // run, few calls come after it); a failing flush sets its own.
  const int earlier = errno;
  errno = 0;
  std::cout.flush();
  const bool flushed = std::fflush(stdout) == 0;
  if (flushed && std::cout.good() && !std::ferror(stdout)) return std::nullopt;
  const int error = errno != 0 ? errno : earlier;
  return error != 0 ? std::string(std::strerror(error)) : std::string("write error");
}

}  // namespace puma
