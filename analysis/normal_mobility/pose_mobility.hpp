// Where in the workspace the thesis' Euclidean (S J_c)^+ DNL law loses the force direction:
// the force-loop mobility mu of control/force_mobility.hpp (proofs/hybrid_control.md
// section 7) at a pose q for a surface whose inward normal is the tool axis z_E, with the
// compliance frame c = E (the 3-D task's convention at zero error, control/task_reference.hpp)
// and the 3-D control coordinates of control/task_coordinates.hpp.
//   - a sample study: q uniform in the joint-limit box, the fraction with mu <= 0 and its
//     binomial (Wilson) confidence interval;
//   - a slice: a grid over (theta2, theta3) inside their limits, the other joints fixed.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "puma560/control/force_mobility.hpp"
#include "puma560/control/task_reference.hpp"
#include "puma560/dynamics/dynamic_model.hpp"

namespace puma::normal_mobility {

// The contact-mode reference of the 3-D task with X^d = FK(q) and c = E: R_c0 = R_0E^T,
// z_c = z_E. Throws std::domain_error when R_0E is at the Z-Y-Z Euler singularity.
ReferenceSample tool_frame_contact_reference(const KinematicParameters& kp, const JointVector& q);

enum class PoseStatus : std::uint8_t {
  evaluated,
  euler_singular,  // |sin beta| <= 1e-6: the 3-D control coordinates are undefined
  rank_deficient,  // S J_c rank-deficient (a robot singularity): ker B is not a line
};
const char* to_string(PoseStatus s) noexcept;

struct PoseMobility {
  PoseStatus status = PoseStatus::evaluated;
  ForceMobility mobility{};  // when evaluated
  double ratio = 0;          // mu_euclidean / (J_n A^-1 J_n^T), scale-free
};

// dm: the true model (rotor inertias as in its options), with the tool length in its
// kinematics. Throws std::invalid_argument on a non-finite q.
PoseMobility pose_mobility(const DynamicModel& dm, const JointVector& q_rad);

// Wilson score interval of a binomial proportion k / n at z standard deviations
// (z = 1.959964: 95 %).
struct Proportion {
  std::int64_t k = 0, n = 0;
  double fraction = 0, lower = 0, upper = 0;
};
Proportion wilson_interval(std::int64_t k, std::int64_t n, double z = 1.959963984540054);

struct SampleStudyOptions {
  int samples = 100000;
  std::uint64_t seed = 1;
  int threads = 2;
};

struct SampleStudy {
  SampleStudyOptions options;
  std::int64_t drawn = 0, evaluated = 0, euler_singular = 0, rank_deficient = 0;
  Proportion nonpositive;  // mu_euclidean <= 0 among the evaluated
  Proportion below_routh;  // mu_euclidean < 2.0e-3 /kg (section 6's Routh bound)
  double min_mu_per_kg = 0, max_mu_per_kg = 0;
  std::vector<double> ratio_quantiles;  // of mu / (J_n A^-1 J_n^T) at kQuantiles
  double min_weighted_per_kg = 0;       // the inertia-weighted law: always > 0
};
inline const std::vector<double> kQuantiles = {0.01, 0.05, 0.1, 0.25, 0.5, 0.75, 0.9};
inline constexpr double kRouthMobilityPerKg = 2.0e-3;  // proofs section 6, the thesis' gains

// q uniform in the box of the model's joint limits, one generator per sample (the same
// numbers for any thread count). Throws std::invalid_argument for samples < 1 or threads < 1.
SampleStudy run_sample_study(const DynamicModel& dm, const SampleStudyOptions& o);

struct SliceOptions {
  int grid = 120;  // cells per axis
  // theta1, theta4, theta5, theta6 [rad] of the slice (theta2, theta3 vary over their limits).
  double theta1_rad = 0, theta4_rad = 0, theta5_rad = 0, theta6_rad = 0;
  int threads = 2;
  std::optional<Eigen::Vector2d> mark{};  // (theta2, theta3) [rad] drawn on the figure
  std::string mark_label{};
};

struct SliceCell {
  double theta2_rad = 0, theta3_rad = 0;  // cell centre
  PoseStatus status = PoseStatus::evaluated;
  double mu_per_kg = 0, ratio = 0;
};

struct SliceMap {
  SliceOptions options;
  double theta2_lower_rad = 0, theta2_upper_rad = 0, theta3_lower_rad = 0, theta3_upper_rad = 0;
  std::vector<SliceCell> cells;  // row-major: theta3 index major, theta2 minor
  std::int64_t evaluated = 0, nonpositive = 0;
  double nonpositive_fraction = 0;  // of the evaluated cells (area fraction of the slice)
};

// Throws std::invalid_argument for grid < 2, threads < 1 or non-finite slice angles.
SliceMap run_slice_map(const DynamicModel& dm, const SliceOptions& o);

}  // namespace puma::normal_mobility
