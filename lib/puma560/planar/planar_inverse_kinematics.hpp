// Inverse kinematics of the planar reduced model, Annex D (D.4)-(D.9), from the tool point
// (the wrist centre is X_E minus l6 z_E): the two elbow branches of (D.7), each labelled,
// with explicit statuses instead of NaN.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "puma560/planar/planar_parameters.hpp"

namespace puma {

// The sign of the root of (D.7): cos(theta3 + psi) = +-sqrt(1 - A^2/rho^2), i.e. the sign
// of k2 = d4 c3 - a3 s3 (the elbow factor of det J, (D.19)).
//   up:   k2 < 0, the elbow lies on the +z side of the shoulder-wrist line when the wrist
//         is at x > 0 (cross(p_w, p_elbow) = -a2 k2 > 0). This is the 6-DOF library's
//         Elbow::up for the left shoulder (theta1 = 0 with x_w > 0).
//   down: k2 > 0 (as at qz).
enum class PlanarElbow : std::uint8_t { up, down };

enum PlanarIkFlag : std::uint32_t {
  kPlanarIkElbowSingular = 1u << 0,     // the two roots of (D.7) merged (arm stretched/folded)
  kPlanarIkShoulderSingular = 1u << 1,  // wrist centre on the axis of joint 2: theta2 free
  kPlanarIkAliased = 1u << 2,           // a joint was shifted by a multiple of 2 pi
  kPlanarIkWithinLimits = 1u << 3,      // checked against the joint limits and inside them
};

struct PlanarIkSolution {
  PlanarJoints q_rad = PlanarJoints::Zero();
  PlanarElbow elbow = PlanarElbow::up;
  std::uint32_t flags = 0;
  double position_error_m = 0;       // |p_FK(q) - p_desired| in the plane
  double orientation_error_rad = 0;  // |phi_FK(q) - phi_desired| modulo 2 pi
};

enum class PlanarIkStatus : std::uint8_t {
  regular,               // two distinct solutions (before the joint-limit filter)
  elbow_singular,        // one solution: |p_w| on the reach boundary |a2 +- rho|
  shoulder_singular,     // the wrist centre is on the axis of joint 2 (theta2 from the seed)
  unreachable,           // (D.7) has no real root: |p_w| outside [|a2 - rho|, a2 + rho]
  outside_joint_limits,  // solutions exist, none inside the limits (limits on)
};

struct PlanarIkOptions {
  // Keep only solutions inside the limits of joints 2, 3, 5, each shifted by the multiple
  // of 2 pi that puts it inside (nearest the seed when given).
  bool apply_joint_limits = false;
  // Order solutions by distance to the seed and (without limits) alias each angle to the
  // 2 pi copy nearest it; in a shoulder singularity theta2 is taken from it.
  std::optional<PlanarJoints> seed_rad;
  // Within this distance of a reach boundary (or of the joint-2 axis) the two roots are
  // merged; further outside the pose is unreachable.
  double singular_length_tolerance_m = 1e-10;
};

struct PlanarIkResult {
  PlanarIkStatus status = PlanarIkStatus::regular;
  int count = 0;
  int rejected_by_limits = 0;
  std::array<PlanarIkSolution, 2> solutions{};
};

// All solutions of planar_forward_kinematics(pp, q) = X_E_desired, (D.4)-(D.9).
// Throws std::invalid_argument when X_E_desired or the seed has a non-finite entry, or the
// tolerance is negative.
PlanarIkResult planar_inverse_kinematics(const PlanarParameters& pp, const PlanarTask& X_E_desired,
                                         const PlanarIkOptions& options = {});

std::string to_string(PlanarIkStatus s);
std::string to_string(PlanarElbow e);

}  // namespace puma
