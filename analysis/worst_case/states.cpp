// Trajectory states and the state box of the worst-case search (states.hpp).
#include "states.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

#include "puma560/control/task_coordinates.hpp"

namespace puma::worst_case {

std::vector<std::string> direction_names(ControlSpace space) {
  if (space == ControlSpace::planar) return {"x_c", "z_c", "phi"};
  return {"x_c", "y_c", "z_c", "alpha", "beta", "gamma"};
}

bool is_orientation(ControlSpace space, int i) noexcept {
  return space == ControlSpace::planar ? i == 2 : i >= 3;
}

ArmState arm_state(const KinematicParameters& kp, const std::vector<int>& free_joints,
                   ControlSpace space, const ReferenceSample& ref, const JointVector& q,
                   const JointVector& qd, const JointVector& qdd) {
  const TaskCoordinates c = task_coordinates(kp, free_joints, space, ref, q, qd, false);
  ArmState s;
  s.t_s = ref.desired.t_s;
  s.q_rad = q;
  s.qd_rad_s = qd;
  s.qdd_rad_s2 = qdd;
  s.PJ = c.P * c.J;
  for (int i = 0; i < c.m; ++i)
    if (c.selection(i) == 1.0) s.rows.push_back(i);
  return s;
}

std::vector<ArmState> trajectory_states(const KinematicParameters& kp,
                                        const std::vector<int>& free_joints,
                                        const TaskReference& reference, const JointVector& q_start,
                                        double t_end_s, double dt_s) {
  std::vector<ArmState> out;
  JointVector q = q_start;
  const auto count = static_cast<long>(std::floor(t_end_s / dt_s + 1e-9));
  for (long k = 0; k <= count; ++k) {
    const double t = std::min(t_end_s, static_cast<double>(k) * dt_s);
    const ReferenceSample ref = reference.sample(t);
    // Newton on e_X = X^d - X(q) (base-frame coordinates), J the analytic Jacobian.
    double err = 1;
    for (int it = 0; it < 20 && err > 1e-12; ++it) {
      const TaskCoordinates c =
          task_coordinates(kp, free_joints, reference.space(), ref, q, JointVector::Zero(), false);
      const Eigen::VectorXd dq = c.J.partialPivLu().solve(c.e_X);
      for (std::size_t j = 0; j < free_joints.size(); ++j)
        q(free_joints[j]) += dq(static_cast<Eigen::Index>(j));
      err = c.e_X.cwiseAbs().maxCoeff();
    }
    if (err > 1e-9)
      throw std::runtime_error("trajectory_states: Newton did not converge at t = " +
                               std::to_string(t));
    JointVector qd = JointVector::Zero(), qdd = JointVector::Zero();
    const TaskCoordinates c0 =
        task_coordinates(kp, free_joints, reference.space(), ref, q, qd, false);
    const Eigen::VectorXd qd_f = c0.J.partialPivLu().solve(c0.Xd_dot);
    for (std::size_t j = 0; j < free_joints.size(); ++j)
      qd(free_joints[j]) = qd_f(static_cast<Eigen::Index>(j));
    const TaskCoordinates c1 =
        task_coordinates(kp, free_joints, reference.space(), ref, q, qd, true);
    const Eigen::VectorXd qdd_f = c1.J.partialPivLu().solve(c1.Xd_ddot - c1.J_dot_qdot);
    for (std::size_t j = 0; j < free_joints.size(); ++j)
      qdd(free_joints[j]) = qdd_f(static_cast<Eigen::Index>(j));
    out.push_back(arm_state(kp, free_joints, reference.space(), ref, q, qd, qdd));
  }
  return out;
}

void rate_bounds_from(const std::vector<ArmState>& states, const std::vector<int>& free_joints,
                      double factor, Eigen::VectorXd& qd_max, Eigen::VectorXd& qdd_max) {
  const auto n = static_cast<Eigen::Index>(free_joints.size());
  qd_max = Eigen::VectorXd::Zero(n);
  qdd_max = Eigen::VectorXd::Zero(n);
  for (const ArmState& s : states)
    for (Eigen::Index j = 0; j < n; ++j) {
      qd_max(j) =
          std::max(qd_max(j), std::abs(s.qd_rad_s(free_joints[static_cast<std::size_t>(j)])));
      qdd_max(j) =
          std::max(qdd_max(j), std::abs(s.qdd_rad_s2(free_joints[static_cast<std::size_t>(j)])));
    }
  qd_max *= factor;
  qdd_max *= factor;
}

}  // namespace puma::worst_case
