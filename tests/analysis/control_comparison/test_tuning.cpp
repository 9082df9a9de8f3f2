// The tuning rule of control_comparison (analysis/control_comparison/tuning.hpp) against the
// closed loop itself: each structure built with the rule's gains, at rest at the task's contact
// pose q_c on the exact model (friction off: its smooth sign at rest is a stiff damper), the
// loop plant + controller linearised by central differences
// (lib/puma560/sim/closed_loop_linearisation), and its eigenvalues compared with the roots the rule
// states (proofs/chapter2_structures.md §6). The oracle is independent of the rule's algebra: the
// linearisation knows only the controllers' torque laws and the plant's forward dynamics.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Eigenvalues>

#include "comparison.hpp"
#include "puma560/control/active_stiffness_controller.hpp"
#include "puma560/control/adaptive_slotine_li_controller.hpp"
#include "puma560/control/computed_torque_controller.hpp"
#include "puma560/control/decentralised_pid.hpp"
#include "puma560/control/external_hybrid_controller.hpp"
#include "puma560/control/hold_reference.hpp"
#include "puma560/control/impedance_controller.hpp"
#include "puma560/control/joint_reference.hpp"
#include "puma560/control/raibert_craig_controller.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/sim/closed_loop_linearisation.hpp"
#include "tuning.hpp"

using namespace puma;
using namespace puma::analysis;

namespace {

using Complex = std::complex<double>;

// The task's contact pose and a friction-free exact model (gravity optional: the PID laws
// without gravity compensation see its gradient as an extra stiffness, outside the rule).
struct Loop {
  DynamicModel dm;
  SimulationModel plant;
  ControlSpace space = ControlSpace::planar;
  TuningPose pose, pose_base;
  std::shared_ptr<const TaskReference> hold;  // the pose of E at q_c, free-motion mode

  Loop(const std::string& task, bool gravity) {
    ComparisonSettings s;
    s.scenarios_dir = std::string(PUMA_SOURCE_DIR) + "/scenarios";
    s.quick = true;
    const TaskSetup t = make_task_setup(s, task);
    dm = t.dnl.estimate;
    dm.options.include_friction = false;
    if (!gravity) dm.gravity_m_s2 = 0;
    plant.robot = dm;
    plant.free_joints = t.dnl.plant.free_joints;
    space = t.dnl.reference->space();
    pose = tuning_pose(dm, plant.free_joints, space, t.pose.q_rad, t.pose.R_c0);
    pose_base =
        tuning_pose(dm, plant.free_joints, space, t.pose.q_rad, Eigen::Matrix3d::Identity());
    hold = std::make_shared<ContactHoldReference>(
        space, forward_kinematics(dm.kinematics, pose.q_rad), pose.R_c0, 1e9);
  }
  Eigen::Index n() const { return static_cast<Eigen::Index>(plant.free_joints.size()); }
  std::shared_ptr<const JointReference> joint_hold() const {
    return std::make_shared<HoldJointReference>(pose.q_rad);
  }
  ClosedLoopLinearisation linearise(const Controller& c) const {
    return linearise_closed_loop(plant, c, 0.0, pose.q_rad, JointVector::Zero(), c.initial_state(),
                                 false);
  }
};

const TuningTarget kTarget = thesis_dnl_target();

// The rule's complex pair -zeta w +- i w sqrt(1 - zeta^2).
Complex pair_root() {
  const double w = kTarget.omega_n_rad_s, z = kTarget.zeta;
  return {-z * w, w * std::sqrt(1 - z * z)};
}

// `count` copies of the pair (both signs of the imaginary part).
void add_pairs(std::vector<Complex>& v, int count) {
  for (int i = 0; i < count; ++i) {
    v.push_back(pair_root());
    v.push_back(std::conj(pair_root()));
  }
}

// Every expected root is matched by a distinct eigenvalue within tol * omega_n, and the
// counts agree.
void expect_eigenvalues(const Eigen::VectorXcd& actual, std::vector<Complex> expected,
                        double tol = 1e-6) {
  ASSERT_EQ(actual.size(), static_cast<Eigen::Index>(expected.size())) << actual.transpose();
  std::vector<bool> used(expected.size(), false);
  for (Eigen::Index k = 0; k < actual.size(); ++k) {
    std::size_t best = expected.size();
    double best_d = 1e300;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      const double d = std::abs(actual[k] - expected[i]);
      if (!used[i] && d < best_d) {
        best = i;
        best_d = d;
      }
    }
    ASSERT_LT(best, expected.size());
    used[best] = true;
    EXPECT_LT(best_d, tol * kTarget.omega_n_rad_s)
        << "eigenvalue " << actual[k] << " nearest rule root " << expected[best];
  }
}

// The eigenvalues of the (q, q_dot) block and of the whole loop.
Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& M) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(M).eigenvalues();
}

}  // namespace

TEST(TuningRule, TargetIsTheThesisDnlLoop) {
  EXPECT_DOUBLE_EQ(kTarget.omega_n_rad_s, std::sqrt(25000.0));
  EXPECT_DOUBLE_EQ(kTarget.zeta, 158.0 / (2 * std::sqrt(25000.0)));
  // The pair is the root of the thesis' s^2 + 158 s + 25000.
  const Complex s = pair_root();
  EXPECT_LT(std::abs(s * s + 158.0 * s + 25000.0), 1e-9 * 25000);
}

TEST(TuningRule, JointPdGivesTheRaibertCraigLoopTheTargetModesOnBothTasks) {
  for (const char* task : {"planar", "sphere"}) {
    const Loop l(task, true);
    for (SelectionInverse inv :
         {SelectionInverse::jacobian_inverse, SelectionInverse::pseudo_inverse}) {
      const RaibertCraigController c(l.dm, l.plant.free_joints, l.hold,
                                     joint_pd_gains(kTarget, l.pose.A_kg_m2), ForceLoopGains{},
                                     inv);
      std::vector<Complex> want;
      add_pairs(want, static_cast<int>(l.n()));
      want.push_back(0);  // the force integral, idle in free motion
      EXPECT_NO_FATAL_FAILURE(expect_eigenvalues(l.linearise(c).eigenvalues, want));
    }
  }
}

TEST(TuningRule, CartesianPdGivesImpedanceAndActiveStiffnessTheTargetModes) {
  for (const char* task : {"planar", "sphere"}) {
    const Loop l(task, true);
    const CartesianPdGains k = cartesian_pd_gains(kTarget, l.pose.Lambda_c);
    const ImpedanceController imp(l.dm, l.plant.free_joints, l.hold, k.K, k.B);
    std::vector<Complex> want;
    add_pairs(want, static_cast<int>(l.n()));
    EXPECT_NO_FATAL_FAILURE(expect_eigenvalues(l.linearise(imp).eigenvalues, want));
    const ActiveStiffnessController as(l.dm, l.plant.free_joints, l.space,
                                       Eigen::Matrix3d::Identity(), l.joint_hold(),
                                       cartesian_pd_gains(kTarget, l.pose_base.Lambda_c).K,
                                       joint_pd_gains(kTarget, l.pose.A_kg_m2).Kv_N_m_s_rad);
    EXPECT_NO_FATAL_FAILURE(expect_eigenvalues(l.linearise(as).eigenvalues, want));
  }
}

TEST(TuningRule, JointPidPutsTheIntegralPoleOnThePairsRealPart) {
  const Loop l("sphere", false);
  const ComputedTorqueController c(l.dm, l.plant.free_joints, l.joint_hold(),
                                   joint_pid_gains(kTarget, l.pose.A_kg_m2),
                                   ModelPoint::desired_state);
  std::vector<Complex> want;
  add_pairs(want, static_cast<int>(l.n()));
  for (Eigen::Index i = 0; i < l.n(); ++i) want.push_back(-kTarget.zeta * kTarget.omega_n_rad_s);
  EXPECT_NO_FATAL_FAILURE(expect_eigenvalues(l.linearise(c).eigenvalues, want));
}

// Decentralised PID is diagonal by definition: the rule holds for each joint alone (the
// others locked), the per-joint model (2.26) it is derived on.
TEST(TuningRule, DecentralisedPidGivesEachJointAloneTheTargetModes) {
  const Loop l("planar", false);
  const Eigen::MatrixXd a = l.pose.A_kg_m2.diagonal().asDiagonal();
  const JointPidMatrixGains g = joint_pid_gains(kTarget, a);
  for (Eigen::Index k = 0; k < l.n(); ++k) {
    SimulationModel one = l.plant;
    one.free_joints = {l.plant.free_joints[static_cast<std::size_t>(k)]};
    const DecentralisedPidController c(one.free_joints, l.joint_hold(),
                                       JointPidGains{Eigen::VectorXd::Constant(1, g.Kp(k, k)),
                                                     Eigen::VectorXd::Constant(1, g.Kv(k, k)),
                                                     Eigen::VectorXd::Constant(1, g.Ki(k, k))});
    std::vector<Complex> want;
    add_pairs(want, 1);
    want.push_back(-kTarget.zeta * kTarget.omega_n_rad_s);
    const Eigen::VectorXcd eigenvalues =
        linearise_closed_loop(one, c, 0.0, l.pose.q_rad, JointVector::Zero(), c.initial_state(),
                              false)
            .eigenvalues;
    EXPECT_NO_FATAL_FAILURE(expect_eigenvalues(eigenvalues, want)) << "joint " << k;
  }
}

// (s + Lambda)(A s + K_D) with Lambda = w, K_D = w A is A (s + w)^2: a defective double root,
// so the check is the matrix identity (M + w I)^2 = 0 on the (q, q_dot) block rather than
// eigenvalues (which a perturbation eps moves by sqrt(eps)). Adaptation off (Gamma^-1 = 0).
TEST(TuningRule, PassivityGainsPutTheSlotineLiLoopInADoublePoleAtMinusOmega) {
  const Loop l("planar", true);
  const PassivityGains p = passivity_gains(kTarget, l.pose.A_kg_m2);
  SlotineLiAdaptiveGains g;
  g.Lambda_1_s = p.Lambda_1_s;
  g.K_D_N_m_s_rad = p.K_D_N_m_s_rad;
  g.Gamma_inverse = ParameterVector::Zero();
  const SlotineLiAdaptiveController c(l.dm, l.plant.free_joints, l.joint_hold(), g);
  const Eigen::Index n2 = 2 * l.n();
  const Eigen::MatrixXd M = l.linearise(c).A.topLeftCorner(n2, n2);
  const double w = kTarget.omega_n_rad_s;
  const Eigen::MatrixXd N = M + w * Eigen::MatrixXd::Identity(n2, n2);
  EXPECT_LT((N * N).cwiseAbs().maxCoeff(), 1e-6 * w * w) << M;
  EXPECT_GT(N.cwiseAbs().maxCoeff(), 0.5 * w);  // not (s + w) alone: the pair is defective
}

TEST(TuningRule, DecoupledPdAndTheImpedanceFilterGiveTheInnerLoopAndTheFilterTheTargetModes) {
  const Loop l("sphere", true);
  const DnlGains inner = decoupled_pd_gains(kTarget, l.n());
  const ExternalHybridController ext(l.dm, l.plant.free_joints, l.hold, inner,
                                     external_force_gains(kTarget, 2000, 10));
  std::vector<Complex> want;
  add_pairs(want, static_cast<int>(l.n()));
  want.push_back(0);  // the force integral, idle in free motion
  EXPECT_NO_FATAL_FAILURE(expect_eigenvalues(l.linearise(ext).eigenvalues, want));
  // Fig. 2.9 without a force: the filter (Lambda s^2 + B s + K per axis) beside the inner loop.
  const AdmittanceImpedanceController adm(l.dm, l.plant.free_joints, l.hold,
                                          impedance_filter(kTarget, l.pose.axis_mass_kg), inner);
  want.pop_back();
  add_pairs(want, static_cast<int>(l.pose.axis_mass_kg.size()));
  EXPECT_NO_FATAL_FAILURE(expect_eigenvalues(l.linearise(adm).eigenvalues, want));
}

// The external loop's cubic s^3 + 2 z w s^2 + w^2 s + w^2 k_e C_i has its three roots on
// Re s = -2 z w / 3 (the C_i of maximum decay rate).
TEST(TuningRule, ExternalForceIntegralPutsTheCascadeRootsOnOneVertical) {
  const double k_e = 2000, w = kTarget.omega_n_rad_s, z = kTarget.zeta;
  const ExternalForceLoopGains f = external_force_gains(kTarget, k_e, 10);
  EXPECT_EQ(f.C_p_m_N, 0.0);
  Eigen::Matrix3d companion;
  companion << 0, 1, 0, 0, 0, 1, -w * w * k_e * f.C_i_m_N_s, -w * w, -2 * z * w;
  const Eigen::VectorXcd r = eigenvalues(companion);
  for (Eigen::Index i = 0; i < 3; ++i) EXPECT_NEAR(r[i].real(), -2 * z * w / 3, 1e-6 * w) << r;
}
