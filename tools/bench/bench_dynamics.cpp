// Per-call time of our dynamics against Orocos KDL on the same 1024 seeded states (joint
// positions inside the limits, rates within +-2 rad/s, accelerations within +-10 rad/s^2,
// torques inside the torque limits), cycled through so that no benchmark sees one input:
//   rne/*              inverse_dynamics (RNEA) vs ChainIdSolver_RNE::CartToJnt
//   mass/*             joint_space_inertia (CRBA) vs ChainDynParam::JntToMass
//   coriolis_matrix/ours  the full Christoffel matrix C(q, qd) (coriolis_matrix), against
//   coriolis/kdl       ChainDynParam::JntToCoriolis, which only gives the vector C qd
//   coriolis_vector/ours  C qd (coriolis_centrifugal_torque), against coriolis/kdl too
//   fd/*               forward_dynamics vs ChainFdSolver_RNE::CartToJnt (target absolute)
// Both sides compute the same thing: our model with the rotor inertia Jm G^2 and without
// friction (KDL has none); KDL's fast chain (one segment per joint) with Jm G^2 as its joint
// inertia, which JntToMass, ChainIdSolver_RNE and ChainFdSolver_RNE add (pinned in
// tests/golden/test_kdl_dynamics.cpp). fd/ours_with_friction is for information.
// BENCHMARK_MAIN is in bench_kinematics.cpp; tools/bench/run prints the ratios.
#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/dynamics/forward_dynamics.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "support/kdl_chain.hpp"
#include "support/random_states.hpp"
#include "timed_loop.hpp"

namespace {

using namespace puma_bench;  // kStates, kSeed, kToolLength_m, the timed loops

constexpr double kRateLimit_rad_s = 2.0;
constexpr double kAccelerationLimit_rad_s2 = 10.0;

// Everything the benchmarks share, built once, outside every timed loop.
struct Inputs {
  puma::DynamicModel dm, dm_with_friction;
  KDL::Chain chain;  // KDL solvers keep references: this must outlive them
  KDL::Vector gravity;
  KDL::Wrenches no_wrenches;
  std::vector<puma::JointVector> q, qd, qdd, tau;
  std::vector<KDL::JntArray> q_kdl, qd_kdl, qdd_kdl, tau_kdl;

  Inputs() {
    const puma::Model& model = puma::default_model();
    dm_with_friction = puma::dynamic_model(model);
    dm_with_friction.kinematics = puma::kinematic_parameters(model, kToolLength_m);
    dm = dm_with_friction;
    dm.options.include_friction = false;
    chain = puma::testing::make_fast_chain(model, kToolLength_m,
                                           puma::testing::RotorInertia::in_joints);
    gravity = KDL::Vector(0, 0, -model.gravity_m_s2);
    no_wrenches.assign(chain.getNrOfSegments(), KDL::Wrench::Zero());
    q = puma::testing::random_configurations(model, kStates, kSeed);
    qd = puma::testing::random_vectors(kStates, kRateLimit_rad_s, kSeed + 1);
    qdd = puma::testing::random_vectors(kStates, kAccelerationLimit_rad_s2, kSeed + 2);
    tau = puma::testing::random_vectors(kStates, 1.0, kSeed + 3);
    for (int i = 0; i < kStates; ++i) {
      tau[i] = tau[i].cwiseProduct(model.torque_limits_N_m());
      q_kdl.push_back(puma::testing::to_kdl(q[i]));
      qd_kdl.push_back(puma::testing::to_kdl(qd[i]));
      qdd_kdl.push_back(puma::testing::to_kdl(qdd[i]));
      tau_kdl.push_back(puma::testing::to_kdl(tau[i]));
    }
  }
};

const Inputs& inputs() {
  static const Inputs in;
  return in;
}

void rne_ours(benchmark::State& state) {
  const Inputs& in = inputs();
  time_cycled(state,
              [&](int i) { return puma::inverse_dynamics(in.dm, in.q[i], in.qd[i], in.qdd[i]); });
}

// KDL's two Newton-Euler solvers map (q, q_dot, x) to y: ChainIdSolver_RNE x = q_dd to
// y = tau, ChainFdSolver_RNE x = tau to y = q_dd.
template <class Solver>
void newton_euler_kdl(benchmark::State& state, const std::vector<KDL::JntArray>& x) {
  const Inputs& in = inputs();
  Solver solver(in.chain, in.gravity);
  KDL::JntArray y(puma::kDof);
  time_cycled_kdl(state, y.data.data(), [&](int i) {
    return solver.CartToJnt(in.q_kdl[i], in.qd_kdl[i], x[i], in.no_wrenches, y);
  });
}
void rne_kdl(benchmark::State& state) {
  newton_euler_kdl<KDL::ChainIdSolver_RNE>(state, inputs().qdd_kdl);
}

void mass_ours(benchmark::State& state) {
  const Inputs& in = inputs();
  time_cycled(state, [&](int i) { return puma::joint_space_inertia(in.dm, in.q[i]); });
}

void mass_kdl(benchmark::State& state) {
  const Inputs& in = inputs();
  KDL::ChainDynParam dyn(in.chain, in.gravity);
  KDL::JntSpaceInertiaMatrix A(puma::kDof);
  time_cycled_kdl(state, A.data.data(), [&](int i) { return dyn.JntToMass(in.q_kdl[i], A); });
}

void coriolis_matrix_ours(benchmark::State& state) {
  const Inputs& in = inputs();
  time_cycled(state, [&](int i) { return puma::coriolis_matrix(in.dm, in.q[i], in.qd[i]); });
}

void coriolis_vector_ours(benchmark::State& state) {
  const Inputs& in = inputs();
  time_cycled(state,
              [&](int i) { return puma::coriolis_centrifugal_torque(in.dm, in.q[i], in.qd[i]); });
}

void coriolis_kdl(benchmark::State& state) {
  const Inputs& in = inputs();
  KDL::ChainDynParam dyn(in.chain, in.gravity);
  KDL::JntArray c(puma::kDof);
  time_cycled_kdl(state, c.data.data(),
                  [&](int i) { return dyn.JntToCoriolis(in.q_kdl[i], in.qd_kdl[i], c); });
}

void fd_ours_on(benchmark::State& state, const puma::DynamicModel& dm) {
  const Inputs& in = inputs();
  time_cycled(state,
              [&](int i) { return puma::forward_dynamics(dm, in.q[i], in.qd[i], in.tau[i]); });
}
void fd_ours(benchmark::State& state) { fd_ours_on(state, inputs().dm); }
void fd_ours_with_friction(benchmark::State& state) {
  fd_ours_on(state, inputs().dm_with_friction);
}

void fd_kdl(benchmark::State& state) {
  newton_euler_kdl<KDL::ChainFdSolver_RNE>(state, inputs().tau_kdl);
}

}  // namespace

BENCHMARK(rne_ours)->Name("rne/ours");
BENCHMARK(rne_kdl)->Name("rne/kdl");
BENCHMARK(mass_ours)->Name("mass/ours");
BENCHMARK(mass_kdl)->Name("mass/kdl");
BENCHMARK(coriolis_matrix_ours)->Name("coriolis_matrix/ours");
BENCHMARK(coriolis_vector_ours)->Name("coriolis_vector/ours");
BENCHMARK(coriolis_kdl)->Name("coriolis/kdl");
BENCHMARK(fd_ours)->Name("fd/ours");
BENCHMARK(fd_kdl)->Name("fd/kdl");
BENCHMARK(fd_ours_with_friction)->Name("fd/ours_with_friction");
