// Runs the `puma` binary under test and captures what a user would see.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/run_program.hpp"

namespace puma_cli_test {

using puma::testing::slurp;
using puma::testing::TempDir;

// What `puma` did (tests/support/run_program.hpp), with its stdout read as JSON.
struct Outcome : puma::testing::Outcome {
  nlohmann::json json() const;  // stdout parsed; fails the test (throws) when it is not JSON
};

// Runs PUMA_BINARY with `args` (no shell), in `cwd` when given.
Outcome run_puma(const std::vector<std::string>& args, const std::filesystem::path& cwd = {});

// Runs `puma command args...`.
Outcome run_puma_command(const std::string& command, const std::vector<std::string>& args);

// Success when `text` (a program's stdout or stderr) contains `part`; else the failure
// shows the whole text.
::testing::AssertionResult contains(const std::string& text, const std::string& part);

// "%.17g" of each entry, separated by commas: a vector argument that reads back exactly.
std::string join17(const std::vector<double>& v, const std::string& sep = ",");

// The embedded model's data file, parsed.
nlohmann::json model_file_json();

// The JSON array `a` of numbers as a vector.
std::vector<double> numbers(const nlohmann::json& a);

// Largest |remainder(a_i - b_i, 2 pi)|.
double angle_distance(const std::vector<double>& a, const std::vector<double>& b);

// The 6x6 matrix of `puma jac --json`'s "J" (6 rows of 6).
Eigen::Matrix<double, 6, 6> matrix6(const nlohmann::json& rows);

// Random configurations inside the limits of the model data file, from a fixed seed.
std::vector<std::vector<double>> random_configurations(int count, unsigned seed);

}  // namespace puma_cli_test
