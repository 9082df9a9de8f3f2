// The outward recursion of Newton-Euler in the modified-DH link frames (Craig, Introduction
// to Robotics, eqs. 6.45-6.47): angular velocity and acceleration of each link and the
// linear acceleration of its origin, all in the link's own frame, with gravity entered as
// an upward acceleration of the base. Internal to lib/puma560/dynamics (inverse_dynamics,
// regressor).
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "puma560/dynamics/dynamic_model.hpp"

namespace puma::detail {

struct LinkMotion {
  Eigen::Matrix3d R_prev;  // R_{i-1,i}
  Eigen::Vector3d p_prev;  // origin of frame i in frame i-1
  Eigen::Vector3d w;       // omega_i, frame i
  Eigen::Vector3d wd;      // omega_dot_i, frame i
  Eigen::Vector3d a;       // acceleration of O_i (+ gravity), frame i
};

using ChainMotion = std::array<LinkMotion, kDof>;

inline ChainMotion outward_recursion(const DynamicModel& dm, const JointVector& q,
                                     const JointVector& qd, const JointVector& qdd,
                                     double gravity_m_s2) noexcept {
  const KinematicParameters& p = dm.kinematics;
  ChainMotion out;
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), wd = Eigen::Vector3d::Zero();
  Eigen::Vector3d a(0, 0, gravity_m_s2);  // gravity along -z0 as a base acceleration +g z0
  for (int i = 0; i < kDof; ++i) {
    LinkMotion& L = out[i];
    const double ct = std::cos(q[i]), st = std::sin(q[i]);
    const double ca = p.cos_alpha_prev[i], sa = p.sin_alpha_prev[i];
    L.R_prev << ct, -st, 0, st * ca, ct * ca, -sa, st * sa, ct * sa, ca;  // (1.2)
    L.p_prev << p.a_prev_m[i], -sa * p.d_m[i], ca * p.d_m[i];
    const Eigen::Matrix3d Rt = L.R_prev.transpose();
    // Acceleration of O_i from the motion of link i-1 (Craig 6.47).
    a = Rt * (a + wd.cross(L.p_prev) + w.cross(w.cross(L.p_prev)));
    const Eigen::Vector3d w_in = Rt * w;
    L.w = w_in + Eigen::Vector3d(0, 0, qd[i]);
    L.wd = Rt * wd + w_in.cross(Eigen::Vector3d(0, 0, qd[i])) + Eigen::Vector3d(0, 0, qdd[i]);
    L.a = a;
    w = L.w;
    wd = L.wd;
  }
  return out;
}

}  // namespace puma::detail
