#include "puma560/kinematics/jacobian.hpp"

namespace puma {

namespace {

// Joint axes z_i and origins o_i of frames 1..6 in frame 0, the tool point and R_0E.
struct AxesAndOrigins {
  std::array<Eigen::Vector3d, kDof> z;
  std::array<Eigen::Vector3d, kDof> o;
  Eigen::Vector3d point;  // the Jacobian's reference point in frame 0
  Eigen::Matrix3d R_0E;
};

AxesAndOrigins axes_and_origins(const KinematicParameters& p, const JointVector& q,
                                JacobianPoint point) noexcept {
  const LinkFrames f = link_frames(p, q);
  AxesAndOrigins a;
  for (int i = 0; i < kDof; ++i) {
    // In modified DH, joint i turns about z_i through o_i, both of frame i.
    a.z[i] = f.X_0i[i].linear().col(2);
    a.o[i] = f.X_0i[i].translation();
  }
  a.point = point == JacobianPoint::tool ? f.X_0E().translation() : f.X_06().translation();
  a.R_0E = f.X_0E().linear();
  return a;
}

}  // namespace

Matrix6 geometric_jacobian(const KinematicParameters& p, const JointVector& q, JacobianPoint point,
                           JacobianFrame frame) noexcept {
  const AxesAndOrigins a = axes_and_origins(p, q, point);
  Matrix6 J;
  for (int i = 0; i < kDof; ++i) {
    // (1.70) with the modified-DH axis: column i = [z_i x (P - o_i); z_i].
    J.block<3, 1>(0, i) = a.z[i].cross(a.point - a.o[i]);
    J.block<3, 1>(3, i) = a.z[i];
  }
  if (frame == JacobianFrame::tool) {
    const Eigen::Matrix3d Rt = a.R_0E.transpose();
    J.topRows<3>() = Rt * J.topRows<3>();
    J.bottomRows<3>() = Rt * J.bottomRows<3>();
  }
  return J;
}

Matrix6 geometric_jacobian_derivative(const KinematicParameters& p, const JointVector& q,
                                      const JointVector& qdot, JacobianPoint point) noexcept {
  const AxesAndOrigins a = axes_and_origins(p, q, point);
  // omega_i: angular velocity of frame i; v_o[i]: velocity of o_i; v_P: of the point.
  std::array<Eigen::Vector3d, kDof> omega_before;  // of frame i-1 (drives z_i and o_i)
  std::array<Eigen::Vector3d, kDof> v_o;
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int i = 0; i < kDof; ++i) {
    if (i > 0) v += omega.cross(a.o[i] - a.o[i - 1]);
    omega_before[i] = omega;
    v_o[i] = v;
    omega += qdot[i] * a.z[i];
  }
  const Eigen::Vector3d v_P = v + omega.cross(a.point - a.o[kDof - 1]);

  Matrix6 Jdot;
  for (int i = 0; i < kDof; ++i) {
    // z_i is fixed in frame i, which turns with omega_{i-1} (its own joint spins about z_i).
    const Eigen::Vector3d zdot = omega_before[i].cross(a.z[i]);
    Jdot.block<3, 1>(0, i) = zdot.cross(a.point - a.o[i]) + a.z[i].cross(v_P - v_o[i]);
    Jdot.block<3, 1>(3, i) = zdot;
  }
  return Jdot;
}

Vector6 jdot_qdot(const KinematicParameters& p, const JointVector& q, const JointVector& qdot,
                  JacobianPoint point) noexcept {
  return geometric_jacobian_derivative(p, q, qdot, point) * qdot;
}

AnalyticJacobian analytic_jacobian(const KinematicParameters& p, const JointVector& q) noexcept {
  AnalyticJacobian out;
  const Pose X = forward_kinematics(p, q);
  const EulerZyzResult e = euler_zyz_from_rotation(X.linear());
  out.angles = e.angles;
  if (e.euler_case != EulerCase::regular) {
    out.singular = true;
    return out;
  }
  const Matrix6 J0E = geometric_jacobian(p, q, JacobianPoint::tool, JacobianFrame::base);
  // (1.67). E_zyz^-1 in closed form (det E = -sin(beta)).
  const double ca = std::cos(e.angles.alpha_rad), sa = std::sin(e.angles.alpha_rad);
  const double cb = std::cos(e.angles.beta_rad), sb = std::sin(e.angles.beta_rad);
  Eigen::Matrix3d Einv;
  // clang-format off
  Einv << -ca * cb / sb, -sa * cb / sb, 1,
          -sa, ca, 0,
          ca / sb, sa / sb, 0;
  // clang-format on
  out.J.topRows<3>() = J0E.topRows<3>();
  out.J.bottomRows<3>() = Einv * J0E.bottomRows<3>();
  return out;
}

}  // namespace puma
