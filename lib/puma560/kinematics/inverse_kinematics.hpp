// Analytic inverse kinematics of the PUMA 560, (1.19)-(1.59): all eight solutions, each
// labelled by its branch and carrying its forward-kinematics residual, with explicit
// statuses instead of NaN. No heap allocation: solutions come back in a fixed array.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "puma560/kinematics/forward_kinematics.hpp"

namespace puma {

// Branch labels. Geometric meaning (SPEC conventions, z0 up):
//  shoulder: `left` when the wrist centre lies in front of the shoulder along x1
//            (1Px = c1 wx + s1 wy > 0, the + root of (1.31)), as at qz; `right` otherwise.
//            With d2 + d3 > 0 the upper arm then sits to the left of the reach direction.
//  elbow:    `up` when the elbow is above the line shoulder-wrist in the arm plane; with
//            e = sign(d4 c3 - a3 s3) (the root of (1.36)) and s the shoulder sign,
//            up <=> s e < 0. At qz the elbow is down.
//  wrist:    `no_flip` when sin(theta5) >= 0 ((1.46) with s5 > 0), `flip` for the (1.59)
//            partner (theta4 + pi, -theta5, theta6 + pi).
enum class Shoulder : std::uint8_t { left, right };
enum class Elbow : std::uint8_t { up, down };
enum class Wrist : std::uint8_t { no_flip, flip };

struct IkBranch {
  Shoulder shoulder = Shoulder::left;
  Elbow elbow = Elbow::up;
  Wrist wrist = Wrist::no_flip;
};

// The joint-limit filter accepts an angle this far outside a limit and puts it on the limit:
// a configuration exactly on a limit comes back from the closed form a few ulps outside.
inline constexpr double kJointLimitToleranceRad = 1e-12;

// Per-solution flags (bit mask).
enum IkFlag : std::uint32_t {
  kIkShoulderSingular = 1u << 0,    // the two theta1 branches coincide (wrist on the cylinder
                                    // of radius |d2 + d3| about z0)
  kIkElbowSingular = 1u << 1,       // the two theta3 branches coincide (arm stretched/folded)
  kIkWristSingular = 1u << 2,       // sin(theta5) = 0: joints 4 and 6 aligned
  kIkOneParameterFamily = 1u << 3,  // representative of a continuum (theta4 chosen, see below)
  kIkAliased = 1u << 4,             // a joint was shifted by a multiple of 2 pi (limits or seed)
  kIkWithinLimits = 1u << 5,        // checked against the joint limits and inside them
};

struct IkSolution {
  JointVector q_rad = JointVector::Zero();
  IkBranch branch;
  std::uint32_t flags = 0;
  double position_error_m = 0;    // |p_FK(q) - p_desired|
  double rotation_error_rad = 0;  // angle of R_desired^T R_FK(q)
  // max(position_error_m, rotation_error_rad): the FK residual, one number per solution.
  double residual() const noexcept {
    return position_error_m > rotation_error_rad ? position_error_m : rotation_error_rad;
  }
};

enum class IkStatus : std::uint8_t {
  regular,               // a finite set of distinct solutions, none singular
  singular,              // see `singularities`: some branches coincide or form a continuum
  unreachable_shoulder,  // (1.31) has no real root: wrist centre inside the cylinder
                         // rho^2 < (d2 + d3)^2 about z0
  unreachable_elbow,     // (1.36) has no real root: |k| > sqrt(a3^2 + d4^2), wrist centre
                         // too far from (or too close to) the shoulder
  outside_joint_limits,  // solutions exist, none inside the joint limits (limits on)
};

enum IkSingularity : std::uint32_t {
  kSingularShoulder = 1u << 0,
  kSingularElbow = 1u << 1,
  kSingularWrist = 1u << 2,
};

enum class SeedDistance : std::uint8_t { l2, linf };

struct IkOptions {
  // Keep only solutions inside the joint limits of the parameters, each joint shifted by the
  // multiple of 2 pi that puts it inside (nearest the seed when given).
  bool apply_joint_limits = false;
  // Order solutions by distance to this configuration, and (without limits) shift each
  // angle to the 2 pi alias nearest the seed. In a wrist singularity theta4 is taken from
  // the seed so that a path through the singularity stays continuous.
  std::optional<JointVector> seed_rad;
  SeedDistance seed_distance = SeedDistance::l2;
  // Thresholds for the singular statuses. Within singular_length_tolerance_m of the
  // shoulder cylinder (1.31) or of the elbow reach boundary (1.36) the two roots are merged;
  // with |sin(theta5)| <= singular_sin5_tolerance theta4 is taken from the seed (or 0).
  // Each merge changes the pose by at most about its tolerance, so it bounds the residual.
  // Outside a boundary by more than the length tolerance the pose is unreachable.
  double singular_length_tolerance_m = 1e-10;
  double singular_sin5_tolerance = 1e-10;
  // Rotation inputs further than this from orthonormal (max |R^T R - I|) are rejected.
  double orthonormal_tolerance = 1e-9;
};

struct IkResult {
  IkStatus status = IkStatus::regular;
  std::uint32_t singularities = 0;  // IkSingularity bits
  int count = 0;                    // valid entries in `solutions`
  int rejected_by_limits = 0;       // solutions dropped by apply_joint_limits
  std::array<IkSolution, 8> solutions{};
  // True when the pose has infinitely many solutions (wrist singular, or theta1
  // undetermined); `solutions` then holds representatives.
  bool infinitely_many() const noexcept;
};

// All solutions of X_0E(q) = X_0E_desired, (1.19)-(1.59), with the tool length and joint
// limits of `p`.
// Throws std::invalid_argument when the pose has a non-finite entry or its rotation is not
// orthonormal with det +1 within options.orthonormal_tolerance, or when a seed angle is
// not finite or beyond kMaxSeedAngleRad.
IkResult inverse_kinematics(const KinematicParameters& p, const Pose& X_0E_desired,
                            const IkOptions& options = {});

// Labels for reports and the CLI, e.g. "left/up/no_flip", "regular",
// "unreachable_shoulder", and the flag names.
std::string to_string(const IkBranch& b);
std::string to_string(IkStatus s);
std::string singularities_to_string(std::uint32_t mask);  // "shoulder+wrist", "" if none
std::array<const char*, 6> ik_flag_names();               // indexed by bit position

// Throws std::invalid_argument unless every entry of the top 3x4 is finite and the
// rotation is orthonormal with det +1 within `tolerance` (max-norm of R^T R - I).
void validate_pose(const Pose& X, double tolerance);

// The largest seed angle accepted (rad, about 159 turns). A double near 1e16 cannot hold an
// angle to better than a radian, so a seed must be bounded for its 2 pi alias to reproduce
// the pose; within this bound the alias is exact to about 1e-13 rad.
inline constexpr double kMaxSeedAngleRad = 1000.0;

// Throws std::invalid_argument unless every seed angle is finite and within
// +-kMaxSeedAngleRad; the message names the joint.
void validate_seed(const JointVector& seed_rad);

}  // namespace puma
