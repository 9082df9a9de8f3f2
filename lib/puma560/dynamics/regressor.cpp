#include "puma560/dynamics/regressor.hpp"

#include <array>
#include <string>

#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/link_recursion.hpp"

namespace puma {

namespace {
// Symmetric unit matrices for (Ixx, Ixy, Ixz, Iyy, Iyz, Izz).
Eigen::Matrix3d inertia_unit(int e) {
  static constexpr int kRow[6] = {0, 0, 0, 1, 1, 2};
  static constexpr int kCol[6] = {0, 1, 2, 1, 2, 2};
  Eigen::Matrix3d E = Eigen::Matrix3d::Zero();
  E(kRow[e], kCol[e]) = E(kCol[e], kRow[e]) = 1;
  return E;
}
constexpr std::array<const char*, kParametersPerLink> kNames = {
    "m", "hx", "hy", "hz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz", "Ia"};
}  // namespace

Regressor regressor(const DynamicModel& dm, const JointVector& q, const JointVector& qd,
                    const JointVector& qdd) {
  require_finite(q, "q");
  require_finite(qd, "qd");
  require_finite(qdd, "qdd");
  const detail::ChainMotion motion = detail::outward_recursion(dm, q, qd, qdd, dm.gravity_m_s2);
  Regressor Y = Regressor::Zero();
  for (int i = 0; i < kDof; ++i) {
    const detail::LinkMotion& L = motion[i];
    // Wrench about O_i (frame i) per unit parameter: columns of 3 x 10 blocks.
    Eigen::Matrix<double, 3, 10> f = Eigen::Matrix<double, 3, 10>::Zero();
    Eigen::Matrix<double, 3, 10> n = Eigen::Matrix<double, 3, 10>::Zero();
    f.col(0) = L.a;                // mass
    for (int c = 0; c < 3; ++c) {  // first moment h: f = wd x e + w x (w x e), n = e x a
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(c);
      f.col(1 + c) = L.wd.cross(e) + L.w.cross(L.w.cross(e));
      n.col(1 + c) = e.cross(L.a);
    }
    for (int c = 0; c < 6; ++c) {  // inertia about O_i: n = E wd + w x (E w)
      const Eigen::Matrix3d E = inertia_unit(c);
      n.col(4 + c) = E * L.wd + L.w.cross(E * L.w);
    }
    // Carry the wrenches inward to each joint j <= i and project on z_j.
    for (int j = i; j >= 0; --j) {
      Y.block<1, 10>(j, static_cast<Eigen::Index>(i) * kParametersPerLink) = n.row(2);
      if (j == 0) break;
      const detail::LinkMotion& Lj = motion[j];  // frame j in frame j-1
      const Eigen::Matrix<double, 3, 10> f_prev = Lj.R_prev * f;
      n = Lj.R_prev * n;
      for (int c = 0; c < 10; ++c) n.col(c) += Lj.p_prev.cross(f_prev.col(c));
      f = f_prev;
    }
    Y(i, i * kParametersPerLink + 10) = qdd[i];  // rotor inertia
  }
  return Y;
}

ParameterVector parameter_vector(const DynamicModel& dm) {
  ParameterVector chi;
  for (int i = 0; i < kDof; ++i) {
    const LinkInertialParameters& s = dm.links[i];
    const Eigen::Matrix3d& I = s.inertia_origin_kg_m2;
    chi.segment<kParametersPerLink>(static_cast<Eigen::Index>(i) * kParametersPerLink) << s.mass_kg,
        s.first_moment_kg_m, I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2),
        dm.rotor_inertia_kg_m2[i];
  }
  return chi;
}

DynamicModel with_parameters(const DynamicModel& dm, const ParameterVector& chi) {
  DynamicModel out = dm;
  for (int i = 0; i < kDof; ++i) {
    const auto x =
        chi.segment<kParametersPerLink>(static_cast<Eigen::Index>(i) * kParametersPerLink);
    LinkInertialParameters& s = out.links[i];
    s.mass_kg = x[0];
    s.first_moment_kg_m = x.segment<3>(1);
    s.inertia_origin_kg_m2 << x[4], x[5], x[6], x[5], x[7], x[8], x[6], x[8], x[9];
    out.rotor_inertia_kg_m2[i] = x[10];
  }
  return out;
}

std::string parameter_name(int k) {
  return "link " + std::to_string(k / kParametersPerLink + 1) + " " +
         kNames[k % kParametersPerLink];
}

}  // namespace puma
