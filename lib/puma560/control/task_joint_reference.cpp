#include "puma560/control/task_joint_reference.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "puma560/control/task_coordinates.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/kinematics/jacobian.hpp"

namespace puma {

namespace {

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace

TaskJointReference::TaskJointReference(KinematicParameters kinematics, std::vector<int> free_joints,
                                       std::shared_ptr<const TaskReference> reference,
                                       const JointVector& q_start_rad, double end_time_s,
                                       double grid_s)
    : kp_(std::move(kinematics)),
      free_(joint_indices(free_joints)),
      reference_(std::move(reference)),
      grid_s_(grid_s) {
  if (!reference_) throw std::invalid_argument("TaskJointReference: no reference");
  if (!(grid_s_ > 0) || !(end_time_s >= 0))
    throw std::invalid_argument("TaskJointReference: bad grid or end time");
  if (reference_->space() == ControlSpace::planar) {
    rows_ = decltype(rows_){{0, 2, 4}};  // v_x, v_z, w_y
  } else {
    rows_ = decltype(rows_){{0, 1, 2, 3, 4, 5}};
  }
  if (free_.size() != rows_.size()) {
    throw std::invalid_argument(
        "TaskJointReference: the free joints do not fit the reference's space");
  }
  const auto n = static_cast<std::size_t>(std::ceil(end_time_s / grid_s_)) + 1;
  grid_.reserve(n);
  JointVector q = solve(0.0, q_start_rad);
  grid_.push_back(q);
  for (std::size_t k = 1; k < n; ++k) {
    q = solve(static_cast<double>(k) * grid_s_, q);
    grid_.push_back(q);
  }
}

JointVector TaskJointReference::solve(double t_s, const JointVector& q_guess) const {
  const TaskSample d = reference_->sample(t_s).desired;
  JointVector q = q_guess;
  const Eigen::Index m = rows_.size();
  for (int it = 0; it < 50; ++it) {
    const Pose X = forward_kinematics(kp_, q);
    Vector6 e;
    e << d.p_0E_m - X.translation(), rotation_vector(d.R_0E * X.linear().transpose());
    const TaskVector e_sel = e(rows_);
    if (e_sel.cwiseAbs().maxCoeff() < 1e-13) return q;
    const Matrix6 J = geometric_jacobian(kp_, q);
    const TaskMatrix J_f = J(rows_, free_);
    const TaskVector dq = J_f.partialPivLu().solve(e_sel);
    if (!dq.allFinite()) break;
    for (Eigen::Index i = 0; i < m; ++i) q[free_[i]] += dq[i];
    if (dq.cwiseAbs().maxCoeff() < 1e-15) return q;
  }
  const Pose X = forward_kinematics(kp_, q);
  if ((d.p_0E_m - X.translation()).norm() < 1e-10) return q;
  throw std::domain_error("TaskJointReference: inverse kinematics did not converge at t = " +
                          std::to_string(t_s) + " s");
}

JointReferenceSample TaskJointReference::sample(double t_s) const {
  const double k_real = std::floor(std::max(t_s, 0.0) / grid_s_);
  const auto k = std::min(static_cast<std::size_t>(k_real), grid_.size() - 1);
  JointReferenceSample out;
  out.q_rad = solve(t_s, grid_[k]);
  const TaskSample d = reference_->sample(t_s).desired;
  const Matrix6 J = geometric_jacobian(kp_, out.q_rad);
  const TaskMatrix J_f = J(rows_, free_);
  const auto lu = J_f.partialPivLu();
  const Vector6 V = d.twist_0E();
  const TaskVector V_sel = V(rows_);
  const TaskVector qd = lu.solve(V_sel);
  for (Eigen::Index i = 0; i < free_.size(); ++i) out.qd_rad_s[free_[i]] = qd[i];
  const Vector6 b = jdot_qdot(kp_, out.q_rad, out.qd_rad_s);
  const Vector6 Vd = d.twist_rate_0E() - b;
  const TaskVector Vd_sel = Vd(rows_);
  const TaskVector qdd = lu.solve(Vd_sel);
  for (Eigen::Index i = 0; i < free_.size(); ++i) out.qdd_rad_s2[free_[i]] = qdd[i];
  return out;
}

}  // namespace puma
