// An output folder that a run is writing says so, so that neither a reader nor the next run
// takes what is there for a complete result: before it starts, the run removes the files of
// a previous run that would say it completed (its summary) and writes DIR/IN_PROGRESS; it
// removes the mark after its last file. A run that is killed or interrupted leaves the mark
// and no summary. A folder holds a complete result when it has its summary and no mark.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace puma {

// The marker's file name.
inline constexpr const char* kInProgressFile = "IN_PROGRESS";

// Removes the file DIR/<name> for every name in `previous_results` (a folder of that name
// is left: writing over it fails later), then writes DIR/IN_PROGRESS (which program, its
// pid, and what the mark means). Throws WriteError when a file cannot be removed or the mark
// cannot be written (`dir` must exist).
void begin_output_run(const std::filesystem::path& dir, const std::string& program,
                      const std::vector<std::string>& previous_results);

// Replaces the marker's text by `note` (why the run stopped), keeping it in place.
void note_output_run_interrupted(const std::filesystem::path& dir, const std::string& note);

// Removes DIR/IN_PROGRESS: every file of the run is written. Throws WriteError on failure.
void finish_output_run(const std::filesystem::path& dir);

}  // namespace puma
