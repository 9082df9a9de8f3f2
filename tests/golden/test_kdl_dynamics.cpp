// Our dynamics (lib/puma560/dynamics) against Orocos KDL on both KDL chains of
// tests/support/kdl_chain.hpp (the literal 13-segment one and the fast 6-segment one), with
// l6 = 0 and 0.1 m, at the named poses and 1024 seeded states:
//   A(q) (CRBA)                    vs ChainDynParam::JntToMass + diag(Jm G^2)
//   g(q)                           vs ChainDynParam::JntToGravity
//   C(q, qd) qd (both our forms)   vs ChainDynParam::JntToCoriolis
//   C(q, qd) (Christoffel matrix)  vs the Christoffel symbols of KDL's mass matrix
//   RNEA, with and without a tool wrench  vs ChainIdSolver_RNE + Jm G^2 qdd
//   forward dynamics               vs ChainFdSolver_RNE (rotor inertia as KDL joint inertia)
//                                  and vs KDL's mass matrix and RNE solved here
// Jm G^2 comes from the model data's motor entries (tests/support), never from our dynamic
// model; our friction is off (KDL has none). Gravity (0, 0, -9.81) m/s^2.
// Agreement: entry by entry |ours - KDL| <= 1e-9 max(1, |KDL|).
#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/rigidbodyinertia.hpp>

#include "golden/oracle_states.hpp"
#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/dynamics/forward_dynamics.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "support/kdl_chain.hpp"

namespace {

using puma::JointVector;
using puma::Matrix6;
using puma::ToolWrench;
using puma::testing::kToolLengths_m;
using puma::testing::RotorInertia;
using puma::testing::WorstCase;

// Entry by entry, |ours - KDL| <= kRelativeTolerance * max(1, |KDL|) (SI units). Both sides
// are exact recursions in double; what is observed is ~1e-14 (see the printed worst cases).
constexpr double kRelativeTolerance = 1e-9;

constexpr double kRateLimit_rad_s = 2.0;
constexpr double kAccelerationLimit_rad_s2 = 10.0;
constexpr double kForceLimit_N = 50.0;
constexpr double kMomentLimit_N_m = 5.0;

// ---------------------------------------------------------------------------------------
// States: joint positions, rates, accelerations, torques and a tool wrench.

struct DynamicState {
  std::string name;
  JointVector q_rad, qd_rad_s, qdd_rad_s2, tau_N_m;
  ToolWrench F_e_0E;  // the tool ON the environment, at the tool point, frame 0
};

std::string describe(const DynamicState& s) {
  std::ostringstream os;
  os.precision(17);
  os << s.name << ": q = (" << s.q_rad.transpose() << "), qd = (" << s.qd_rad_s.transpose()
     << "), qdd = (" << s.qdd_rad_s2.transpose() << "), tau = (" << s.tau_N_m.transpose()
     << "), F_e = (" << s.F_e_0E.transpose() << ")";
  return os.str();
}

// The named poses at rest and in motion, then kRandomStateCount seeded states inside the
// joint limits; rates, accelerations, torques (inside the torque limits) and wrenches
// seeded and uniform.
std::vector<DynamicState> all_states() {
  const puma::Model& model = puma::default_model();
  std::vector<puma::testing::NamedState> poses = puma::testing::named_poses();
  const std::size_t named = poses.size();
  for (const auto& s : puma::testing::named_poses())
    poses.push_back({s.name + " (moving)", s.q_rad});
  for (auto& s : puma::testing::random_states(model)) poses.push_back(s);
  const int n = static_cast<int>(poses.size());
  const auto qd = puma::testing::random_vectors(n, kRateLimit_rad_s, 21);
  const auto qdd = puma::testing::random_vectors(n, kAccelerationLimit_rad_s2, 22);
  const auto tau = puma::testing::random_vectors(n, 1.0, 23);
  const auto force = puma::testing::random_vectors(n, kForceLimit_N, 24);
  const auto moment = puma::testing::random_vectors(n, kMomentLimit_N_m, 25);
  std::vector<DynamicState> out;
  for (int i = 0; i < n; ++i) {
    DynamicState s;
    s.name = poses[i].name;
    s.q_rad = poses[i].q_rad;
    const bool at_rest = static_cast<std::size_t>(i) < named;
    s.qd_rad_s = at_rest ? JointVector::Zero() : qd[i];
    s.qdd_rad_s2 = at_rest ? JointVector::Zero() : qdd[i];
    s.tau_N_m = tau[i].cwiseProduct(model.torque_limits_N_m());
    s.F_e_0E << force[i].head<3>(), moment[i].head<3>();
    out.push_back(s);
  }
  return out;
}

const std::vector<DynamicState>& states() {
  static const std::vector<DynamicState> s = all_states();
  return s;
}

// ---------------------------------------------------------------------------------------
// Both sides.

enum class ChainKind { oracle, fast };
constexpr ChainKind kChains[] = {ChainKind::oracle, ChainKind::fast};
const char* name(ChainKind k) { return k == ChainKind::oracle ? "oracle chain" : "fast chain"; }

void check(int kdl_status, const char* what) {
  if (kdl_status < 0)
    throw std::runtime_error(std::string("KDL ") + what + " failed with status " +
                             std::to_string(kdl_status));
}

// One KDL chain and its solvers. The solvers keep a reference to the chain: not copyable.
class Kdl {
 public:
  Kdl(const puma::Model& model, double l6, ChainKind kind, RotorInertia rotor)
      : chain_(kind == ChainKind::oracle ? puma::testing::make_oracle_chain(model, l6, rotor)
                                         : puma::testing::make_fast_chain(model, l6, rotor)),
        gravity_(0, 0, -model.gravity_m_s2),
        dyn_(chain_, gravity_),
        rne_(chain_, gravity_),
        fd_(chain_, gravity_),
        fk_(chain_),
        jac_(chain_),
        f_ext_(chain_.getNrOfSegments(), KDL::Wrench::Zero()) {}
  Kdl(const Kdl&) = delete;
  Kdl& operator=(const Kdl&) = delete;

  Matrix6 mass(const JointVector& q) {
    KDL::JntSpaceInertiaMatrix M(puma::kDof);
    check(dyn_.JntToMass(puma::testing::to_kdl(q), M), "JntToMass");
    return M.data;
  }
  JointVector gravity(const JointVector& q) {
    KDL::JntArray g(puma::kDof);
    check(dyn_.JntToGravity(puma::testing::to_kdl(q), g), "JntToGravity");
    return g.data;
  }
  JointVector coriolis(const JointVector& q, const JointVector& qd) {
    KDL::JntArray c(puma::kDof);
    check(dyn_.JntToCoriolis(puma::testing::to_kdl(q), puma::testing::to_kdl(qd), c),
          "JntToCoriolis");
    return c.data;
  }
  JointVector rne(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                  const ToolWrench& F_e_0E = ToolWrench::Zero()) {
    return newton_euler(rne_, q, qd, qdd, F_e_0E, "ChainIdSolver_RNE");
  }
  JointVector fd(const JointVector& q, const JointVector& qd, const JointVector& tau,
                 const ToolWrench& F_e_0E = ToolWrench::Zero()) {
    return newton_euler(fd_, q, qd, tau, F_e_0E, "ChainFdSolver_RNE");
  }
  // J_0E: tool point, frame 0, rows (v, w).
  Matrix6 jacobian(const JointVector& q) {
    KDL::Jacobian J(puma::kDof);
    check(jac_.JntToJac(puma::testing::to_kdl(q), J), "JntToJac");
    return J.data;
  }

 private:
  // KDL's f_ext: per segment, the wrench the environment applies ON it, in its tip frame,
  // moment about its tip origin. Our F_e is the tool's wrench ON the environment at the
  // tool point in frame 0: the tool segment (tip = frame E) gets -F_e rotated into E.
  const KDL::Wrenches& external_wrenches(const JointVector& q, const ToolWrench& F_e_0E) {
    KDL::Frame X_0E;
    check(fk_.JntToCart(puma::testing::to_kdl(q), X_0E), "JntToCart");
    const KDL::Wrench on_tool_0(KDL::Vector(-F_e_0E[0], -F_e_0E[1], -F_e_0E[2]),
                                KDL::Vector(-F_e_0E[3], -F_e_0E[4], -F_e_0E[5]));
    f_ext_.back() = X_0E.M.Inverse(on_tool_0);
    return f_ext_;
  }

  // Either Newton-Euler solver: (q, q_dot, x, f_ext) -> y, where (x, y) is (q_dd, tau) for
  // the inverse dynamics and (tau, q_dd) for the forward dynamics.
  template <class Solver>
  JointVector newton_euler(Solver& solver, const JointVector& q, const JointVector& qd,
                           const JointVector& x, const ToolWrench& F_e_0E, const char* what) {
    KDL::JntArray y(puma::kDof);
    check(solver.CartToJnt(puma::testing::to_kdl(q), puma::testing::to_kdl(qd),
                           puma::testing::to_kdl(x), external_wrenches(q, F_e_0E), y),
          what);
    return y.data;
  }

  KDL::Chain chain_;
  KDL::Vector gravity_;
  KDL::ChainDynParam dyn_;
  KDL::ChainIdSolver_RNE rne_;
  KDL::ChainFdSolver_RNE fd_;
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainJntToJacSolver jac_;
  KDL::Wrenches f_ext_;
};

// Our model as the oracle sees it: tool length l6, friction off, rotor inertia as asked.
puma::DynamicModel ours(const puma::Model& model, double l6, bool rotor_inertia = true) {
  puma::DynamicModel dm = puma::dynamic_model(model);
  dm.kinematics = puma::kinematic_parameters(model, l6);
  dm.options.include_friction = false;
  dm.options.include_rotor_inertia = rotor_inertia;
  return dm;
}

Matrix6 rotor_diagonal(const puma::Model& model) {
  return puma::testing::reflected_rotor_inertia(model).asDiagonal();
}

// max over entries of |ours - ref| / max(1, |ref|).
template <typename A, typename B>
double max_relative_difference(const Eigen::MatrixBase<A>& ours_value,
                               const Eigen::MatrixBase<B>& reference) {
  return ((ours_value - reference).cwiseAbs().array() / reference.cwiseAbs().array().max(1.0))
      .maxCoeff();
}

// Runs `compare(kdl, dm, state) -> relative deviation` over every state, chain and tool
// length, and expects the worst case inside the tolerance; prints and returns the worst
// case (callers assert on it too, so each test states its claim).
template <typename Compare>
double expect_agreement(const std::string& quantity, Compare compare,
                        RotorInertia rotor = RotorInertia::none, bool rotor_in_ours = true) {
  const puma::Model& model = puma::default_model();
  WorstCase overall;
  for (ChainKind kind : kChains) {
    for (double l6 : kToolLengths_m) {
      const std::string config = std::string(name(kind)) + ", l6 = " + std::to_string(l6) + " m";
      SCOPED_TRACE(config);
      Kdl kdl(model, l6, kind, rotor);
      const puma::DynamicModel dm = ours(model, l6, rotor_in_ours);
      WorstCase worst;
      for (const DynamicState& s : states())
        worst.update(compare(kdl, dm, s), config + ", " + describe(s));
      EXPECT_LE(worst.error, kRelativeTolerance) << quantity << ", worst at " << worst.where;
      overall.update(worst.error, worst.where);
    }
  }
  std::cout << "[ worst    ] " << quantity << ": relative deviation " << overall.error << " at "
            << overall.where.substr(0, 120) << "\n";
  return overall.error;
}

// ---------------------------------------------------------------------------------------
// The KDL conventions the comparisons rely on, on one-segment chains solved by hand.

TEST(KdlDynamicsConventions, ExternalWrenchIsAppliedOnTheSegmentInItsTipFrame) {
  // A massless RotZ segment whose tip is 0.5 m along x, tip axes turned +90 deg about z.
  // f_ext = force (1, 0, 0) in tip axes = (0, 1, 0) in the base, at the tip (0.5, 0, 0): if
  // the environment pushes ON the segment, its moment about the joint is +0.5 N m and the
  // joint must supply -0.5 N m to hold still. A pure moment (0, 0, 1) on it needs -1 N m.
  KDL::Chain chain;
  chain.addSegment(
      KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                   KDL::Frame(KDL::Rotation::RotZ(std::numbers::pi / 2), KDL::Vector(0.5, 0, 0))));
  KDL::ChainIdSolver_RNE rne(chain, KDL::Vector(0, 0, -9.81));
  KDL::JntArray q(1), zero(1), tau(1);
  KDL::Wrenches f_ext{KDL::Wrench(KDL::Vector(1, 0, 0), KDL::Vector::Zero())};
  ASSERT_EQ(rne.CartToJnt(q, zero, zero, f_ext, tau), 0);
  EXPECT_NEAR(tau(0), -0.5, 1e-15);
  f_ext[0] = KDL::Wrench(KDL::Vector::Zero(), KDL::Vector(0, 0, 1));
  ASSERT_EQ(rne.CartToJnt(q, zero, zero, f_ext, tau), 0);
  EXPECT_NEAR(tau(0), -1.0, 1e-15);
  // At q = 90 deg the tip is at (0, 0.5, 0) with tip x along -x of the base: the same f_ext
  // is force (-1, 0, 0) at (0, 0.5, 0), moment +0.5 about z again (it moves with the tip).
  q(0) = std::numbers::pi / 2;
  f_ext[0] = KDL::Wrench(KDL::Vector(1, 0, 0), KDL::Vector::Zero());
  ASSERT_EQ(rne.CartToJnt(q, zero, zero, f_ext, tau), 0);
  EXPECT_NEAR(tau(0), -0.5, 1e-15);
}

TEST(KdlDynamicsConventions, JointInertiaIsAddedToTheMassMatrixDiagonalAndToRneTorques) {
  // A point mass of 1 kg at the tip, 0.5 m from a RotZ axis: 0.25 kg m^2; the joint's own
  // 1-D inertia 2 kg m^2 adds to it in the mass matrix, the RNE and the forward dynamics.
  KDL::Chain chain;
  chain.addSegment(KDL::Segment(KDL::Joint("j", KDL::Joint::RotZ, 1, 0, 2.0),
                                KDL::Frame(KDL::Vector(0.5, 0, 0)), KDL::RigidBodyInertia(1.0)));
  const KDL::Vector g(0, 0, -9.81);
  KDL::ChainDynParam dyn(chain, g);
  KDL::ChainIdSolver_RNE rne(chain, g);
  KDL::ChainFdSolver_RNE fd(chain, g);
  KDL::JntSpaceInertiaMatrix M(1);
  KDL::JntArray q(1), qd(1), qdd(1), tau(1);
  const KDL::Wrenches none(1, KDL::Wrench::Zero());
  ASSERT_EQ(dyn.JntToMass(q, M), 0);
  EXPECT_NEAR(M(0, 0), 2.25, 1e-15);
  qdd(0) = 1;
  ASSERT_EQ(rne.CartToJnt(q, qd, qdd, none, tau), 0);
  EXPECT_NEAR(tau(0), 2.25, 1e-15);
  tau(0) = 1;
  ASSERT_EQ(fd.CartToJnt(q, qd, tau, none, qdd), 0);
  EXPECT_NEAR(qdd(0), 1 / 2.25, 1e-15);
}

TEST(KdlDynamicsConventions, OurToolWrenchEntersKdlsRneAsPlusTheJacobianTransposeTimesIt) {
  // KDL alone: with f_ext built from F_e as above, the torque change must be +J_0E^T F_e
  // (J_0E from KDL's own Jacobian solver), which is how F_e enters our (1.82).
  const puma::Model& model = puma::default_model();
  for (ChainKind kind : kChains) {
    for (double l6 : kToolLengths_m) {
      SCOPED_TRACE(std::string(name(kind)) + ", l6 = " + std::to_string(l6));
      Kdl kdl(model, l6, kind, RotorInertia::none);
      WorstCase worst;
      for (const DynamicState& s : states()) {
        const JointVector change = kdl.rne(s.q_rad, s.qd_rad_s, s.qdd_rad_s2, s.F_e_0E) -
                                   kdl.rne(s.q_rad, s.qd_rad_s, s.qdd_rad_s2);
        const JointVector expected = kdl.jacobian(s.q_rad).transpose() * s.F_e_0E;
        worst.update(max_relative_difference(change, expected), describe(s));
      }
      EXPECT_LE(worst.error, kRelativeTolerance) << "worst at " << worst.where;
    }
  }
}

TEST(KdlDynamicsConventions, RotorInertiaInKdlsJointsEqualsAddingItToTheDiagonalByHand) {
  const puma::Model& model = puma::default_model();
  const Matrix6 Ia = rotor_diagonal(model);
  for (ChainKind kind : kChains) {
    SCOPED_TRACE(name(kind));
    Kdl plain(model, 0.1, kind, RotorInertia::none);
    Kdl with_rotor(model, 0.1, kind, RotorInertia::in_joints);
    WorstCase mass, rne;
    for (const DynamicState& s : states()) {
      mass.update(max_relative_difference(with_rotor.mass(s.q_rad), plain.mass(s.q_rad) + Ia),
                  describe(s));
      rne.update(
          max_relative_difference(with_rotor.rne(s.q_rad, s.qd_rad_s, s.qdd_rad_s2),
                                  plain.rne(s.q_rad, s.qd_rad_s, s.qdd_rad_s2) + Ia * s.qdd_rad_s2),
          describe(s));
    }
    EXPECT_LE(mass.error, 1e-15) << "worst at " << mass.where;
    EXPECT_LE(rne.error, 1e-13) << "worst at " << rne.where;
  }
}

// ---------------------------------------------------------------------------------------
// Our dynamics against KDL. KDL's chains carry no rotor inertia here: Jm G^2 is added by
// hand, except for ChainFdSolver_RNE, which has to see it in the joints.

TEST(KdlOracleDynamics, InertiaMatrixWithRotorInertiaAgrees) {
  const Matrix6 Ia = rotor_diagonal(puma::default_model());
  EXPECT_LE(expect_agreement("A(q) with Jm G^2",
                             [&](Kdl& kdl, const puma::DynamicModel& dm, const DynamicState& s) {
                               return max_relative_difference(
                                   puma::joint_space_inertia(dm, s.q_rad), kdl.mass(s.q_rad) + Ia);
                             }),
            kRelativeTolerance);
}

TEST(KdlOracleDynamics, InertiaMatrixWithoutRotorInertiaAgrees) {
  EXPECT_LE(expect_agreement(
                "A(q) links only",
                [](Kdl& kdl, const puma::DynamicModel& dm, const DynamicState& s) {
                  return max_relative_difference(puma::joint_space_inertia(dm, s.q_rad),
                                                 kdl.mass(s.q_rad));
                },
                RotorInertia::none, /*rotor_in_ours=*/false),
            kRelativeTolerance);
}

TEST(KdlOracleDynamics, GravityTorqueAgrees) {
  EXPECT_LE(expect_agreement("g(q)",
                             [](Kdl& kdl, const puma::DynamicModel& dm, const DynamicState& s) {
                               return max_relative_difference(puma::gravity_torque(dm, s.q_rad),
                                                              kdl.gravity(s.q_rad));
                             }),
            kRelativeTolerance);
}

TEST(KdlOracleDynamics, CoriolisCentrifugalTorqueAgrees) {
  EXPECT_LE(expect_agreement("C(q, qd) qd",
                             [](Kdl& kdl, const puma::DynamicModel& dm, const DynamicState& s) {
                               return max_relative_difference(
                                   puma::coriolis_centrifugal_torque(dm, s.q_rad, s.qd_rad_s),
                                   kdl.coriolis(s.q_rad, s.qd_rad_s));
                             }),
            kRelativeTolerance);
}

TEST(KdlOracleDynamics, ChristoffelMatrixTimesTheRatesAgreesWithKdlsCoriolisTorque) {
  EXPECT_LE(expect_agreement("coriolis_matrix * qd",
                             [](Kdl& kdl, const puma::DynamicModel& dm, const DynamicState& s) {
                               return max_relative_difference(
                                   puma::coriolis_matrix(dm, s.q_rad, s.qd_rad_s) * s.qd_rad_s,
                                   kdl.coriolis(s.q_rad, s.qd_rad_s));
                             }),
            kRelativeTolerance);
}

// dA/dq_k of KDL's mass matrix by the fourth-order central difference; h = 1e-3 rad keeps
// the truncation (h^4/30 |A^(5)|) and the rounding (eps |A| / h) both near 1e-12 kg m^2.
std::array<Matrix6, puma::kDof> mass_matrix_derivatives(Kdl& kdl, const JointVector& q) {
  constexpr double h = 1e-3;
  std::array<Matrix6, puma::kDof> dA;
  for (int k = 0; k < puma::kDof; ++k) {
    const JointVector e = JointVector::Unit(k) * h;
    dA[k] =
        (8 * (kdl.mass(q + e) - kdl.mass(q - e)) - (kdl.mass(q + 2 * e) - kdl.mass(q - 2 * e))) /
        (12 * h);
  }
  return dA;
}

TEST(KdlOracleDynamics, ChristoffelMatrixAgreesWithTheChristoffelSymbolsOfKdlsMassMatrix) {
  // C_ij = sum_k 1/2 (dA_ij/dq_k + dA_ik/dq_j - dA_jk/dq_i) qd_k, with KDL's A: the whole
  // matrix, not only C qd. The finite difference costs ~1e-12 of agreement, far inside 1e-9.
  EXPECT_LE(expect_agreement(
                "C(q, qd) entries (Christoffel of KDL's A)",
                [](Kdl& kdl, const puma::DynamicModel& dm, const DynamicState& s) {
                  const auto dA = mass_matrix_derivatives(kdl, s.q_rad);
                  Matrix6 C = Matrix6::Zero();
                  for (int i = 0; i < puma::kDof; ++i)
                    for (int j = 0; j < puma::kDof; ++j)
                      for (int k = 0; k < puma::kDof; ++k)
                        C(i, j) += 0.5 * (dA[k](i, j) + dA[j](i, k) - dA[i](j, k)) * s.qd_rad_s[k];
                  return max_relative_difference(puma::coriolis_matrix(dm, s.q_rad, s.qd_rad_s), C);
                },
                RotorInertia::none, /*rotor_in_ours=*/true),
            kRelativeTolerance);
}

TEST(KdlOracleDynamics, InverseDynamicsAgrees) {
  const Matrix6 Ia = rotor_diagonal(puma::default_model());
  EXPECT_LE(expect_agreement("RNE",
                             [&](Kdl& kdl, const puma::DynamicModel& dm, const DynamicState& s) {
                               return max_relative_difference(
                                   puma::inverse_dynamics(dm, s.q_rad, s.qd_rad_s, s.qdd_rad_s2),
                                   kdl.rne(s.q_rad, s.qd_rad_s, s.qdd_rad_s2) + Ia * s.qdd_rad_s2);
                             }),
            kRelativeTolerance);
}

TEST(KdlOracleDynamics, InverseDynamicsWithAToolWrenchAgrees) {
  const Matrix6 Ia = rotor_diagonal(puma::default_model());
  EXPECT_LE(expect_agreement(
                "RNE with F_e",
                [&](Kdl& kdl, const puma::DynamicModel& dm, const DynamicState& s) {
                  return max_relative_difference(
                      puma::inverse_dynamics(dm, s.q_rad, s.qd_rad_s, s.qdd_rad_s2, s.F_e_0E),
                      kdl.rne(s.q_rad, s.qd_rad_s, s.qdd_rad_s2, s.F_e_0E) + Ia * s.qdd_rad_s2);
                }),
            kRelativeTolerance);
}

TEST(KdlOracleDynamics, ForwardDynamicsAgreesWithChainFdSolverRne) {
  EXPECT_LE(expect_agreement(
                "forward dynamics vs ChainFdSolver_RNE",
                [](Kdl& kdl, const puma::DynamicModel& dm, const DynamicState& s) {
                  return max_relative_difference(
                      puma::forward_dynamics(dm, s.q_rad, s.qd_rad_s, s.tau_N_m),
                      kdl.fd(s.q_rad, s.qd_rad_s, s.tau_N_m));
                },
                RotorInertia::in_joints),
            kRelativeTolerance);
}

TEST(KdlOracleDynamics, ForwardDynamicsWithAToolWrenchAgreesWithChainFdSolverRne) {
  EXPECT_LE(expect_agreement(
                "forward dynamics with F_e vs ChainFdSolver_RNE",
                [](Kdl& kdl, const puma::DynamicModel& dm, const DynamicState& s) {
                  return max_relative_difference(
                      puma::forward_dynamics(dm, s.q_rad, s.qd_rad_s, s.tau_N_m, s.F_e_0E),
                      kdl.fd(s.q_rad, s.qd_rad_s, s.tau_N_m, s.F_e_0E));
                },
                RotorInertia::in_joints),
            kRelativeTolerance);
}

TEST(KdlOracleDynamics, ForwardDynamicsAgreesWithKdlsMassMatrixAndRneSolvedByHand) {
  // qdd = (M + Ia)^-1 (tau - RNE(q, qd, 0, F_e)), every term from KDL, Jm G^2 by hand.
  const Matrix6 Ia = rotor_diagonal(puma::default_model());
  EXPECT_LE(expect_agreement(
                "forward dynamics with F_e vs KDL M and RNE",
                [&](Kdl& kdl, const puma::DynamicModel& dm, const DynamicState& s) {
                  const JointVector bias =
                      kdl.rne(s.q_rad, s.qd_rad_s, JointVector::Zero(), s.F_e_0E);
                  const JointVector qdd = (kdl.mass(s.q_rad) + Ia).llt().solve(s.tau_N_m - bias);
                  return max_relative_difference(
                      puma::forward_dynamics(dm, s.q_rad, s.qd_rad_s, s.tau_N_m, s.F_e_0E), qdd);
                }),
            kRelativeTolerance);
}

// ---------------------------------------------------------------------------------------
// The comparisons can fail: a change far below any modelling error is seen.

TEST(KdlOracleDynamics, TheToleranceSeesATenthOfAPpmChangeOfTheWristMass) {
  // KDL built from a model whose link-6 mass is 1e-7 heavier (9 micrograms of 90 g): the
  // RNE comparison must exceed the tolerance by 10x at some state (gravity alone moves
  // joint 2 by up to 9e-9 kg * 9.81 m/s^2 * 0.7 m = 6e-8 N m, 60 times the tolerance).
  const puma::Model& model = puma::default_model();
  puma::Model heavier = model;
  heavier.joints[5].link.mass_kg *= 1 + 1e-7;
  Kdl kdl(heavier, 0.1, ChainKind::fast, RotorInertia::in_joints);
  const puma::DynamicModel dm = ours(model, 0.1);
  double worst = 0;
  for (const DynamicState& s : states())
    worst = std::max(worst, max_relative_difference(
                                puma::inverse_dynamics(dm, s.q_rad, s.qd_rad_s, s.qdd_rad_s2),
                                kdl.rne(s.q_rad, s.qd_rad_s, s.qdd_rad_s2)));
  EXPECT_GT(worst, 10 * kRelativeTolerance);
  std::cout << "[ detected ] link-6 mass +1e-7: RNE relative deviation " << worst << "\n";
}

}  // namespace
