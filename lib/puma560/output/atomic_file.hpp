// Output files that are never seen half-written, and the error of a write that failed. Shared
// by the `puma` command and the analysis programs: every file they write goes through
// write_file_atomically, and a WriteError is exit status 2 with its message.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace puma {

// A write that did not happen in full: a full file system, a file-size limit, a target that
// cannot be replaced (a folder of that name), a closed or full standard output.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `text` to `path` so that a reader (or a later run) finds either the previous file
// or the whole new one, never a part: the bytes go to a temporary file next to it
// (".<name>.tmp-<pid>-<n>", created with the permissions of a new file), every write and the
// close are checked, and the temporary file is renamed over `path`. Atomic against an
// interrupted or killed program; not synced to the disk (a power cut may lose the file).
// Thread-safe. Throws WriteError "cannot write '<path>': <reason>" (the temporary file is
// removed, `path` is left as it was); a `path` that is a device, pipe or socket is refused
// before anything is written.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace puma
