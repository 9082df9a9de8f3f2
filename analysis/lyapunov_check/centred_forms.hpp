// Centred (mean-value) forms of A(q), g(q) and the Christoffel matrices over a box of joint
// angles: for f smooth and q in the box with centre c,
//   f(q) = f(c) + sum_k df/dq_k(xi) (q_k - c_k)   (mean value theorem, entry by entry, xi in the
//   box)
//        in  f(c) + sum_k [df/dq_k](box) [q_k - c_k],
// with f(c) evaluated in interval arithmetic at the point c (a few ulps wide) and [df/dq_k](box)
// the interval extension of the exact derivative (forward differentiation, dual.hpp, evaluated
// over the box). The overestimation of the natural interval extension [f](box) is first order
// in the box width; that of the centred form is second order, which is what makes a tight
// certificate affordable. The callers keep each derivative term separate (k by k) so that a
// change of basis (V^T dA_k V) can exploit the sign structure before multiplying by [q_k - c_k].
//
// Christoffel matrices Gamma_k(i, j) = Gamma_ijk (templated_dynamics.hpp) need dGamma/dq_l, i.e.
// second derivatives of A: nested duals Dual<Dual<Interval>>.
//
// A and g are evaluated by both formulations of templated_dynamics.hpp (link frames and frame 0)
// and the two enclosures intersected, value and every derivative.
//
// Only the joints that enter (q2..q5, and q6 when link 6 is not axially symmetric) are
// differentiation variables: N = 4 or 5 "slots"; the derivatives along q1 (never enters, frame-1
// formulation) and a fixed q6 (A, g independent of it, certified_bounds.hpp) are exactly zero.
#pragma once

#include <array>

#include "dual.hpp"
#include "interval.hpp"
#include "templated_dynamics.hpp"

namespace puma::lyapunov {

// The slot of joint k (0-based) among the N differentiation variables, or -1.
template <int N>
constexpr int slot_of(int joint) {
  return (joint >= 1 && joint <= N) ? joint - 1 : -1;
}

template <class T, int N>
Dual<T, N> seeded(const T& value, int joint) {
  const int s = slot_of<N>(joint);
  if (s >= 0) return Dual<T, N>(value, s);
  Dual<T, N> c;
  c.v = value;
  return c;
}

// The six joint values, each seeded with its own slot (see seeded).
template <class T, int N>
Vec6<Dual<T, N>> seeded_joints(const Vec6<T>& q) {
  Vec6<Dual<T, N>> r;
  for (int k = 0; k < 6; ++k) r[k] = seeded<T, N>(q[k], k);
  return r;
}

struct MatrixCentredForm {
  Mat6<Interval> centre;            // f(c), enclosed
  std::array<Mat6<Interval>, 6> d;  // [df/dq_k](box), k = 0..5 (zero for inactive joints)
  Mat6<Interval> natural;           // [f](box), the natural extension
};
struct VectorCentredForm {
  Vec6<Interval> centre;
  std::array<Vec6<Interval>, 6> d;  // d[k][i] = [dg_i/dq_k](box)
  Vec6<Interval> natural;
};

namespace detail {
// Intersection of two enclosures of the same quantity (a where rounding made them disjoint).
inline Interval meet(const Interval& a, const Interval& b) {
  return boost::numeric::overlap(a, b) ? boost::numeric::intersect(a, b) : a;
}
template <class T, int N>
Dual<T, N> meet(const Dual<T, N>& a, const Dual<T, N>& b) {
  Dual<T, N> r;
  r.v = meet(a.v, b.v);
  for (int k = 0; k < N; ++k) r.d[k] = meet(a.d[k], b.d[k]);
  return r;
}
// A over intervals by both formulations (link frames, frame 0), intersected.
template <class S>
Mat6<S> inertia_both_frames(const DynamicModel& dm, const Vec6<S>& q) {
  const Mat6<S> a = inertia_matrix(dm, q), b = inertia_matrix_frame1(dm, q);
  Mat6<S> r;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) r[i][j] = meet(a[i][j], b[i][j]);
  return r;
}
template <class S>
Vec6<S> gravity_both_frames(const DynamicModel& dm, const Vec6<S>& q) {
  const Vec6<S> a = gravity_vector(dm, q), b = gravity_vector_frame1(dm, q);
  Vec6<S> r;
  for (int i = 0; i < 6; ++i) r[i] = meet(a[i], b[i]);
  return r;
}
// Entry by entry: f applied to each leaf of nested std::arrays (Vec6, Mat6).
template <class Leaf, class F>
auto entrywise(const Leaf& x, const F& f) {
  return f(x);
}
template <class X, std::size_t M, class F>
auto entrywise(const std::array<X, M>& a, const F& f) {
  std::array<decltype(entrywise(a[0], f)), M> r;
  for (std::size_t i = 0; i < M; ++i) r[i] = entrywise(a[i], f);
  return r;
}

// d x / d q_joint of a seeded dual: its slot's entry, exactly zero for a joint that is no
// differentiation variable.
template <class T, int N>
T derivative_along(const Dual<T, N>& x, int joint) {
  const int s = slot_of<N>(joint);
  return s >= 0 ? x.d[s] : T(0.0);
}

// The centred form of f = both_frames(q) (inertia_both_frames or gravity_both_frames): f at
// the centre, and the value and the six derivative parts of f over the seeded box.
template <int N, class Form, class BothFrames>
Form centred_form(const Vec6<Interval>& box, const Vec6<Interval>& centre,
                  const BothFrames& both_frames) {
  const auto over_box = both_frames(seeded_joints<Interval, N>(box));
  Form f;
  f.centre = both_frames(centre);
  f.natural = entrywise(over_box, [](const Dual<Interval, N>& x) { return x.v; });
  for (int k = 0; k < 6; ++k)
    f.d[k] =
        entrywise(over_box, [k](const Dual<Interval, N>& x) { return derivative_along(x, k); });
  return f;
}
}  // namespace detail

template <int N>
MatrixCentredForm inertia_centred_form(const DynamicModel& dm, const Vec6<Interval>& box,
                                       const Vec6<Interval>& centre) {
  return detail::centred_form<N, MatrixCentredForm>(
      box, centre, [&dm](const auto& q) { return detail::inertia_both_frames(dm, q); });
}

template <int N>
VectorCentredForm gravity_centred_form(const DynamicModel& dm, const Vec6<Interval>& box,
                                       const Vec6<Interval>& centre) {
  return detail::centred_form<N, VectorCentredForm>(
      box, centre, [&dm](const auto& q) { return detail::gravity_both_frames(dm, q); });
}

// The six Christoffel matrices: out[k].centre = Gamma_k(c), out[k].d[l] = [dGamma_k/dq_l](box),
// out[k].natural = [Gamma_k](box). Gamma_ijk = 1/2 (dA_ij/dq_k + dA_ik/dq_j - dA_jk/dq_i).
template <int N>
std::array<MatrixCentredForm, 6> christoffel_centred_form(const DynamicModel& dm,
                                                          const Vec6<Interval>& box,
                                                          const Vec6<Interval>& centre) {
  using D1 = Dual<Interval, N>;
  using D2 = Dual<D1, N>;
  // First derivatives at the centre.
  const Vec6<D1> qc = seeded_joints<Interval, N>(centre);
  const Mat6<D1> Ac = detail::inertia_both_frames(dm, qc);
  // First and second derivatives over the box: inner dual = d/dq (value part), outer = d/dq again.
  const Vec6<D2> qb = seeded_joints<D1, N>(seeded_joints<Interval, N>(box));
  const Mat6<D2> Ab = detail::inertia_both_frames(dm, qb);
  // dA[k] at the centre, dA[k] over the box, ddA[k][l] over the box (zero for inactive joints).
  std::array<Mat6<Interval>, 6> dAc, dAb;
  std::array<std::array<Mat6<Interval>, 6>, 6> ddAb;
  for (int k = 0; k < 6; ++k) {
    dAc[k] = detail::entrywise(Ac, [k](const D1& x) { return detail::derivative_along(x, k); });
    dAb[k] = detail::entrywise(Ab, [k](const D2& x) { return detail::derivative_along(x.v, k); });
    for (int l = 0; l < 6; ++l)
      ddAb[k][l] = detail::entrywise(Ab, [k, l](const D2& x) {
        return detail::derivative_along(detail::derivative_along(x, l), k);
      });
  }
  std::array<MatrixCentredForm, 6> out;
  const auto Gc = christoffel_from_gradient(dAc);
  const auto Gb = christoffel_from_gradient(dAb);
  for (int k = 0; k < 6; ++k) {
    out[k].centre = Gc[k];
    out[k].natural = Gb[k];
    for (int l = 0; l < 6; ++l) {
      // d Gamma_ijk / dq_l = 1/2 (d2A_ij/dq_k dq_l + d2A_ik/dq_j dq_l - d2A_jk/dq_i dq_l)
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          out[k].d[l][i][j] = (ddAb[k][l][i][j] + ddAb[j][l][i][k] - ddAb[i][l][j][k]) * 0.5;
    }
  }
  return out;
}

}  // namespace puma::lyapunov
