// Runs a built program under test as a user would (no shell) and captures what they would
// see: its exit status, stdout and stderr. Shared by the CLI tests (tests/cli), the analysis
// programs' tests (tests/analysis/*) and the bad-input contract (tests/bad_input); it links
// nothing of the library, so a program is tested from the outside.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace puma::testing {

struct Outcome {
  int exit_code = -1;  // the exit status, 128 + the signal when a signal ended it
  std::string out;     // stdout ("" when not captured)
  std::string err;     // stderr
};

// Where the program's standard output goes.
enum class StandardOutput {
  captured,     // a file, read back into Outcome::out
  full_device,  // /dev/full: every write fails with ENOSPC
  closed,       // `>&-`: every write fails with EBADF
};

struct RunOptions {
  std::filesystem::path cwd = {};                 // its working directory; empty: ours
  StandardOutput out = StandardOutput::captured;  // stderr is always captured
  long file_size_limit_bytes = -1;                // its RLIMIT_FSIZE (ulimit -f) when >= 0
};

// The arguments `args` followed by `more`.
inline std::vector<std::string> with(std::vector<std::string> args,
                                     const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// Runs `binary` with `args` (no shell) under `options` and waits for it.
Outcome run_program(const std::string& binary, const std::vector<std::string>& args,
                    const RunOptions& options = {});

// Runs `binary` with `args` and "--threads N --out DIR" once for each N of `thread_counts`,
// each into a fresh folder. Success when every run exits 0 and each of `files` is written,
// not empty and byte-identical across the runs (stdout too, with `same_stdout`); else the
// failure names the run or the file.
::testing::AssertionResult same_files_for_any_thread_count(
    const std::string& binary, const std::vector<std::string>& args,
    const std::vector<std::string>& files,
    const std::vector<std::string>& thread_counts = {"1", "2"}, bool same_stdout = false);

// A fresh directory for one test, removed with everything in it at destruction (movable,
// not copyable).
class TempDir {
 public:
  TempDir();
  const std::filesystem::path& path() const { return *path_; }
  // Writes `text` to path()/name and returns the full path.
  std::string write(const std::string& name, const std::string& text) const;

 private:
  struct Remove {
    void operator()(const std::filesystem::path* p) const;
  };
  std::unique_ptr<const std::filesystem::path, Remove> path_;
};

// The whole file `p` ("" when it cannot be read).
std::string slurp(const std::filesystem::path& p);
// Writes `text` to `p`; throws std::runtime_error when it cannot.
void write_text(const std::filesystem::path& p, const std::string& text);

}  // namespace puma::testing
