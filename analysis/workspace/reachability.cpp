#include "reachability.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Dense>

#include "puma560/kinematics/differential_inverse.hpp"
#include "puma560/kinematics/inverse_kinematics.hpp"
#include "puma560/kinematics/jacobian.hpp"

namespace puma::workspace {

namespace {
constexpr double kNoLimit_rad = 1e9;

IkResult solve_within_limits(const KinematicParameters& p, const Eigen::Matrix3d& R,
                             const Eigen::Vector3d& position) {
  Pose X = Pose::Identity();
  X.linear() = R;
  X.translation() = position;
  IkOptions options;
  options.apply_joint_limits = true;
  return inverse_kinematics(p, X, options);
}
}  // namespace

KinematicParameters wrist_centre_parameters(const KinematicParameters& p, const JointBox& box) {
  KinematicParameters w = p;
  w.tool_length_m = 0;
  for (int i = 0; i < kDof; ++i) {
    w.lower_limit_rad[i] = i < 3 ? box.lower[i] : -kNoLimit_rad;
    w.upper_limit_rad[i] = i < 3 ? box.upper[i] : kNoLimit_rad;
  }
  return w;
}

bool wrist_centre_reachable(const KinematicParameters& wrist, const Eigen::Vector3d& p_0W) {
  return solve_within_limits(wrist, Eigen::Matrix3d::Identity(), p_0W).count > 0;
}

std::vector<JointVector> wrist_centre_solutions(const KinematicParameters& wrist,
                                                const Eigen::Vector3d& p_0W) {
  const IkResult r = solve_within_limits(wrist, Eigen::Matrix3d::Identity(), p_0W);
  std::vector<JointVector> q;
  q.reserve(static_cast<std::size_t>(r.count));
  for (int i = 0; i < r.count; ++i) q.push_back(r.solutions[i].q_rad);
  return q;
}

std::vector<Eigen::Matrix3d> test_orientations(std::uint64_t seed, int count) {
  std::vector<Eigen::Matrix3d> R;
  for (int i = 0; i < count; ++i) {
    SplitMix64 g = sample_generator(seed, Stream::orientations, static_cast<std::uint64_t>(i));
    R.push_back(uniform_rotation(g));
  }
  return R;
}

bool pose_reachable(const KinematicParameters& p, const Eigen::Matrix3d& R_0E,
                    const Eigen::Vector3d& p_0E) {
  return solve_within_limits(p, R_0E, p_0E).count > 0;
}

int reachable_orientation_prefix(const KinematicParameters& p, const Eigen::Vector3d& p_0E,
                                 const std::vector<Eigen::Matrix3d>& orientations) {
  int n = 0;
  for (const Eigen::Matrix3d& R : orientations) {
    if (!pose_reachable(p, R, p_0E)) break;
    ++n;
  }
  return n;
}

int reachable_orientation_count(const KinematicParameters& p, const Eigen::Vector3d& p_0E,
                                const std::vector<Eigen::Matrix3d>& orientations) {
  int n = 0;
  for (const Eigen::Matrix3d& R : orientations) n += pose_reachable(p, R, p_0E) ? 1 : 0;
  return n;
}

namespace {

// The point of conv{points} nearest the origin (at most a handful of points): the best
// projection of the origin onto the affine hull of a subset whose barycentric coordinates
// are all non-negative.
Eigen::Vector3d nearest_point_of_hull(const std::vector<Eigen::Vector3d>& points) {
  const int n = static_cast<int>(points.size());
  Eigen::Vector3d best = points[0];
  for (unsigned mask = 1; mask < (1u << n); ++mask) {
    std::vector<int> idx;
    for (int i = 0; i < n; ++i)
      if (mask & (1u << i)) idx.push_back(i);
    if (idx.size() > 4) continue;
    const Eigen::Vector3d& p0 = points[idx[0]];
    const int m = static_cast<int>(idx.size()) - 1;
    Eigen::Vector3d x = p0;
    if (m > 0) {
      Eigen::MatrixXd A(3, m);
      for (int j = 0; j < m; ++j) A.col(j) = points[idx[j + 1]] - p0;
      const Eigen::MatrixXd AtA = A.transpose() * A;
      Eigen::FullPivLU<Eigen::MatrixXd> lu(AtA);
      if (lu.rank() < m) continue;  // degenerate: a smaller subset covers it
      const Eigen::VectorXd mu = lu.solve(-A.transpose() * p0);
      if (mu.minCoeff() < -1e-12 || mu.sum() > 1 + 1e-12)
        continue;  // projection outside the simplex
      x = p0 + A * mu;
    }
    if (x.norm() < best.norm()) best = x;
  }
  return best;
}

}  // namespace

WristDexterity wrist_dexterity_exact(const KinematicParameters& p, const Eigen::Vector3d& p_0W) {
  const double b = p.upper_limit_rad[4];
  if (std::abs(p.lower_limit_rad[4] + b) > 1e-12 || b < std::numbers::pi / 2 ||
      b >= std::numbers::pi || p.upper_limit_rad[3] - p.lower_limit_rad[3] < std::numbers::pi ||
      p.upper_limit_rad[5] - p.lower_limit_rad[5] < 2 * std::numbers::pi)
    throw std::invalid_argument(
        "wrist_dexterity_exact needs theta5 in [-b, b] with b in [pi/2, pi), a theta4 range of "
        "at least pi and a theta6 range of at least 2 pi");
  const KinematicParameters wrist = wrist_centre_parameters(p, joint_limit_box(p));
  std::vector<Eigen::Vector3d> axes;
  for (const JointVector& q : wrist_centre_solutions(wrist, p_0W)) {
    const Eigen::Vector3d z4 = link_frames(p, q).X_0i[3].linear().col(2);
    bool known = false;
    for (const Eigen::Vector3d& u : axes) known = known || (u - z4).norm() < 1e-9;
    if (!known) axes.push_back(z4);
  }
  WristDexterity d;
  d.arm_solutions = static_cast<int>(axes.size());
  const double cap = -std::cos(b);
  if (axes.empty()) {
    d.margin = cap - 1;
    return d;
  }
  const Eigen::Vector3d x = nearest_point_of_hull(axes);
  d.hull_distance = x.norm();
  d.margin = cap - d.hull_distance;
  d.dexterous = d.margin >= 0;
  // The direction d maximising min_k angle(d, u_k) is -x/|x|: its angle to every u_k exceeds b.
  if (!d.dexterous) d.unreachable_approach = -x.normalized();
  return d;
}

double sigma_min_wrist(const KinematicParameters& p, const JointVector& q) {
  return singular_value_measures(
             geometric_jacobian(p, q, JacobianPoint::wrist, JacobianFrame::base))
      .sigma_min;
}

}  // namespace puma::workspace
