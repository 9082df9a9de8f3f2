#include "puma560/control/task_coordinates.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

#include "puma560/kinematics/jacobian.hpp"
#include "puma560/model/angles.hpp"

namespace puma {

int task_dimension(ControlSpace space) noexcept { return space == ControlSpace::planar ? 3 : 6; }
int normal_coordinate(ControlSpace space) noexcept { return space == ControlSpace::planar ? 1 : 2; }

namespace {

void check_free_joints(ControlSpace space, bool fits) {
  if (!fits) {
    throw std::invalid_argument(
        space == ControlSpace::planar
            ? "task coordinates: the planar space needs free joints 2, 3, 5"
            : "task coordinates: the spatial space needs all six joints free");
  }
}

// phi of R_0E = RotY(phi): R(0, 2) = sin phi, R(0, 0) = cos phi.
double planar_angle(const Eigen::Matrix3d& R) noexcept { return std::atan2(R(0, 2), R(0, 0)); }

}  // namespace

TaskCoordinates task_coordinates(const KinematicParameters& kp, const std::vector<int>& free_joints,
                                 ControlSpace space, const ReferenceSample& ref,
                                 const JointVector& q_rad, const JointVector& qd_rad_s,
                                 bool with_J_dot, double min_sin_beta) {
  if (!q_rad.allFinite() || !qd_rad_s.allFinite()) {
    throw std::invalid_argument("task coordinates: non-finite joint state");
  }
  check_free_joints(space, fits_space(free_joints, space));
  return task_coordinates(kp, free_joints_of(space), space, ref, q_rad, qd_rad_s, with_J_dot,
                          min_sin_beta);
}

TaskCoordinates task_coordinates(const KinematicParameters& kp, const JointIndices& free_joints,
                                 ControlSpace space, const ReferenceSample& ref,
                                 const JointVector& q_rad, const JointVector& qd_rad_s,
                                 bool with_J_dot, double min_sin_beta) {
  if (!q_rad.allFinite() || !qd_rad_s.allFinite()) {
    throw std::invalid_argument("task coordinates: non-finite joint state");
  }
  const JointIndices expected = free_joints_of(space);
  check_free_joints(space, free_joints.size() == expected.size() && free_joints == expected);
  TaskCoordinates c;
  c.space = space;
  c.mode = ref.mode;
  c.m = task_dimension(space);
  c.n = static_cast<int>(free_joints.size());
  c.normal_row = normal_coordinate(space);
  c.selection = TaskVector::Ones(c.m);
  if (ref.mode == ControlMode::contact) c.selection[c.normal_row] = 0;
  c.inward_normal_0 = ref.R_c0.row(2).transpose();

  const Pose X_0E = forward_kinematics(kp, q_rad);
  const Matrix6 J6 = geometric_jacobian(kp, q_rad, JacobianPoint::tool, JacobianFrame::base);
  Matrix6 J6_dot = Matrix6::Zero();
  if (with_J_dot) J6_dot = geometric_jacobian_derivative(kp, q_rad, qd_rad_s, JacobianPoint::tool);
  const Vector6 jdqd = jdot_qdot(kp, q_rad, qd_rad_s, JacobianPoint::tool);

  c.J_0E.resize(6, c.n);
  for (int j = 0; j < c.n; ++j) c.J_0E.col(j) = J6.col(free_joints[j]);
  const TaskSample& d = ref.desired;
  const Eigen::Vector3d p = X_0E.translation();
  const Eigen::Matrix3d R = X_0E.linear();

  c.P = TaskMatrix::Identity(c.m, c.m);
  c.P_dot = TaskMatrix::Zero(c.m, c.m);
  c.J.resize(c.m, c.n);
  c.J_dot = TaskJacobian::Zero(c.m, c.n);
  c.X.resize(c.m);
  c.Xd.resize(c.m);
  c.Xd_dot.resize(c.m);
  c.Xd_ddot.resize(c.m);
  c.J_dot_qdot.resize(c.m);

  if (space == ControlSpace::planar) {
    // Rows vx, vz, wy of J_0E; compliance rows x_c, z_c of R_c0 restricted to (x, z).
    constexpr int rows[3] = {0, 2, 4};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < c.n; ++j) {
        const int col = free_joints[j];
        c.J(i, j) = J6(rows[i], col);
        c.J_dot(i, j) = J6_dot(rows[i], col);
      }
      c.J_dot_qdot[i] = jdqd[rows[i]];
    }
    for (int i = 0; i < 2; ++i) {
      const int rc = i == 0 ? 0 : 2;
      c.P(i, 0) = ref.R_c0(rc, 0);
      c.P(i, 1) = ref.R_c0(rc, 2);
      c.P_dot(i, 0) = ref.R_c0_dot(rc, 0);
      c.P_dot(i, 1) = ref.R_c0_dot(rc, 2);
    }
    c.X << p.x(), p.z(), planar_angle(R);
    c.Xd << d.p_0E_m.x(), d.p_0E_m.z(), planar_angle(d.R_0E);
    c.Xd_dot << d.v_0E_m_s.x(), d.v_0E_m_s.z(), d.w_0E_rad_s.y();
    c.Xd_ddot << d.a_0E_m_s2.x(), d.a_0E_m_s2.z(), d.wd_0E_rad_s2.y();
  } else {
    const EulerZyzResult eul = euler_zyz_from_rotation(R);
    c.sin_beta = std::sin(eul.angles.beta_rad);
    if (eul.euler_case != EulerCase::regular || std::abs(c.sin_beta) <= min_sin_beta) {
      throw std::domain_error(
          "task coordinates: the tool orientation is at the Z-Y-Z Euler "
          "singularity (sin beta = " +
          std::to_string(c.sin_beta) + ")");
    }
    if (!d.euler_defined) {
      throw std::domain_error(
          "task coordinates: the desired orientation is at the Z-Y-Z Euler singularity");
    }
    // (1.67): J_a = diag(I, E^-1) J_0E; its derivative along q_dot:
    // d/dt E^-1 = -E^-1 E_dot E^-1, E_dot along e_dot = E^-1 w (1.63).
    const Eigen::Matrix3d E = euler_zyz_rate_matrix(eul.angles);
    const auto lu = E.partialPivLu();
    const Eigen::Matrix3d E_inv = lu.inverse();
    const Eigen::Vector3d w = J6.bottomRows<3>() * qd_rad_s;
    const Eigen::Vector3d e_dot = E_inv * w;
    const Eigen::Matrix3d E_dot = euler_zyz_rate_matrix_derivative(eul.angles, e_dot[0], e_dot[1]);
    Eigen::Matrix<double, 6, 6> Ja;
    Ja.topRows<3>() = J6.topRows<3>();
    Ja.bottomRows<3>() = E_inv * J6.bottomRows<3>();
    Eigen::Matrix<double, 6, 6> Ja_dot;
    Ja_dot.topRows<3>() = J6_dot.topRows<3>();
    Ja_dot.bottomRows<3>() =
        E_inv * J6_dot.bottomRows<3>() - E_inv * E_dot * E_inv * J6.bottomRows<3>();
    c.J = Ja;
    c.J_dot = Ja_dot;
    c.J_dot_qdot.head<3>() = jdqd.head<3>();
    c.J_dot_qdot.tail<3>() = E_inv * (jdqd.tail<3>() - E_dot * e_dot);
    c.P.topLeftCorner<3, 3>() = ref.R_c0;
    c.P_dot.topLeftCorner<3, 3>() = ref.R_c0_dot;
    c.X << p, eul.angles.alpha_rad, eul.angles.beta_rad, eul.angles.gamma_rad;
    c.Xd << d.p_0E_m, d.euler.alpha_rad, d.euler.beta_rad, d.euler.gamma_rad;
    c.Xd_dot << d.v_0E_m_s, d.euler_rate_rad_s;
    c.Xd_ddot << d.a_0E_m_s2, d.euler_acceleration_rad_s2;
  }
  if (!with_J_dot) c.J_dot.setZero();
  c.X_dot = c.J * qd_rad_s(free_joints);
  c.e_X = c.Xd - c.X;
  const int first_angle = space == ControlSpace::planar ? 2 : 3;
  for (int i = first_angle; i < c.m; ++i) c.e_X[i] = wrap_to_pi(c.e_X[i]);
  c.e_X_dot = c.Xd_dot - c.X_dot;
  return c;
}

}  // namespace puma
