// Reachability by the analytic inverse kinematics (lib/puma560/kinematics/inverse_kinematics)
// within joint limits, the test orientations of the dexterous region, and the distance to
// singularity (sigma_min of the Jacobian, lib/puma560/kinematics/differential_inverse).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "puma560/kinematics/forward_kinematics.hpp"
#include "sampling.hpp"

namespace puma::workspace {

// Parameters whose limits are the box on joints 1-3 and none on joints 4-6, with l6 = 0:
// inverse kinematics with these answers "can the wrist centre be at p?" (joints 4-6 do not
// move it).
KinematicParameters wrist_centre_parameters(const KinematicParameters& p, const JointBox& box);

// Whether the wrist centre can be at p_0W with joints 1-3 inside the box.
// `wrist` must come from wrist_centre_parameters.
bool wrist_centre_reachable(const KinematicParameters& wrist, const Eigen::Vector3d& p_0W);

// The joint vectors within the box of `wrist` that put the wrist centre at p_0W (joints 4-6
// left as the inverse kinematics of the identity orientation gives them).
std::vector<JointVector> wrist_centre_solutions(const KinematicParameters& wrist,
                                                const Eigen::Vector3d& p_0W);

// `count` rotations uniform on SO(3), the same for a given seed on every platform.
std::vector<Eigen::Matrix3d> test_orientations(std::uint64_t seed, int count);

// Whether the pose (R_0E, p_0E) has an inverse-kinematics solution inside the limits of p
// (all six joints, tool length of p).
bool pose_reachable(const KinematicParameters& p, const Eigen::Matrix3d& R_0E,
                    const Eigen::Vector3d& p_0E);

// How many of the leading orientations are reachable at p_0E: the index of the first
// unreachable one, or orientations.size() when all are (a dexterous position). Stops at the
// first failure, so a prefix of the list is a smaller test of the same position.
int reachable_orientation_prefix(const KinematicParameters& p, const Eigen::Vector3d& p_0E,
                                 const std::vector<Eigen::Matrix3d>& orientations);

// How many of the orientations are reachable at p_0E.
int reachable_orientation_count(const KinematicParameters& p, const Eigen::Vector3d& p_0E,
                                const std::vector<Eigen::Matrix3d>& orientations);

// The exact dexterity test of the wrist centre (tool point at the wrist, l6 = 0). Joints 4-6
// do not move the wrist centre, and angle(z6, z4) = |theta5|; with theta5 in [-b, b]
// (b >= pi/2), a theta4 range of at least pi (with the flip (theta4 + pi, -theta5) every
// azimuth about z4 is reached) and a theta6 range of at least 2 pi, an arm solution k
// reaches exactly the orientations whose approach z6 lies within b of its z4 axis u_k. So
// every orientation is reachable at p_0W iff the caps of half-angle b about the u_k cover
// the sphere, iff dist(0, conv{u_k}) <= -cos b (minimax: max over unit d of min_k (-u_k).d is
// that distance). The u_k come from the inverse kinematics with joints 1-3 in the limits.
struct WristDexterity {
  int arm_solutions = 0;     // distinct z4 axes among the solutions within the limits
  double hull_distance = 1;  // dist(0, conv{u_k}) (1 with fewer than two solutions)
  double margin = 0;         // -cos b - hull_distance: dexterous iff >= 0
  bool dexterous = false;
  // When not dexterous: an approach direction z6 that no solution reaches (unit, base frame).
  Eigen::Vector3d unreachable_approach = Eigen::Vector3d::Zero();
};
// Throws std::invalid_argument when the wrist limits of p do not have the structure above.
WristDexterity wrist_dexterity_exact(const KinematicParameters& p, const Eigen::Vector3d& p_0W);

// sigma_min of J_0W (wrist point, base frame) at q: zero exactly where det J = 0 (shoulder,
// elbow and wrist singularities), in the mixed units of a 6x6 Jacobian (m/rad and 1).
double sigma_min_wrist(const KinematicParameters& p, const JointVector& q_rad);

}  // namespace puma::workspace
