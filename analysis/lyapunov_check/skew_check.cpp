#include "skew_check.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "parallel.hpp"
#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "splitmix.hpp"
#include "templated_dynamics.hpp"

namespace puma::lyapunov {

namespace {

double rel(double diff, double scale) { return diff / std::max(scale, 1e-300); }

}  // namespace

SkewCheckResult skew_check(const DynamicModel& dm, const JointVector& lower,
                           const JointVector& upper, double max_rate, long samples,
                           std::uint64_t seed, int threads, const CoriolisFunction& coriolis) {
  const CoriolisFunction C_of = coriolis ? coriolis : CoriolisFunction(&coriolis_matrix);
  struct Partial {
    SkewCheckResult r;
  };
  const int chunks = 64;
  std::vector<SkewCheckResult> parts(chunks);
  auto work = [&](int c) {
    SkewCheckResult& p = parts[static_cast<std::size_t>(c)];
    for (long i = c; i < samples; i += chunks) {
      SplitMix64 s = stream_generator(seed, 1, static_cast<std::uint64_t>(i));
      JointVector q, qd, x;
      for (int k = 0; k < 6; ++k) q[k] = lower[k] + (upper[k] - lower[k]) * s.uniform();
      for (int k = 0; k < 6; ++k) qd[k] = max_rate * (2 * s.uniform() - 1);
      for (int k = 0; k < 6; ++k) x[k] = 2 * s.uniform() - 1;
      Vec6<double> qa;
      for (int k = 0; k < 6; ++k) qa[k] = q[k];
      const InertiaWithGradient<double> ag = inertia_with_gradient(dm, qa);
      Matrix6 Adot = Matrix6::Zero(), A_t;
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) {
          A_t(a, b) = ag.A[a][b];
          for (int k = 0; k < 6; ++k) Adot(a, b) += ag.dA[k][a][b] * qd[k];
        }
      const Matrix6 C = C_of(dm, q, qd);
      const Matrix6 N = Adot - 2 * C;
      const double adot_norm = Adot.jacobiSvd().singularValues()(0);
      const double quad = rel(std::abs(x.dot(N * x)), x.squaredNorm() * adot_norm);
      if (quad > p.worst_relative) {
        p.worst_relative = quad;
        p.worst_q_rad = q;
        p.worst_qd_rad_s = qd;
      }
      if (quad > p.tolerance) ++p.violations;
      p.worst_symmetric_part_relative =
          std::max(p.worst_symmetric_part_relative, rel((N + N.transpose()).norm(), 2 * adot_norm));
      // The templated dynamics against the library.
      const Matrix6 A = joint_space_inertia(dm, q);
      p.templated_vs_lib_A = std::max(
          p.templated_vs_lib_A, rel((A_t - A).cwiseAbs().maxCoeff(), A.cwiseAbs().maxCoeff()));
      const Vec6<double> gt = gravity_vector(dm, qa);
      const JointVector g = gravity_torque(dm, q);
      double gd = 0;
      for (int k = 0; k < 6; ++k) gd = std::max(gd, std::abs(gt[k] - g[k]));
      p.templated_vs_lib_g = std::max(p.templated_vs_lib_g, rel(gd, g.cwiseAbs().maxCoeff()));
      if (i % 16 == 0) {  // the Christoffel symbols (six C evaluations) on a subsample
        const auto Gt = christoffel_from_gradient(ag.dA);
        const auto Gl = christoffel_symbols(dm, q);
        double d = 0, sc = 0;
        for (int k = 0; k < 6; ++k)
          for (int a = 0; a < 6; ++a)
            for (int b = 0; b < 6; ++b) {
              d = std::max(d, std::abs(Gt[k][a][b] - Gl[k](a, b)));
              sc = std::max(sc, std::abs(Gl[k](a, b)));
            }
        p.templated_vs_lib_christoffel = std::max(p.templated_vs_lib_christoffel, rel(d, sc));
        const Matrix6 Adot_lib = inertia_time_derivative(dm, q, qd);
        p.lib_adot_vs_templated =
            std::max(p.lib_adot_vs_templated,
                     rel((Adot_lib - Adot).cwiseAbs().maxCoeff(), Adot.cwiseAbs().maxCoeff()));
        JointVector q2 = q;
        q2[0] = lower[0] + (upper[0] - lower[0]) * s.uniform();
        q2[5] = lower[5] + (upper[5] - lower[5]) * s.uniform();
        p.max_dependence_on_q1_q6 = std::max(
            p.max_dependence_on_q1_q6,
            rel((joint_space_inertia(dm, q2) - A).cwiseAbs().maxCoeff(), A.cwiseAbs().maxCoeff()));
      }
    }
  };
  // The shared loop: an exception in a chunk is rethrown here, not std::terminate.
  puma::analysis::parallel_for(chunks, threads, [&](std::size_t c) { work(static_cast<int>(c)); });
  SkewCheckResult out;
  out.samples = samples;
  for (const SkewCheckResult& p : parts) {  // merged in chunk order: thread-independent
    out.violations += p.violations;
    if (p.worst_relative > out.worst_relative) {
      out.worst_relative = p.worst_relative;
      out.worst_q_rad = p.worst_q_rad;
      out.worst_qd_rad_s = p.worst_qd_rad_s;
    }
    out.worst_symmetric_part_relative =
        std::max(out.worst_symmetric_part_relative, p.worst_symmetric_part_relative);
    out.templated_vs_lib_A = std::max(out.templated_vs_lib_A, p.templated_vs_lib_A);
    out.templated_vs_lib_g = std::max(out.templated_vs_lib_g, p.templated_vs_lib_g);
    out.templated_vs_lib_christoffel =
        std::max(out.templated_vs_lib_christoffel, p.templated_vs_lib_christoffel);
    out.lib_adot_vs_templated = std::max(out.lib_adot_vs_templated, p.lib_adot_vs_templated);
    out.max_dependence_on_q1_q6 = std::max(out.max_dependence_on_q1_q6, p.max_dependence_on_q1_q6);
  }
  return out;
}

}  // namespace puma::lyapunov
