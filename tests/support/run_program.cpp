#include "support/run_program.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace puma::testing {

namespace fs = std::filesystem;

namespace {

// In the child, before exec: stdout, stderr, working directory and file-size limit as asked.
// False when one of them could not be set up.
bool set_up_child(const RunOptions& options, const fs::path& out_path, const fs::path& err_path) {
  const int fe = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (fe < 0 || dup2(fe, 2) < 0) return false;
  if (options.out == StandardOutput::closed) {
    close(1);
  } else {
    const int fo = options.out == StandardOutput::full_device
                       ? open("/dev/full", O_WRONLY)
                       : open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fo < 0 || dup2(fo, 1) < 0) return false;
  }
  if (!options.cwd.empty() && chdir(options.cwd.c_str()) != 0) return false;
  if (options.file_size_limit_bytes >= 0) {
    const rlimit limit{static_cast<rlim_t>(options.file_size_limit_bytes),
                       static_cast<rlim_t>(options.file_size_limit_bytes)};
    if (setrlimit(RLIMIT_FSIZE, &limit) != 0) return false;
  }
  return true;
}

}  // namespace

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + p.string());
}

Outcome run_program(const std::string& binary, const std::vector<std::string>& args,
                    const RunOptions& options) {
  const TempDir io;
  const fs::path out_path = io.path() / "stdout", err_path = io.path() / "stderr";
  std::vector<std::string> argv_s = {binary};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  argv.reserve(argv_s.size() + 1);
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    if (!set_up_child(options, out_path, err_path)) _exit(126);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  Outcome r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = fs::exists(out_path) ? slurp(out_path) : "";
  r.err = slurp(err_path);
  return r;
}

::testing::AssertionResult same_files_for_any_thread_count(
    const std::string& binary, const std::vector<std::string>& args,
    const std::vector<std::string>& files, const std::vector<std::string>& thread_counts,
    bool same_stdout) {
  std::vector<std::string> first_files;  // of the first run
  std::string first_stdout;
  for (std::size_t run = 0; run < thread_counts.size(); ++run) {
    const std::string& threads = thread_counts[run];
    const TempDir out;
    const Outcome r =
        run_program(binary, with(args, {"--threads", threads, "--out", out.path().string()}));
    if (r.exit_code != 0)
      return ::testing::AssertionFailure()
             << "--threads " << threads << ": exit " << r.exit_code << "\n"
             << r.err;
    if (run == 0) first_stdout = r.out;
    if (same_stdout && r.out != first_stdout)
      return ::testing::AssertionFailure() << "--threads " << threads << ": stdout differs";
    for (std::size_t k = 0; k < files.size(); ++k) {
      const std::string text = slurp(out.path() / files[k]);
      if (text.empty())
        return ::testing::AssertionFailure()
               << "--threads " << threads << ": " << files[k] << " is missing or empty";
      if (run == 0)
        first_files.push_back(text);
      else if (text != first_files[k])
        return ::testing::AssertionFailure() << "--threads " << threads << ": " << files[k]
                                             << " differs from --threads " << thread_counts[0];
    }
  }
  return ::testing::AssertionSuccess();
}

TempDir::TempDir() {
  std::string tmpl = (fs::temp_directory_path() / "puma_test_XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  path_.reset(new fs::path(tmpl));
}

void TempDir::Remove::operator()(const fs::path* p) const {
  std::error_code ec;
  fs::remove_all(*p, ec);
  delete p;
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  const fs::path p = *path_ / name;
  write_text(p, text);
  return p.string();
}

}  // namespace puma::testing
