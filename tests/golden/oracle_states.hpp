// The states every oracle comparison runs over, and the error measure it reports.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "puma560/model/model.hpp"
#include "support/random_states.hpp"

namespace puma::testing {

// Agreement demanded of two independent computations of the same quantity (max abs entry).
// Both sides are exact formulas evaluated in double: the observed error is ~1e-15.
inline constexpr double kOracleTolerance = 1e-10;

// Tool lengths l6 (m) every comparison is run with: none, and a 10 cm tool.
inline constexpr std::array<double, 2> kToolLengths_m = {0.0, 0.1};

inline constexpr int kRandomStateCount = 1024;
inline constexpr std::uint64_t kRandomStateSeed = 560;

struct NamedState {
  std::string name;
  JointVector q_rad;
};

// qz, qr, qstretch (SPEC.md), then kRandomStateCount seeded states inside the joint limits.
inline std::vector<NamedState> named_poses() {
  return {{"qz", qz()}, {"qr", qr()}, {"qstretch", qstretch()}};
}

inline std::vector<NamedState> random_states(const Model& model) {
  std::vector<NamedState> out;
  int i = 0;
  for (const JointVector& q : random_configurations(model, kRandomStateCount, kRandomStateSeed))
    out.push_back({"random #" + std::to_string(i++), q});
  return out;
}

// The named poses, then the random states: the states a comparison runs over.
inline std::vector<NamedState> named_and_random_states(const Model& model) {
  std::vector<NamedState> states = named_poses();
  for (NamedState& s : random_states(model)) states.push_back(std::move(s));
  return states;
}

inline std::string describe(const NamedState& s) {
  std::ostringstream os;
  os.precision(17);
  os << s.name << " q = (" << s.q_rad.transpose() << ")";
  return os.str();
}

// Largest |a - b| entry, with the state where it occurred.
struct WorstCase {
  double error = 0;
  std::string where = "none";
  void update(double e, const std::string& state) {
    if (std::isnan(error)) return;  // a NaN stays the worst case
    if (std::isnan(e) || e > error) {
      error = e;
      where = state;
    }
  }
};

template <typename A, typename B>
double max_abs_difference(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace puma::testing
