#include "puma560/dynamics/coriolis.hpp"

#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/spatial.hpp"

namespace puma {

namespace {

using spatial::cross;
using spatial::dot;
using spatial::Force;
using spatial::Motion;

struct VelocityState {
  spatial::ChainState chain;
  std::array<Motion, kDof> v;                         // velocity of link i, frame 0
  std::array<Motion, kDof> S_dot;                     // dS_i/dt = v_i x S_i
  std::array<Force, kDof> H;                          // momentum of links i..6
  std::array<Force, kDof> F;                          // I^c_i S_i
  std::array<Force, kDof> G;                          // I^c_i S_dot_i
  std::array<spatial::Inertia, kDof> composite_rate;  // d/dt I^c_i
};

// d/dt of a body's inertia in the fixed frame 0 when the body moves with v = [w; v_O]: an
// inertia again, with m_dot = 0, h_dot = m v_O + w x h and
// I_dot = [w] I - I [w] + 2 (h . v_O) 1 - v_O h^T - h v_O^T (proofs/coriolis_matrix.md).
spatial::Inertia inertia_rate(const spatial::Inertia& M, const Motion& v) {
  spatial::Inertia d;
  d.m = 0;
  d.h = M.m * v.v + v.w.cross(M.h);
  Eigen::Matrix3d W;  // [w] I
  for (int c = 0; c < 3; ++c) W.col(c) = v.w.cross(M.I.col(c));
  d.I = W + W.transpose() +  // [w] I - I [w] = W + W^T for symmetric I
        2 * M.h.dot(v.v) * Eigen::Matrix3d::Identity() - v.v * M.h.transpose() -
        M.h * v.v.transpose();
  return d;
}

VelocityState velocity_state(const DynamicModel& dm, const JointVector& q, const JointVector& qd) {
  VelocityState s{spatial::chain_state(dm, q), {}, {}, {}, {}, {}, {}};
  const auto& c = s.chain;
  Motion v;
  for (int i = 0; i < kDof; ++i) {
    v = v + c.S[i] * qd[i];
    s.v[i] = v;
    s.S_dot[i] = cross(v, c.S[i]);
  }
  Force H;
  spatial::Inertia rate;
  for (int i = kDof - 1; i >= 0; --i) {
    H += c.body[i] * s.v[i];
    s.H[i] = H;
    rate += inertia_rate(c.body[i], s.v[i]);
    s.composite_rate[i] = rate;
    s.F[i] = c.composite[i] * c.S[i];
    s.G[i] = c.composite[i] * s.S_dot[i];
  }
  return s;
}

// A_dot_jl = S_dot_j . F_l + S_j . F_dot_l (j <= l), with F_l = I^c_l S_l and
// F_dot_l = (d/dt I^c_l) S_l + I^c_l S_dot_l.
Matrix6 inertia_derivative(const VelocityState& s) {
  const auto& c = s.chain;
  Matrix6 Ad;
  for (int l = 0; l < kDof; ++l) {
    const Force Fd = s.composite_rate[l] * c.S[l] + s.G[l];
    for (int j = 0; j <= l; ++j) Ad(j, l) = Ad(l, j) = dot(s.S_dot[j], s.F[l]) + dot(c.S[j], Fd);
  }
  return Ad;
}

// N_jk = dp_j / dq_k (qd held fixed), p = A qd:
//   k <  j: -S_j . I^c_j (S_k x v_k) = S_dot_k . F_j   (the spatial inertia is symmetric)
//   k >= j:  S_j . [S_k x* H_k + I^c_k S_dot_k]
Matrix6 momentum_gradient(const VelocityState& s) {
  const auto& c = s.chain;
  Matrix6 N;
  for (int k = 0; k < kDof; ++k) {
    const Force own = cross(c.S[k], s.H[k]) + s.G[k];
    for (int j = 0; j <= k; ++j) N(j, k) = dot(c.S[j], own);
    for (int j = k + 1; j < kDof; ++j) N(j, k) = dot(s.S_dot[k], s.F[j]);
  }
  return N;
}

}  // namespace

Matrix6 inertia_time_derivative(const DynamicModel& dm, const JointVector& q,
                                const JointVector& qd) {
  require_finite(q, "q");
  require_finite(qd, "qd");
  return inertia_derivative(velocity_state(dm, q, qd));
}

Matrix6 coriolis_matrix(const DynamicModel& dm, const JointVector& q, const JointVector& qd) {
  require_finite(q, "q");
  require_finite(qd, "qd");
  const VelocityState s = velocity_state(dm, q, qd);
  const Matrix6 N = momentum_gradient(s);
  return 0.5 * inertia_derivative(s) + 0.5 * (N - N.transpose());
}

std::array<Matrix6, kDof> christoffel_symbols(const DynamicModel& dm, const JointVector& q) {
  std::array<Matrix6, kDof> gamma;
  for (int k = 0; k < kDof; ++k)  // C is linear in qd: C(q, e_k)_ij = Gamma_ijk
    gamma[k] = coriolis_matrix(dm, q, JointVector::Unit(k));
  return gamma;
}

FactorisedCoriolis factorised_coriolis(const DynamicModel& dm, const JointVector& q) {
  const auto gamma = christoffel_symbols(dm, q);
  FactorisedCoriolis out;
  for (int i = 0; i < kDof; ++i) {
    int pair = 0;
    for (int j = 0; j < kDof; ++j) {
      out.C_centrifugal(i, j) = gamma[j](i, j);
      for (int k = j + 1; k < kDof; ++k) out.B(i, pair++) = 2 * gamma[k](i, j);
    }
  }
  return out;
}

Eigen::Matrix<double, kVelocityPairs, 1> velocity_products(const JointVector& qd) {
  Eigen::Matrix<double, kVelocityPairs, 1> out;
  int pair = 0;
  for (int j = 0; j < kDof; ++j)
    for (int k = j + 1; k < kDof; ++k) out[pair++] = qd[j] * qd[k];
  return out;
}

JointVector velocity_squares(const JointVector& qd) { return qd.cwiseProduct(qd); }

}  // namespace puma
