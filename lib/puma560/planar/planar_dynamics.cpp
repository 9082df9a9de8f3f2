#include "puma560/planar/planar_dynamics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

#include "puma560/dynamics/friction.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/planar/planar_jacobian.hpp"

namespace puma {

namespace {

void require_finite3(const Eigen::Vector3d& v, const char* what) {
  if (!v.allFinite())
    throw std::invalid_argument(std::string("planar dynamics: ") + what +
                                " has a non-finite entry: (" + std::to_string(v[0]) + ", " +
                                std::to_string(v[1]) + ", " + std::to_string(v[2]) + ")");
}

// RotY(phi) acting on a planar (x, z) vector.
Eigen::Matrix2d rot_y(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  Eigen::Matrix2d R;
  R << c, s, -s, c;
  return R;
}

// d/dphi RotY(phi) = RotY(phi) Omega.
const Eigen::Matrix2d& omega() {
  static const Eigen::Matrix2d W = (Eigen::Matrix2d() << 0, 1, -1, 0).finished();
  return W;
}

// phi = T q: absolute segment angles from the joint angles.
const PlanarMatrix& absolute_from_relative() {
  static const PlanarMatrix T = (PlanarMatrix() << 1, 0, 0, 1, 1, 0, 1, 1, 1).finished();
  return T;
}

}  // namespace

PlanarDynamicParameters planar_dynamic_parameters(const DynamicModel& dm) {
  PlanarDynamicParameters dp;
  dp.kinematics = planar_parameters(dm.kinematics);
  dp.gravity_m_s2 = dm.gravity_m_s2;
  dp.options = dm.options;
  // At q = 0 every segment frame has the axes of frame 0, so constant body data read in
  // frame 0 there are segment-frame data.
  const LinkFrames frames = link_frames(dm.kinematics, JointVector::Zero());
  // Segment k turns about joint kPlanarJointIndex[k]; its origin is that joint's frame origin.
  const std::array<std::array<int, 2>, 3> bodies = {{{1, -1}, {2, 3}, {4, 5}}};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d P = frames.X_0i[kPlanarJointIndex[k]].translation();
    PlanarSegment& seg = dp.segments[k];
    for (int i : bodies[k]) {
      if (i < 0) continue;
      const LinkInertialParameters& s = dm.links[i];
      if (!std::isfinite(s.mass_kg) || !s.first_moment_kg_m.allFinite() ||
          !s.inertia_origin_kg_m2.allFinite())
        throw std::invalid_argument("planar dynamics: link " + std::to_string(i + 1) +
                                    " has a non-finite inertial parameter");
      const Eigen::Matrix3d& R = frames.X_0i[i].linear();
      const Eigen::Vector3d o = frames.X_0i[i].translation() - P;  // O_i relative to the axis point
      const Eigen::Vector3d h = R * s.first_moment_kg_m;           // m (c - O_i), frame-0 axes
      const Eigen::Vector3d first = s.mass_kg * o + h;             // m (c - P)
      seg.mass_kg += s.mass_kg;
      seg.first_moment_kg_m += Eigen::Vector2d(first.x(), first.z());
      // Inertia about the y0-parallel axis through P: (R I_O R^T)_yy moved from O_i to P.
      seg.inertia_kg_m2 += (R * s.inertia_origin_kg_m2 * R.transpose())(1, 1) +
                           s.mass_kg * (o.x() * o.x() + o.z() * o.z()) +
                           2 * (o.x() * h.x() + o.z() * h.z());
    }
    if (k < 2) {
      const Eigen::Vector3d L = frames.X_0i[kPlanarJointIndex[k + 1]].translation() - P;
      seg.next_joint_m = {L.x(), L.z()};
    }
    dp.rotor_inertia_kg_m2[k] = dm.rotor_inertia_kg_m2[kPlanarJointIndex[k]];
    dp.friction[k] = dm.friction[kPlanarJointIndex[k]];
  }
  return dp;
}

PlanarDynamicTerms planar_dynamic_terms(const PlanarDynamicParameters& dp, const PlanarJoints& q,
                                        const PlanarJoints& qd) {
  require_finite3(q, "q");
  require_finite3(qd, "q_dot");
  const PlanarMatrix& T = absolute_from_relative();
  const PlanarJoints phi = T * q, phid = T * qd;
  const auto& S = dp.segments;

  // Mass carried beyond segment j, and the first moment of segment j with that mass
  // lumped at its next joint: G_j = H_j + (sum_{k>j} M_k) L_j.
  std::array<double, 3> outboard{S[1].mass_kg + S[2].mass_kg, S[2].mass_kg, 0.0};
  std::array<Eigen::Vector2d, 3> G;
  for (int j = 0; j < 3; ++j) G[j] = S[j].first_moment_kg_m + outboard[j] * S[j].next_joint_m;

  // Inertia in absolute angles: D_jj = J_j + (sum_{k>j} M_k) |L_j|^2,
  // D_jl = L_j^T RotY(phi_l - phi_j) G_l (j < l); and s_jl = dD_jl/dphi_l (antisymmetric).
  PlanarMatrix D = PlanarMatrix::Zero(), Sd = PlanarMatrix::Zero();
  for (int j = 0; j < 3; ++j) {
    D(j, j) = S[j].inertia_kg_m2 + outboard[j] * S[j].next_joint_m.squaredNorm();
    for (int l = j + 1; l < 3; ++l) {
      const Eigen::Matrix2d R = rot_y(phi[l] - phi[j]);
      D(j, l) = D(l, j) = S[j].next_joint_m.dot(R * G[l]);
      Sd(j, l) = S[j].next_joint_m.dot(R * omega() * G[l]);
      Sd(l, j) = -Sd(j, l);
    }
  }
  // Christoffel-consistent C in absolute angles: C_jl = s_jl phi_dot_l (zero diagonal).
  PlanarMatrix Cphi = Sd * phid.asDiagonal();
  // Gravity: V = g sum_j [RotY(phi_j) G_j]_z, dV/dphi_j = -g (G_jx cos phi_j + G_jz sin phi_j).
  PlanarJoints gphi;
  for (int j = 0; j < 3; ++j)
    gphi[j] = -dp.gravity_m_s2 * (G[j].x() * std::cos(phi[j]) + G[j].y() * std::sin(phi[j]));

  // Back to joint angles: phi = T q with T constant.
  PlanarDynamicTerms out;
  out.A = T.transpose() * D * T;
  if (dp.options.include_rotor_inertia) out.A.diagonal() += dp.rotor_inertia_kg_m2;
  out.C = T.transpose() * Cphi * T;
  out.g = T.transpose() * gphi;
  return out;
}

PlanarJoints planar_friction_torque(const PlanarDynamicParameters& dp,
                                    const PlanarJoints& qd) noexcept {
  PlanarJoints tau = PlanarJoints::Zero();
  if (!dp.options.include_friction) return tau;
  for (int k = 0; k < 3; ++k)
    tau[k] = joint_friction_torque(dp.friction[k], qd[k], dp.options.friction_sign,
                                   dp.options.smooth_sign_velocity_rad_s);
  return tau;
}

namespace {

// A(q), C(q, q_dot), g(q) for the two dynamics directions, once the direction's own input
// (q_ddot or tau, named `input_name` in the error) and the wrench F_e are checked finite.
PlanarDynamicTerms checked_terms(const PlanarDynamicParameters& dp, const PlanarJoints& q,
                                 const PlanarJoints& qd, const PlanarJoints& input,
                                 const char* input_name, const PlanarWrench& F_e) {
  require_finite3(input, input_name);
  require_finite3(F_e, "F_e");
  return planar_dynamic_terms(dp, q, qd);
}

}  // namespace

PlanarJoints planar_inverse_dynamics(const PlanarDynamicParameters& dp, const PlanarJoints& q,
                                     const PlanarJoints& qd, const PlanarJoints& qdd,
                                     const PlanarWrench& F_e) {
  const PlanarDynamicTerms t = checked_terms(dp, q, qd, qdd, "q_ddot", F_e);
  return t.A * qdd + t.C * qd + t.g + planar_friction_torque(dp, qd) +
         planar_jacobian(dp.kinematics, q).transpose() * F_e;
}

PlanarJoints planar_forward_dynamics(const PlanarDynamicParameters& dp, const PlanarJoints& q,
                                     const PlanarJoints& qd, const PlanarJoints& tau,
                                     const PlanarWrench& F_e) {
  const PlanarDynamicTerms t = checked_terms(dp, q, qd, tau, "tau", F_e);
  const Eigen::LLT<PlanarMatrix> llt(t.A);
  if (llt.info() != Eigen::Success)
    throw std::domain_error("planar forward dynamics: A(q) is not positive definite");
  return llt.solve(tau - t.C * qd - t.g - planar_friction_torque(dp, qd) -
                   planar_jacobian(dp.kinematics, q).transpose() * F_e);
}

}  // namespace puma
