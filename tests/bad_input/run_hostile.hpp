// Runs a built program under the conditions of a failing or interrupted write: stdout on
// /dev/full or closed, a file-size limit (ulimit -f, which holds for root too, unlike
// permissions), both through run_program's options, or started in the background to be
// killed mid-run.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "support/run_program.hpp"

namespace puma_bad_input_test {

using puma::testing::RunOptions;
using puma::testing::StandardOutput;

// The options of run_program for each hostile condition.
inline RunOptions standard_output(StandardOutput out) { return {.out = out}; }
inline RunOptions file_size_limit(long bytes) { return {.file_size_limit_bytes = bytes}; }

// A program running in the background (stdout and stderr on /dev/null), killed with
// SIGKILL and reaped at destruction if it is still running.
class Background {
 public:
  Background(const std::string& binary, const std::vector<std::string>& args);
  ~Background();
  Background(const Background&) = delete;
  Background& operator=(const Background&) = delete;
  pid_t pid() const { return pid_; }
  // Its wait status once it has ended, waiting at most `timeout`; nullopt if still running.
  std::optional<int> wait_for(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
};

// Waits until `p` exists, at most `timeout`; true when it does.
bool wait_for_file(const std::filesystem::path& p, std::chrono::milliseconds timeout);

// The processes whose parent is `parent` (from /proc).
std::vector<pid_t> children_of(pid_t parent);

// True while `pid` is a live process (not a zombie, not gone).
bool is_running(pid_t pid);

}  // namespace puma_bad_input_test
