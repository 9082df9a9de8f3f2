// A numeric inverse kinematics, independent of the closed form (1.19)-(1.59): multi-start
// Levenberg-Marquardt on the pose error, with the distinct solutions it converges to
// clustered, and a test for a one-parameter family of solutions. It uses only the DH product
// (1.10) and the geometric Jacobian (1.70), so it can serve as an oracle for the analytic
// solver (analysis/ik_verify) and as a fallback for arms the closed form does not cover.
//
// The pose error of q is e(q) = [p_0E,desired - p_0E(q); log(R_0E,desired R_0E(q)^T)], six
// numbers in frame 0 (metres, then the rotation vector in radians, weighted equally). Near
// a solution e(q + dq) = e(q) - J_0E(q) dq + O(|dq|^2 + |e| |dq|), with J_0E the base-frame
// geometric Jacobian at the tool point, so each step solves
//   (J^T J + lambda I) dq = J^T e
// and adapts lambda (Levenberg's damping with the identity, which stays well posed at
// singular configurations). Slow (tens of microseconds a start), allocates, deterministic
// for a given seed.
#pragma once

#include <cstdint>
#include <vector>

#include "puma560/kinematics/forward_kinematics.hpp"

namespace puma {

struct NumericIkOptions {
  // Number of descents, each from a start drawn uniformly in the search domain with a
  // splitmix64 generator seeded by `seed` (the same starts on every platform).
  int starts = 64;
  std::uint64_t seed = 0x6a09e667f3bcc908ULL;
  // Accepted Levenberg-Marquardt steps per descent; lambda rises eightfold on a rejected
  // step and the descent stops when it exceeds 1e10 (no further progress possible), or when
  // the error has not halved over 15 steps (after the first 30).
  int max_iterations = 150;
  // A descent has converged when both the position error (m) and the rotation angle (rad)
  // of its end point are at most this. Descents polish further (to 1e-14 or until rounding
  // stops them); the looser acceptance is for double roots, where two branches meet and the
  // error, quadratic in the distance, stalls near 1e-12.
  double tolerance = 1e-10;
  // Converged end points closer than this (max over joints, rad; angles compared modulo
  // 2 pi unless within_joint_limits) are the same solution.
  double cluster_tolerance_rad = 1e-5;
  // Search domain. false: the torus, every joint angle free; each start is drawn in
  // [-pi, pi) and solutions are reported wrapped into (-pi, pi]. true: the joint-limit box
  // of the parameters; steps are projected onto the box (projected Levenberg-Marquardt), so
  // solutions on a limit are found exactly on it, and two 2 pi aliases inside the box are
  // two solutions.
  bool within_joint_limits = false;
  // One-parameter families: at a solution where the smallest singular value of J_0E is at
  // most `family_sigma_threshold`, descents restart from q +- family_probe_rad v (v the
  // corresponding right singular vector). When both end within `family_tolerance` of the
  // pose at least family_probe_rad / 3 away from q, the solution lies on a continuum (the
  // wrist singularity sin(theta5) = 0: theta4 + theta6 or theta4 - theta6 fixed); an
  // isolated solution, even a double root where two branches meet, draws both back to q.
  double family_sigma_threshold = 1e-4;
  double family_probe_rad = 0.3;
  double family_tolerance = 1e-10;
};

struct NumericIkSolution {
  JointVector q_rad = JointVector::Zero();
  double position_error_m = 0;    // |p_FK(q) - p_desired|, FK by the DH product (1.10)
  double rotation_error_rad = 0;  // angle of R_desired^T R_FK(q)
  double sigma_min = 0;           // smallest singular value of J_0E(q)
  int hits = 0;                   // descents that converged to this solution
  bool on_family = false;         // lies on a one-parameter family (see NumericIkOptions)
  double residual() const noexcept {
    return position_error_m > rotation_error_rad ? position_error_m : rotation_error_rad;
  }
};

struct NumericIkResult {
  // Distinct solutions, in lexicographic order of the joint angles.
  std::vector<NumericIkSolution> solutions;
  int converged_starts = 0;
  // Smallest residual max(position error, rotation angle) any descent reached: how far an
  // unreachable pose is from the reachable set, in the error's own units.
  double best_residual = 0;
  bool infinitely_many() const noexcept;
};

// One Levenberg-Marquardt descent from q0 (projected onto the joint-limit box when
// options.within_joint_limits). Returns the end point, wrapped into (-pi, pi] on the torus.
struct NumericIkDescent {
  JointVector q_rad = JointVector::Zero();
  double position_error_m = 0;
  double rotation_error_rad = 0;
  int iterations = 0;
  bool converged = false;
};
NumericIkDescent numeric_ik_descent(const KinematicParameters& p, const Pose& X_0E_desired,
                                    const JointVector& q0_rad,
                                    const NumericIkOptions& options = {});

// All solutions the multi-start search finds. Throws std::invalid_argument when the pose is
// not finite or its rotation is not orthonormal within 1e-9 (as inverse_kinematics), or when
// an option is out of range (starts < 1, non-positive tolerances, an empty limit box); so
// does numeric_ik_descent, also for a non-finite start.
NumericIkResult numeric_inverse_kinematics(const KinematicParameters& p, const Pose& X_0E_desired,
                                           const NumericIkOptions& options = {});

// The rotation vector (axis times angle, angle in [0, pi]) of R, accurate near 0 and pi.
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) noexcept;

}  // namespace puma
