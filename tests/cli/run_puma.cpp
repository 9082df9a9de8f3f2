#include "run_puma.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

namespace puma_cli_test {

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

nlohmann::json Outcome::json() const {
  try {
    return nlohmann::json::parse(out);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("stdout is not JSON (" + std::string(e.what()) + "):\n" + out +
                             "\nstderr:\n" + err);
  }
}

Outcome run_puma(const std::vector<std::string>& args, const fs::path& cwd) {
  const TempDir io;
  const fs::path out_path = io.path() / "stdout", err_path = io.path() / "stderr";
  std::vector<std::string> argv_s = {PUMA_BINARY};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  argv.reserve(argv_s.size() + 1);
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);

  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int fo = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int fe = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fo < 0 || fe < 0 || dup2(fo, 1) < 0 || dup2(fe, 2) < 0) _exit(126);
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  Outcome r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  return r;
}

TempDir::TempDir() {
  std::string tmpl = (fs::temp_directory_path() / "puma_cli_test_XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  path_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  const fs::path p = path_ / name;
  std::ofstream f(p, std::ios::binary);
  f << text;
  return p.string();
}

std::string join17(const std::vector<double>& v, const std::string& sep) {
  std::string s;
  char buf[40];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", v[i]);
    s += (i ? sep : "") + std::string(buf);
  }
  return s;
}

nlohmann::json model_file_json() { return nlohmann::json::parse(slurp(PUMA_MODEL_FILE)); }

std::vector<double> numbers(const nlohmann::json& a) { return a.get<std::vector<double>>(); }

double angle_distance(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    m = std::max(m, std::abs(std::remainder(a[i] - b[i], 2 * std::numbers::pi)));
  return m;
}

Eigen::Matrix<double, 6, 6> matrix6(const nlohmann::json& rows) {
  Eigen::Matrix<double, 6, 6> J;
  if (rows.size() != 6) throw std::runtime_error("J does not have 6 rows");
  for (int r = 0; r < 6; ++r) {
    if (rows[r].size() != 6) throw std::runtime_error("a row of J does not have 6 entries");
    for (int c = 0; c < 6; ++c) J(r, c) = rows[r][c].get<double>();
  }
  return J;
}

std::vector<std::vector<double>> random_configurations(int count, unsigned seed) {
  const nlohmann::json model = model_file_json();
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> out;
  for (int k = 0; k < count; ++k) {
    std::vector<double> q;
    for (const auto& joint : model["joints"]) {
      const double lo = joint["limits_deg"][0].get<double>() * std::numbers::pi / 180;
      const double hi = joint["limits_deg"][1].get<double>() * std::numbers::pi / 180;
      q.push_back(std::uniform_real_distribution<double>(lo, hi)(rng));
    }
    out.push_back(q);
  }
  return out;
}

}  // namespace puma_cli_test
