// Spatial (6-D) vectors and rigid-body inertias in frame 0, for the joint-space algorithms
// (joint_space_inertia, coriolis). Internal to lib/puma560/dynamics.
// Motion vectors are [omega; v_O] (v_O: velocity of the point at the origin of frame 0),
// force vectors [n_O; f] (moment about that origin; force), as in Featherstone, "Rigid Body
// Dynamics Algorithms", ch. 2. (The public Jacobians order twists (v, omega).)
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"

namespace puma::spatial {

struct Motion {
  Eigen::Vector3d w = Eigen::Vector3d::Zero();  // angular
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  // linear, at the origin of frame 0
  Motion operator+(const Motion& o) const { return {w + o.w, v + o.v}; }
  Motion operator-(const Motion& o) const { return {w - o.w, v - o.v}; }
  Motion operator*(double s) const { return {w * s, v * s}; }
};

struct Force {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();  // moment about the origin of frame 0
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  Force operator+(const Force& o) const { return {n + o.n, f + o.f}; }
  Force operator-(const Force& o) const { return {n - o.n, f - o.f}; }
  Force& operator+=(const Force& o) {
    n += o.n;
    f += o.f;
    return *this;
  }
};

inline double dot(const Motion& m, const Force& f) { return m.w.dot(f.n) + m.v.dot(f.f); }

// a x b for motion vectors (crm).
inline Motion cross(const Motion& a, const Motion& b) {
  return {a.w.cross(b.w), a.w.cross(b.v) + a.v.cross(b.w)};
}
// a x* f (crf).
inline Force cross(const Motion& a, const Force& f) {
  return {a.w.cross(f.n) + a.v.cross(f.f), a.w.cross(f.f)};
}

// Rigid-body inertia about the origin of frame 0: mass, first moment h = m c, rotational
// inertia I_O.
struct Inertia {
  double m = 0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  Force operator*(const Motion& x) const {
    return {I * x.w + h.cross(x.v), m * x.v - h.cross(x.w)};
  }
  Inertia& operator+=(const Inertia& o) {
    m += o.m;
    h += o.h;
    I += o.I;
    return *this;
  }
};

// Link i's inertia in frame 0, from its standard parameters (frame i, about O_i) and X_0i.
inline Inertia to_base(const LinkInertialParameters& s, const Pose& X_0i) {
  const Eigen::Matrix3d& R = X_0i.linear();
  const Eigen::Vector3d o = X_0i.translation();
  const Eigen::Vector3d h_rot = R * s.first_moment_kg_m;  // m (c - o), frame-0 axes
  Inertia out;
  out.m = s.mass_kg;
  out.h = s.mass_kg * o + h_rot;
  // Shift from O_i to the origin of frame 0 without dividing by m:
  // I_0 = R I_Oi R^T + m (|o|^2 1 - o o^T) + 2 (o.h') 1 - o h'^T - h' o^T
  //     = R I_Oi R^T - o g^T - g o^T + (o . (m o + 2 h')) 1,  g = m o / 2 + h'.
  // Only the six distinct entries are formed (A(q) and C(q, qd) call this for every link).
  const Eigen::Matrix3d T = R * s.inertia_origin_kg_m2;
  const Eigen::Vector3d g = 0.5 * s.mass_kg * o + h_rot;
  const double diagonal_shift = o.dot(s.mass_kg * o + 2 * h_rot);
  for (int r = 0; r < 3; ++r)
    for (int k = r; k < 3; ++k) {
      const double v =
          T.row(r).dot(R.row(k)) - o[r] * g[k] - g[r] * o[k] + (r == k ? diagonal_shift : 0.0);
      out.I(r, k) = out.I(k, r) = v;
    }
  return out;
}

// Joint axes S_i = [z_i; o_i x z_i] and link inertias, all in frame 0.
struct ChainState {
  std::array<Motion, kDof> S;
  std::array<Inertia, kDof> body;
  std::array<Inertia, kDof> composite;  // sum over links i..6
};

inline ChainState chain_state(const DynamicModel& dm, const JointVector& q) {
  const LinkFrames frames = link_frames(dm.kinematics, q);
  ChainState c;
  for (int i = 0; i < kDof; ++i) {
    const Eigen::Vector3d z = frames.X_0i[i].linear().col(2);
    const Eigen::Vector3d o = frames.X_0i[i].translation();
    c.S[i] = {z, o.cross(z)};
    c.body[i] = to_base(dm.links[i], frames.X_0i[i]);
  }
  c.composite[kDof - 1] = c.body[kDof - 1];
  for (int i = kDof - 2; i >= 0; --i) {
    c.composite[i] = c.composite[i + 1];
    c.composite[i] += c.body[i];
  }
  return c;
}

}  // namespace puma::spatial
