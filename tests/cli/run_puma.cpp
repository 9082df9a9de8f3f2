#include "run_puma.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>

namespace puma_cli_test {

namespace fs = std::filesystem;

nlohmann::json Outcome::json() const {
  try {
    return nlohmann::json::parse(out);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("stdout is not JSON (" + std::string(e.what()) + "):\n" + out +
                             "\nstderr:\n" + err);
  }
}

Outcome run_puma(const std::vector<std::string>& args, const fs::path& cwd) {
  return {puma::testing::run_program(PUMA_BINARY, args, {.cwd = cwd})};
}

Outcome run_puma_command(const std::string& command, const std::vector<std::string>& args) {
  return run_puma(puma::testing::with({command}, args));
}

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "no '" << part << "' in:\n" << text;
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
