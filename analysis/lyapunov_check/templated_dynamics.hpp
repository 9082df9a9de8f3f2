// A(q), g(q) and the Christoffel symbols of the PUMA 560 for any scalar type (double for the
// check against lib/puma560/dynamics, Interval for the certified bounds over boxes of the joint
// space), from the same model parameters lib/puma560/dynamics uses (DynamicModel: modified-DH rows,
// standard inertial parameters about the link-frame origins, rotor inertias, gravity).
//
// Algorithm (a second one, independent of the CRBA and Newton-Euler of lib/puma560/dynamics): the
// kinetic energy of link i, with v the velocity of the origin O_i, omega its angular velocity,
// h = m r its first moment and I_O its inertia about O_i,
//   T_i = 1/2 m |v|^2 + v . (omega x h) + 1/2 omega^T I_O omega,
// with v = sum_j v_j qd_j, omega = sum_j w_j qd_j the geometric-Jacobian columns
// (w_j = z_j, v_j = z_j x (p_i - p_j), j <= i), gives Thesis (1.79)'s
//   A_jk = sum_i [m v_j.v_k + v_j.(w_k x h) + v_k.(w_j x h) + w_j^T I_O w_k] (+ Jm G^2 on the
//   diagonal),
// and the potential U = g0 sum_i (m p_i + R_i h)_z gives
//   g_j = dU/dq_j = g0 e_z0 . [z_j x sum_{i >= j} (m_i (p_i - p_j) + R_i h_i)].
// Frames: link i's terms are dot and cross products, so they are evaluated in frame i itself
// (z_j and p_i - p_j brought into frame i through the relative rotations of joints j+1..i only;
// h and I_O are then constants), and g_j in frame j (the links beyond j through joints j+1..i,
// the vertical e_z0 through joints 2..j). The value is the same in any frame; over intervals
// this matters: every rotation by an interval angle inflates what it rotates (wrapping), and a
// frame-1 evaluation would rotate, e.g., link 5's own axis through q2..q5 and back. Joint 1 (z0
// = z1, alpha_0 = a_0 = d_1 = 0) never enters: A, g and Gamma are independent of q1 by
// construction (frame 0 here is the frame of joint 1).
// Christoffel symbols: Gamma_ijk = 1/2 (dA_ij/dq_k + dA_ik/dq_j - dA_jk/dq_i), with dA/dq
// by forward-mode differentiation (dual.hpp).
#pragma once

#include <array>

#include "dual.hpp"
#include "puma560/dynamics/dynamic_model.hpp"

namespace puma::lyapunov {

template <class T>
using Mat6 = std::array<std::array<T, 6>, 6>;
template <class T>
using Vec6 = std::array<T, 6>;
template <class T>
using Vec3 = std::array<T, 3>;
template <class T>
using Mat3 = std::array<std::array<T, 3>, 3>;

namespace detail {

template <class T>
Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class T>
T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class T>
Vec3<T> sub(const Vec3<T>& a, const Vec3<T>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

template <class T>
Mat3<T> identity3() {
  Mat3<T> I;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) I[a][b] = T(a == b ? 1.0 : 0.0);
  return I;
}

// Rotation R_{i-1,i} and origin of frame i in frame i-1 (Thesis (1.2), as link_recursion.hpp),
// i = 1..5 (frame 0 is joint 1's frame, q[0] unused).
template <class T>
struct JointTransform {
  Mat3<T> R;
  Vec3<T> p;
};

template <class T>
std::array<JointTransform<T>, 6> joint_transforms(const DynamicModel& dm, const Vec6<T>& q) {
  const KinematicParameters& k = dm.kinematics;
  std::array<JointTransform<T>, 6> t{};
  t[0].R = identity3<T>();
  t[0].p = {T(0.0), T(0.0), T(0.0)};
  for (int i = 1; i < 6; ++i) {
    const T ct = scalar_cos(q[i]), st = scalar_sin(q[i]);
    const double ca = k.cos_alpha_prev[i], sa = k.sin_alpha_prev[i];
    t[i].R[0] = {ct, -st, T(0.0)};
    t[i].R[1] = {st * ca, ct * ca, T(-sa)};
    t[i].R[2] = {st * sa, ct * sa, T(ca)};
    t[i].p = {T(k.a_prev_m[i]), T(-sa * k.d_m[i]), T(ca * k.d_m[i])};
  }
  return t;
}

template <class T>
Mat3<T> matmul(const Mat3<T>& A, const Mat3<T>& B) {
  Mat3<T> C;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) C[a][b] = A[a][0] * B[0][b] + A[a][1] * B[1][b] + A[a][2] * B[2][b];
  return C;
}
template <class T>
Mat3<T> matmul_transposed(const Mat3<T>& A, const Mat3<T>& B) {  // A B^T
  Mat3<T> C;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) C[a][b] = A[a][0] * B[b][0] + A[a][1] * B[b][1] + A[a][2] * B[b][2];
  return C;
}
template <class T>
Vec3<T> mat_vec(const Mat3<T>& R, const Vec3<T>& v) {
  return {R[0][0] * v[0] + R[0][1] * v[1] + R[0][2] * v[2],
          R[1][0] * v[0] + R[1][1] * v[1] + R[1][2] * v[2],
          R[2][0] * v[0] + R[2][1] * v[1] + R[2][2] * v[2]};
}
template <class T>
Vec3<T> mat_t_vec(const Mat3<T>& R, const Vec3<T>& v) {  // R^T v
  return {R[0][0] * v[0] + R[1][0] * v[1] + R[2][0] * v[2],
          R[0][1] * v[0] + R[1][1] * v[1] + R[2][1] * v[2],
          R[0][2] * v[0] + R[1][2] * v[1] + R[2][2] * v[2]};
}

template <class T>
Vec3<T> rotate(const Mat3<T>& R, const Eigen::Vector3d& v) {
  Vec3<T> out;
  for (int a = 0; a < 3; ++a) out[a] = R[a][0] * v[0] + R[a][1] * v[1] + R[a][2] * v[2];
  return out;
}

// Frames j = 0..i seen from frame i: axes z_j (in frame i coordinates) and origins O_j.
template <class T>
struct SeenFrom {
  std::array<Vec3<T>, 6> z{};  // z_j in frame i
  std::array<Vec3<T>, 6> p;    // O_j in frame i (p[i] = 0)
  Vec3<T> z0;                  // z_0 (vertical, up) in frame i
};

template <class T>
SeenFrom<T> seen_from(const std::array<JointTransform<T>, 6>& t, int i) {
  SeenFrom<T> s{};
  Mat3<T> R = identity3<T>();  // R_{i,j}: frame j axes in frame i
  Vec3<T> p = {T(0.0), T(0.0), T(0.0)};
  s.z[i] = {T(0.0), T(0.0), T(1.0)};
  s.p[i] = p;
  for (int j = i - 1; j >= 0; --j) {
    // Frame j+1 in frame j: R_{j,j+1} = t[j+1].R, O_{j+1} = t[j+1].p. Hence
    // O_j in frame i = O_{j+1} in frame i + R_{i,j+1} (-R_{j,j+1}^T t[j+1].p), R_{i,j} = R_{i,j+1}
    // R_{j,j+1}^T.
    const Vec3<T> back = mat_t_vec(t[j + 1].R, t[j + 1].p);
    const Vec3<T> step = mat_vec(R, back);
    for (int a = 0; a < 3; ++a) p[a] = p[a] - step[a];
    R = matmul_transposed(R, t[j + 1].R);
    s.z[j] = {R[0][2], R[1][2], R[2][2]};
    s.p[j] = p;
  }
  s.z0 = s.z[0];
  return s;
}

// --- frame-0 formulation (inertia_matrix_frame1, gravity_vector_frame1) ---
// Origins p_i and rotations R_i (columns x_i, y_i, z_i) of the six link frames in frame 1.
template <class T>
struct Chain {
  std::array<Mat3<T>, 6> R;
  std::array<Vec3<T>, 6> p;
};

template <class T>
Chain<T> chain_in_frame1(const DynamicModel& dm, const Vec6<T>& q) {
  const auto t = joint_transforms(dm, q);
  Chain<T> c{};
  c.R[0] = t[0].R;
  c.p[0] = t[0].p;
  for (int i = 1; i < 6; ++i) {
    // R_i = R_{i-1} R_{i-1,i}, p_i = p_{i-1} + R_{i-1} (origin of frame i in frame i-1).
    const Vec3<T> step = mat_vec(c.R[i - 1], t[i].p);
    for (int a = 0; a < 3; ++a) c.p[i][a] = c.p[i - 1][a] + step[a];
    c.R[i] = matmul(c.R[i - 1], t[i].R);
  }
  return c;
}

template <class T>
Vec3<T> column(const Mat3<T>& R, int j) {
  return {R[0][j], R[1][j], R[2][j]};
}

// Completes A(q) built on and above the diagonal: adds the rotor inertias to the diagonal (when
// the model includes them) and mirrors the upper triangle into the lower one.
template <class T>
void add_rotors_and_mirror(const DynamicModel& dm, Mat6<T>& A) {
  for (int j = 0; j < 6; ++j) {
    if (dm.options.include_rotor_inertia) A[j][j] = A[j][j] + T(dm.rotor_inertia_kg_m2[j]);
    for (int k = 0; k < j; ++k) A[j][k] = A[k][j];
  }
}

// Link i's part of Thesis (1.79), added to A on and above the diagonal (j <= k <= i):
//   A_jk += m v_j.v_k + v_j.(w_k x h) + v_k.(w_j x h) + w_j^T I_O w_k,  v_j = z_j x (p_i - p_j),
// with the axes z_j, origins p_j and first moment h in one frame (any: dot and cross products
// do not depend on it) and the axes again in link i's axes (w_link), where I_O is constant.
template <class T>
void add_link_inertia(const LinkInertialParameters& L, int i, const std::array<Vec3<T>, 6>& z,
                      const std::array<Vec3<T>, 6>& p, const Vec3<T>& h,
                      const std::array<Vec3<T>, 6>& w_link, Mat6<T>& A) {
  std::array<Vec3<T>, 6> v{}, Iw{}, wxh{};
  for (int j = 0; j <= i; ++j) {
    v[j] = cross(z[j], sub(p[i], p[j]));
    for (int a = 0; a < 3; ++a)
      Iw[j][a] = w_link[j][0] * L.inertia_origin_kg_m2(a, 0) +
                 w_link[j][1] * L.inertia_origin_kg_m2(a, 1) +
                 w_link[j][2] * L.inertia_origin_kg_m2(a, 2);
    wxh[j] = cross(z[j], h);
  }
  for (int j = 0; j <= i; ++j)
    for (int k = j; k <= i; ++k) {
      const T a = L.mass_kg * dot(v[j], v[k]) + dot(v[j], wxh[k]) + dot(v[k], wxh[j]) +
                  dot(w_link[j], Iw[k]);
      A[j][k] = A[j][k] + a;
    }
}

}  // namespace detail

// A(q) [kg m^2]. q[0] (joint 1) is not used.
template <class T>
Mat6<T> inertia_matrix(const DynamicModel& dm, const Vec6<T>& q) {
  using namespace detail;
  const auto t = joint_transforms(dm, q);
  Mat6<T> A;
  for (auto& row : A) row.fill(T(0.0));
  for (int i = 0; i < 6; ++i) {
    const LinkInertialParameters& L = dm.links[i];
    const SeenFrom<T> f = seen_from(t, i);  // everything in frame i
    const Vec3<T> h = {T(L.first_moment_kg_m[0]), T(L.first_moment_kg_m[1]),
                       T(L.first_moment_kg_m[2])};
    add_link_inertia(L, i, f.z, f.p, h, f.z, A);
  }
  add_rotors_and_mirror(dm, A);
  return A;
}

// g(q) [N m]: the gravity torque of (1.79), gravity g0 along -z0. q[0] is not used.
template <class T>
Vec6<T> gravity_vector(const DynamicModel& dm, const Vec6<T>& q) {
  using namespace detail;
  const auto t = joint_transforms(dm, q);
  Vec6<T> g;
  for (int j = 0; j < 6; ++j) {
    // s_j = sum_{i >= j} (m_i (p_i - p_j) + R_i h_i) in frame j, links outward from j.
    Mat3<T> R = identity3<T>();            // R_{j,i}
    Vec3<T> p = {T(0.0), T(0.0), T(0.0)};  // O_i in frame j
    Vec3<T> s = {T(0.0), T(0.0), T(0.0)};
    for (int i = j; i < 6; ++i) {
      if (i > j) {
        const Vec3<T> step = mat_vec(R, t[i].p);
        for (int a = 0; a < 3; ++a) p[a] = p[a] + step[a];
        R = matmul(R, t[i].R);
      }
      const LinkInertialParameters& L = dm.links[i];
      const Vec3<T> h = rotate(R, L.first_moment_kg_m);
      for (int a = 0; a < 3; ++a) s[a] = s[a] + (p[a] * L.mass_kg + h[a]);
    }
    const Vec3<T> u = seen_from(t, j).z0;  // the vertical in frame j
    // e_z0 . (z_j x s) with z_j = e_z in frame j: u . (e_z x s) = u_y s_x - u_x s_y.
    g[j] = (u[1] * s[0] - u[0] * s[1]) * dm.gravity_m_s2;
  }
  return g;
}

// The same A(q) and g(q) with every vector in frame 0 (joint 1's frame), the first formulation:
// over intervals it wraps differently from the link-frame one (better for the arm joints' rows,
// worse for the wrist's), so the certified bounds intersect the two enclosures.
// A(q) [kg m^2]. q[0] (joint 1) is not used.
template <class T>
Mat6<T> inertia_matrix_frame1(const DynamicModel& dm, const Vec6<T>& q) {
  using namespace detail;
  const Chain<T> c = chain_in_frame1(dm, q);
  Mat6<T> A;
  for (auto& row : A) row.fill(T(0.0));
  std::array<Vec3<T>, 6> z{};
  for (int j = 0; j < 6; ++j) z[j] = column(c.R[j], 2);
  for (int i = 0; i < 6; ++i) {
    const LinkInertialParameters& L = dm.links[i];
    const Vec3<T> h = rotate(c.R[i], L.first_moment_kg_m);  // R_i h
    std::array<Vec3<T>, 6> w_link{};                        // R_i^T z_j
    for (int j = 0; j <= i; ++j) w_link[j] = mat_t_vec(c.R[i], z[j]);
    add_link_inertia(L, i, z, c.p, h, w_link, A);
  }
  add_rotors_and_mirror(dm, A);
  return A;
}

// g(q) [N m]: the gravity torque of (1.79), gravity g0 along -z0. q[0] is not used.
template <class T>
Vec6<T> gravity_vector_frame1(const DynamicModel& dm, const Vec6<T>& q) {
  using namespace detail;
  const Chain<T> c = chain_in_frame1(dm, q);
  Vec6<T> g;
  // s_j = sum_{i >= j} (m_i (p_i - p_j) + R_i h_i), built from the tip inwards:
  // M = sum_{i>=j} m_i, S = sum_{i>=j} (m_i p_i + R_i h_i); s_j = S - M p_j.
  double M = 0;
  Vec3<T> S = {T(0.0), T(0.0), T(0.0)};
  for (int j = 5; j >= 0; --j) {
    const LinkInertialParameters& L = dm.links[j];
    const Vec3<T> h = rotate(c.R[j], L.first_moment_kg_m);
    M += L.mass_kg;
    for (int a = 0; a < 3; ++a) S[a] = S[a] + (c.p[j][a] * L.mass_kg + h[a]);
    Vec3<T> s;
    for (int a = 0; a < 3; ++a) s[a] = S[a] - c.p[j][a] * M;
    const Vec3<T> z = column(c.R[j], 2);
    // e_z . (z x s) = z_x s_y - z_y s_x
    g[j] = (z[0] * s[1] - z[1] * s[0]) * dm.gravity_m_s2;
  }
  return g;
}

// The inertia matrix and its derivatives dA/dq_k, k = 0..5.
template <class T>
struct InertiaWithGradient {
  Mat6<T> A;
  std::array<Mat6<T>, 6> dA;  // dA[k][i][j] = d A_ij / d q_k
};

template <class T>
InertiaWithGradient<T> inertia_with_gradient(const DynamicModel& dm, const Vec6<T>& q) {
  Vec6<Dual<T>> qd;
  for (int k = 0; k < 6; ++k) qd[k] = Dual<T>(q[k], k);
  const Mat6<Dual<T>> Ad = inertia_matrix(dm, qd);
  InertiaWithGradient<T> out{};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      out.A[i][j] = Ad[i][j].v;
      for (int k = 0; k < 6; ++k) out.dA[k][i][j] = Ad[i][j].d[k];
    }
  return out;
}

// Gamma[k][i][j] = Gamma_ijk, the convention of lib/puma560/dynamics/coriolis.hpp: C_ij = sum_k
// Gamma_ijk qd_k.
template <class T>
std::array<Mat6<T>, 6> christoffel_from_gradient(const std::array<Mat6<T>, 6>& dA) {
  std::array<Mat6<T>, 6> G{};
  for (int k = 0; k < 6; ++k)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) G[k][i][j] = (dA[k][i][j] + dA[j][i][k] - dA[i][j][k]) * 0.5;
  return G;
}

}  // namespace puma::lyapunov
