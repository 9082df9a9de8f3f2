// Per-call time of our kinematics against Orocos KDL on the same 1024 seeded joint states
// inside the joint limits, cycled through so that no benchmark sees one input only:
//   fk/*        X_0E: our closed form (1.11)-(1.13) vs ChainFkSolverPos_recursive
//   jacobian/*  J_0E (tool point, base frame) vs ChainJntToJacSolver
//   ik/*        all eight solutions with their FK residuals vs ChainIkSolverPos_LMA (one
//               solution, seeded from the true q perturbed by up to 0.1 rad per joint)
// KDL runs on the fastest faithful chain (make_fast_chain: one segment per joint). The
// *_dh and *_oracle_chain rows are for information only. tools/bench/run prints the ratios.
#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/kinematics/inverse_kinematics.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "support/kdl_chain.hpp"
#include "support/random_states.hpp"
#include "timed_loop.hpp"

namespace {

using namespace puma_bench;  // kStates, kSeed, kToolLength_m, the timed loops

constexpr double kLmaSeedPerturbation_rad = 0.1;
constexpr double kLmaEps = 1e-10;
constexpr int kLmaMaxIterations = 500;

// Everything the benchmarks share, built once, outside every timed loop.
struct Inputs {
  puma::KinematicParameters p;
  KDL::Chain fast_chain, oracle_chain;  // KDL solvers keep references: these must outlive them
  std::vector<puma::JointVector> q;
  std::vector<KDL::JntArray> q_kdl;
  std::vector<puma::Pose> X_0E;  // FK of q: the IK targets
  std::vector<KDL::Frame> X_0E_kdl;
  std::vector<KDL::JntArray> q_lma_init;  // q perturbed: the LMA seeds

  Inputs() {
    const puma::Model& model = puma::default_model();
    p = puma::kinematic_parameters(model, kToolLength_m);
    fast_chain = puma::testing::make_fast_chain(model, kToolLength_m);
    oracle_chain = puma::testing::make_oracle_chain(model, kToolLength_m);
    q = puma::testing::random_configurations(model, kStates, kSeed);
    const auto dq = puma::testing::random_vectors(kStates, kLmaSeedPerturbation_rad, kSeed + 1);
    for (int i = 0; i < kStates; ++i) {
      q_kdl.push_back(puma::testing::to_kdl(q[i]));
      X_0E.push_back(puma::forward_kinematics(p, q[i]));
      X_0E_kdl.push_back(puma::testing::to_kdl(X_0E.back()));
      q_lma_init.push_back(puma::testing::to_kdl(q[i] + dq[i]));
    }
  }
};

const Inputs& inputs() {
  static const Inputs in;
  return in;
}

void fk_ours(benchmark::State& state) {
  const Inputs& in = inputs();
  time_cycled(state, [&](int i) { return puma::forward_kinematics(in.p, in.q[i]); });
}

void fk_ours_dh(benchmark::State& state) {
  const Inputs& in = inputs();
  time_cycled(state, [&](int i) { return puma::forward_kinematics_dh(in.p, in.q[i]); });
}

void fk_kdl_on(benchmark::State& state, const KDL::Chain& chain) {
  const Inputs& in = inputs();
  KDL::ChainFkSolverPos_recursive solver(chain);
  KDL::Frame X;
  time_cycled_kdl(state, &X, [&](int i) { return solver.JntToCart(in.q_kdl[i], X); });
}
void fk_kdl(benchmark::State& state) { fk_kdl_on(state, inputs().fast_chain); }
void fk_kdl_oracle_chain(benchmark::State& state) { fk_kdl_on(state, inputs().oracle_chain); }

void jacobian_ours(benchmark::State& state) {
  const Inputs& in = inputs();
  time_cycled(state, [&](int i) {
    return puma::geometric_jacobian(in.p, in.q[i], puma::JacobianPoint::tool,
                                    puma::JacobianFrame::base);
  });
}

void jacobian_kdl(benchmark::State& state) {
  const Inputs& in = inputs();
  KDL::ChainJntToJacSolver solver(in.fast_chain);
  KDL::Jacobian J(puma::kDof);
  time_cycled_kdl(state, J.data.data(), [&](int i) { return solver.JntToJac(in.q_kdl[i], J); });
}

void ik_ours_all_eight(benchmark::State& state) {
  const Inputs& in = inputs();
  time_cycled(state, [&](int i) { return puma::inverse_kinematics(in.p, in.X_0E[i]); });
  // Untimed: what the timed calls returned, over every state once.
  double solutions = 0, worst_residual = 0;
  for (const puma::Pose& X : in.X_0E) {
    const puma::IkResult r = puma::inverse_kinematics(in.p, X);
    solutions += r.count;
    for (int k = 0; k < r.count; ++k)
      worst_residual = std::max(worst_residual, r.solutions[k].residual());
  }
  state.counters["solutions"] = solutions / kStates;
  state.counters["max_residual"] = worst_residual;
}

void ik_kdl_lma(benchmark::State& state) {
  const Inputs& in = inputs();
  const Eigen::Matrix<double, 6, 1> unit_weights = Eigen::Matrix<double, 6, 1>::Ones();
  KDL::ChainIkSolverPos_LMA solver(in.fast_chain, unit_weights, kLmaEps, kLmaMaxIterations);
  KDL::JntArray q_out(puma::kDof);
  time_cycled_kdl(state, q_out.data.data(),
                  [&](int i) { return solver.CartToJnt(in.q_lma_init[i], in.X_0E_kdl[i], q_out); });
  double converged = 0, iterations = 0, worst_residual = 0;
  for (int k = 0; k < kStates; ++k) {
    const int rc = solver.CartToJnt(in.q_lma_init[k], in.X_0E_kdl[k], q_out);
    if (rc == KDL::SolverI::E_NOERROR) ++converged;
    iterations += solver.lastNrOfIter;
    worst_residual = std::max({worst_residual, solver.lastTransDiff, solver.lastRotDiff});
  }
  state.counters["converged"] = converged / kStates;
  state.counters["iterations"] = iterations / kStates;
  state.counters["max_residual"] = worst_residual;
}

}  // namespace

BENCHMARK(fk_ours)->Name("fk/ours");
BENCHMARK(fk_kdl)->Name("fk/kdl");
BENCHMARK(fk_ours_dh)->Name("fk/ours_dh");
BENCHMARK(fk_kdl_oracle_chain)->Name("fk/kdl_oracle_chain");
BENCHMARK(jacobian_ours)->Name("jacobian/ours");
BENCHMARK(jacobian_kdl)->Name("jacobian/kdl");
BENCHMARK(ik_ours_all_eight)->Name("ik/ours");
BENCHMARK(ik_kdl_lma)->Name("ik/kdl");

namespace puma_bench {
void register_control_benchmarks();  // bench_control.cpp: one row per control law
}

// BENCHMARK_MAIN, with the control laws registered first (they are built from the scenario
// files, which must not happen during static initialisation).
int main(int argc, char** argv) {
  puma_bench::register_control_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
