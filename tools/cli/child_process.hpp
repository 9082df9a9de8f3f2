// The programs `puma report` runs as child processes, stopped with it: each child runs in a
// process group of its own (so that its own children, e.g. gnuplot under the plot script,
// go with it), and SIGINT, SIGTERM or SIGHUP to the report is forwarded to that group (a
// second one as SIGKILL). The report then stops at the end of the step (see report.cpp);
// a signal that comes while no child runs stops the report at once, by its default action.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace puma::cli {

// While alive, SIGINT, SIGTERM and SIGHUP (those not ignored when it was made) are forwarded
// to the running child's group. One at a time; the destructor restores the previous
// handlers.
class InterruptForwarding {
 public:
  InterruptForwarding();
  ~InterruptForwarding();
  InterruptForwarding(const InterruptForwarding&) = delete;
  InterruptForwarding& operator=(const InterruptForwarding&) = delete;

  // The signal that was forwarded to a child, or 0: the report must stop.
  static int received();
};

// Runs argv[0] with `argv` (no shell), stdin /dev/null, stdout and stderr into the files
// `out` and `err` (truncated), in a process group of its own; calls `tick` every 250 ms while
// it runs. Returns its exit status, 128 + the signal when a signal ended it, -1 when it could
// not be started.
int run_child(const std::vector<std::string>& argv, const std::filesystem::path& out,
              const std::filesystem::path& err, const std::function<void()>& tick);

// Ends the program by the default action of `signal` (as if it had not been caught), so that
// the shell or the caller that started it sees that it was interrupted.
[[noreturn]] void die_of(int signal);

}  // namespace puma::cli
