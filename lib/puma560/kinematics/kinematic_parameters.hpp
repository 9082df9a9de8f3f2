// The kinematic part of the model in the form the kinematics algorithms use: the
// modified-DH rows with cos/sin of the twists precomputed, the named arm lengths of the
// closed forms (1.11)-(1.59), and the tool length l6 of (1.9). Plain data, built once.
#pragma once

#include <array>

#include "puma560/model/model.hpp"

namespace puma {

struct KinematicParameters {
  // Table 1.1, row i (0-based index i = joint i+1).
  std::array<double, kDof> cos_alpha_prev{};
  std::array<double, kDof> sin_alpha_prev{};
  std::array<double, kDof> a_prev_m{};
  std::array<double, kDof> d_m{};

  // Named lengths of the closed forms: a2 = a_2 (row 3), a3 = a_3 (row 4),
  // d2, d3 (rows 2, 3), d4 (row 4). Shoulder offset d2 + d3 (1.27).
  double a2_m = 0, a3_m = 0, d2_m = 0, d3_m = 0, d4_m = 0;
  double tool_length_m = 0;  // l6

  // Joint limits of the model (rad), used by the inverse kinematics' limit filter.
  JointVector lower_limit_rad = JointVector::Constant(-1e9);
  JointVector upper_limit_rad = JointVector::Constant(1e9);

  // Constants of the elbow equation (1.34)-(1.36): sqrt(a3^2 + d4^2) and atan2(a3, d4),
  // filled by kinematic_parameters() (recompute them if a3 or d4 is edited by hand).
  double elbow_radius_m = 0;
  double elbow_offset_rad = 0;

  double shoulder_offset_m() const noexcept { return d2_m + d3_m; }
};

// Builds the parameters from a model, with the model's own tool length.
// Throws ModelError when the DH table does not have the PUMA 560 structure the closed
// forms assume (twists 0, -90, 0, 90, -90, 90 degrees; a0 = a1 = a4 = a5 = 0;
// d1 = d5 = d6 = 0; an upper arm a2 and a forearm sqrt(a3^2 + d4^2) of at least 1 mm), naming
// the entry that differs.
KinematicParameters kinematic_parameters(const Model& model);

// Same, with the tool length l6 (m) overridden. Throws std::invalid_argument when l6 is
// not finite.
KinematicParameters kinematic_parameters(const Model& model, double tool_length_m);

}  // namespace puma
