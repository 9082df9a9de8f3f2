#include "puma560/output/in_progress_marker.hpp"

#include <unistd.h>

#include <system_error>

#include "puma560/output/atomic_file.hpp"
#include "puma560/output/printable.hpp"

namespace puma {

namespace fs = std::filesystem;

namespace {

// Removes the file `p` if there is one (not a folder: writing over it will fail and say so).
void remove_file(const fs::path& p) {
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(p, ec))) return;
  fs::remove(p, ec);
  if (ec) throw WriteError("cannot remove '" + printable(p.string()) + "': " + ec.message());
}

}  // namespace

void begin_output_run(const fs::path& dir, const std::string& program,
                      const std::vector<std::string>& previous_results) {
  // The old results go first: from then on the folder holds no summary to be mistaken for
  // this run's, with or without the mark.
  for (const std::string& name : previous_results) remove_file(dir / name);
  write_file_atomically(dir / kInProgressFile,
                        program + " (pid " + std::to_string(getpid()) +
                            ") is writing this folder, or was stopped before it finished: the "
                            "files here are not a complete result. The run removes this file "
                            "after its last output.\n");
}

void note_output_run_interrupted(const fs::path& dir, const std::string& note) {
  write_file_atomically(dir / kInProgressFile, note + "\n");
}

void finish_output_run(const fs::path& dir) { remove_file(dir / kInProgressFile); }

}  // namespace puma
