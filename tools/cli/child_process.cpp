#include "child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <thread>

extern char** environ;

namespace puma::cli {

namespace {

constexpr std::array<int, 3> kForwarded = {SIGINT, SIGTERM, SIGHUP};

// Shared with the handler: only lock-free atomic types (sig_atomic_t holds a pid on Linux).
volatile std::sig_atomic_t g_child_group = 0;  // the running child's process group, or 0
volatile std::sig_atomic_t g_received = 0;     // the last signal forwarded, or 0

struct sigaction g_previous[kForwarded.size()];
bool g_installed[kForwarded.size()] = {};

void on_signal(int signal) {
  const int saved_errno = errno;
  const pid_t group = g_child_group;
  if (group > 0) {
    kill(-group, g_received != 0 ? SIGKILL : signal);  // a second signal: no more waiting
    g_received = signal;
    errno = saved_errno;
    return;
  }
  // No child to wait for: stop now; the output folder keeps its IN_PROGRESS mark.
  std::signal(signal, SIG_DFL);
  std::raise(signal);  // delivered when this handler returns
  errno = saved_errno;
}

sigset_t forwarded_set() {
  sigset_t set;
  sigemptyset(&set);
  for (const int s : kForwarded) sigaddset(&set, s);
  return set;
}

}  // namespace

InterruptForwarding::InterruptForwarding() {
  g_received = 0;
  g_child_group = 0;
  for (std::size_t i = 0; i < kForwarded.size(); ++i) {
    struct sigaction current {};
    sigaction(kForwarded[i], nullptr, &current);
    if (current.sa_handler == SIG_IGN) continue;  // e.g. SIGHUP under nohup: keep it ignored
    struct sigaction action {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    g_installed[i] = sigaction(kForwarded[i], &action, &g_previous[i]) == 0;
  }
}

InterruptForwarding::~InterruptForwarding() {
  for (std::size_t i = 0; i < kForwarded.size(); ++i)
    if (g_installed[i]) sigaction(kForwarded[i], &g_previous[i], nullptr);
}

int InterruptForwarding::received() { return g_received; }

int run_child(const std::vector<std::string>& argv, const std::filesystem::path& out,
              const std::filesystem::path& err, const std::function<void()>& tick) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  // The forwarded signals are blocked from before the child exists until its group is
  // recorded, so that none falls between the two; the child starts with the mask of before.
  const sigset_t forwarded = forwarded_set();
  sigset_t before;
  pthread_sigmask(SIG_BLOCK, &forwarded, &before);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setsigmask(&attr, &before);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &fa, &attr, args.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&fa);
  if (rc == 0) g_child_group = pid;
  pthread_sigmask(SIG_SETMASK, &before, nullptr);  // a pending signal is forwarded now
  if (rc != 0) return -1;

  int status = 0;
  for (;;) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) {
      g_child_group = 0;
      return -1;
    }
    tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  g_child_group = 0;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

void die_of(int signal) {
  std::signal(signal, SIG_DFL);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, signal);
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  std::raise(signal);
  std::_Exit(128 + signal);
}

}  // namespace puma::cli
