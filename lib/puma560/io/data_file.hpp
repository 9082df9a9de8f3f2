// Reading a data file (model data, scenario, reference, manifest, golden CSV) from disk, the
// same way in every program: the path must name a regular file (symbolic links followed), of
// at most a stated size, checked before the file is opened, so that `--model /dev/zero`, a
// FIFO or a directory is refused with the file named instead of blocking, exhausting memory
// or reading as "not valid JSON".
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace puma::io {

// The size limit of every data file the programs read: 16 MiB. The largest shipped one (the
// golden manifest) is 160 kB; a scenario or the model file is a few kB.
inline constexpr std::uintmax_t kMaxDataFileBytes = std::uintmax_t{16} << 20;

// The text of a data file, or the reason it was refused (then `text` is empty).
struct DataFileText {
  std::string text;
  std::string error;  // empty when read; else a message naming the file, see read_data_file
};

// Does not throw for a bad file (see read_data_file for the messages).
DataFileText try_read_data_file(const std::string& path, std::uintmax_t max_bytes,
                                std::string_view what);

// The whole content of the file at `path`; `what` names the kind of file in messages
// ("model data file", "scenario file"). Throws Error (ModelError, ScenarioError, ...) with:
//   PATH: cannot open the WHAT: No such file or directory    (or another reason)
//   PATH: is a directory, not a regular file (a WHAT must be a file)   (also a FIFO, a
//         character or block device, a socket)
//   PATH: is 17000000 bytes, larger than the 16 MiB limit of a WHAT
//   PATH: read error
template <class Error>
std::string read_data_file(const std::string& path, std::uintmax_t max_bytes,
                           std::string_view what) {
  DataFileText r = try_read_data_file(path, max_bytes, what);
  if (!r.error.empty()) throw Error(r.error);
  return std::move(r.text);
}

// "16 MiB", "512 kB", "100 bytes": a limit as the messages and --help texts state it.
std::string size_text(std::uintmax_t bytes);

}  // namespace puma::io
