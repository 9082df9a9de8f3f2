// Standard output as a checked write: a program whose stdout is a full disk (`> /dev/full`)
// or closed (`>&-`) must not exit 0 as if its output had been delivered.
#pragma once

#include <optional>
#include <string>

namespace puma {

// Call first in main(). A standard stream that was closed (0, 1 or 2) is reopened on
// /dev/null read-only, so that the next file the program opens does not become its stdout
// and a write to it still fails (EBADF) and is reported. SIGXFSZ is ignored, so that a
// file-size limit (ulimit -f) makes a write fail with EFBIG, reported, instead of killing the
// program without a word.
void prepare_checked_output() noexcept;

// Flushes std::cout and the C stdout; nullopt when everything written to standard output so
// far reached it, else why not ("No space left on device", "Bad file descriptor").
std::optional<std::string> standard_output_error();

}  // namespace puma
