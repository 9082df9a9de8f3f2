// The Raibert-Craig hybrid scheme with J^-1 (Fig. 2.11) against the (S J)^+ form the thesis
// adopts ((2.18)-(2.20), Fisher & Mujtaba 1992), on a static push of the planar PUMA
// (joints 2, 3, 5) on an inclined plane, joint PD gains K_p = 1000 N m/rad, K_v = 50 N m s/rad,
// the thesis' force loop (3.28). The pose was found by a search over the joint box and plane
// inclinations (proofs/chapter2_structures.md §1): the J^-1 loop has a complex pair with
// real part +11 s^-1 while the (S J)^+ loop is stable, and the simulations agree.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "puma560/control/compliance_jacobian.hpp"
#include "puma560/control/raibert_craig_controller.hpp"
#include "puma560/experiment/static_push.hpp"
#include "puma560/model/model.hpp"
#include "puma560/sim/closed_loop_linearisation.hpp"
#include "puma560/sim/simulate.hpp"

namespace puma {
namespace {

DynamicModel exact_robot() {
  DynamicModel dm = dynamic_model(default_model());
  dm.kinematics = kinematic_parameters(default_model(), 0.1);
  dm.options.include_friction =
      false;  // its smooth sign at rest is a stiff damper that would hide the loop
  return dm;
}

JointVector push_pose() {
  JointVector q = JointVector::Zero();
  q[1] = -0.33;
  q[2] = 1.36;
  q[4] = 0.11;
  return q;
}
constexpr double kPlaneInclinationRad = -1.17;

struct PushSetup {
  DynamicModel dm = exact_robot();
  StaticPush push = make_static_push(dm, ControlSpace::planar, push_pose(),
                                     planar_plane_normal(kPlaneInclinationRad));
  ForceLoopGains force;  // thesis: K_f 100, K_fv 500, K_fi 100, F^d 10 N
  JointPdGains gains{Eigen::Vector3d::Constant(1000.0), Eigen::Vector3d::Constant(50.0)};

  RaibertCraigController controller(SelectionInverse inverse) const {
    RaibertCraigOptions o;
    // The equilibrium: F = k_e delta = F^d (delta = 5 mm) and b = 0, i.e. int = -F^d / K_fi.
    o.initial_force_integral_N_s = -force.F_desired_N / force.K_fi;
    return RaibertCraigController(dm, kPlanarFreeJoints, push.reference, gains, force, inverse, o);
  }
  ClosedLoopLinearisation linearise(SelectionInverse inverse) const {
    const RaibertCraigController c = controller(inverse);
    return linearise_closed_loop(push.plant, c, 0.0, push.initial.q_rad, push.initial.qd_rad_s,
                                 c.initial_state(), true);
  }
};

TEST(RaibertCraig, ThePushPoseIsAnEquilibriumOfBothForms) {
  const PushSetup s;
  for (SelectionInverse inv :
       {SelectionInverse::jacobian_inverse, SelectionInverse::pseudo_inverse}) {
    EXPECT_LT(s.linearise(inv).rates.norm(), 1e-9);
  }
}

TEST(RaibertCraig, JacobianInverseLoopHasAnUnstablePairWhereThePseudoInverseLoopIsStable) {
  const PushSetup s;
  const ClosedLoopLinearisation Jinv = s.linearise(SelectionInverse::jacobian_inverse);
  const ClosedLoopLinearisation pinv = s.linearise(SelectionInverse::pseudo_inverse);
  EXPECT_GT(Jinv.max_real_part, 5.0) << Jinv.eigenvalues.transpose();
  EXPECT_LT(pinv.max_real_part, -0.5) << pinv.eigenvalues.transpose();
}

TEST(RaibertCraig, JacobianInverseRunDivergesWhileThePseudoInverseRunHoldsTheForce) {
  const PushSetup s;
  SimulationOptions so;
  so.end_time_s = 3.0;
  so.step_s = 2e-4;
  so.log_interval_s = 0.01;
  InitialState x0 = s.push.initial;
  x0.qd_rad_s[1] = 1e-3;  // a small kick
  const RaibertCraigController Jinv = s.controller(SelectionInverse::jacobian_inverse);
  const SimulationResult rj = simulate(s.push.plant, Jinv, x0, so);
  EXPECT_EQ(rj.summary.status, SimulationStatus::diverged) << rj.summary.message;
  EXPECT_LT(rj.summary.end_time_s, 3.0);

  // The growth of the deviation matches the unstable eigenvalue (an independent check of
  // the linearisation): log-slope of |q - q*| over [0.3, 0.8] s.
  const double sigma = s.linearise(SelectionInverse::jacobian_inverse).max_real_part;
  auto deviation_at = [&](double t) {
    for (const TraceSample& ts : rj.trace)
      if (ts.t_s >= t - 1e-9) return (ts.q_rad - x0.q_rad).norm();
    return std::nan("");
  };
  const double slope = std::log(deviation_at(0.8) / deviation_at(0.3)) / 0.5;
  EXPECT_NEAR(slope, sigma, 0.2 * sigma);

  const RaibertCraigController pinv = s.controller(SelectionInverse::pseudo_inverse);
  const SimulationResult rp = simulate(s.push.plant, pinv, x0, so);
  ASSERT_EQ(rp.summary.status, SimulationStatus::completed) << rp.summary.message;
  EXPECT_NEAR(rp.trace.back().measured_force_N, s.force.F_desired_N, 0.05);
  EXPECT_LT((rp.q_rad - x0.q_rad).norm(), 1e-4);
}

// The explanation: M S J_c is a projector in both forms, onto the same range, but only the
// minimum-norm one is orthogonal, so only K_p (S J_c)^+ S J_c (K_p = k I) is a symmetric
// (potential) stiffness; the J^-1 one has a skew part, a circulatory field.
TEST(RaibertCraig, OnlyThePseudoInversePositionStiffnessIsSymmetric) {
  const PushSetup s;
  const Eigen::MatrixXd Jc =
      compliance_jacobian(s.dm.kinematics, ControlSpace::planar, s.push.R_c0, push_pose());
  const Eigen::Vector3d S(1, 0, 1);  // x_c and phi position-controlled, z_c force-controlled
  for (SelectionInverse inv :
       {SelectionInverse::jacobian_inverse, SelectionInverse::pseudo_inverse}) {
    const Eigen::MatrixXd P = selection_map(Jc, S, inv) * Jc;
    EXPECT_LT((P * P - P).norm(), 1e-10);  // a projector
    const Eigen::MatrixXd skew = 0.5 * (P - P.transpose());
    if (inv == SelectionInverse::pseudo_inverse) {
      EXPECT_LT(skew.norm(), 1e-10 * P.norm());
    } else {
      EXPECT_GT(skew.norm(), 0.1 * P.norm());
    }
  }
}

TEST(RaibertCraig, BothFormsAreTheInverseJacobianInFreeMotion) {
  const PushSetup s;
  const Eigen::MatrixXd Jc =
      compliance_jacobian(s.dm.kinematics, ControlSpace::planar, s.push.R_c0, push_pose());
  const Eigen::Vector3d S = Eigen::Vector3d::Ones();
  const Eigen::MatrixXd a = selection_map(Jc, S, SelectionInverse::jacobian_inverse);
  const Eigen::MatrixXd b = selection_map(Jc, S, SelectionInverse::pseudo_inverse);
  EXPECT_LT((a - b).norm(), 1e-9 * a.norm());
  EXPECT_LT((a * Jc - Eigen::Matrix3d::Identity()).norm(), 1e-10);
}

TEST(RaibertCraig, SingularJacobianIsReported) {
  Eigen::MatrixXd Jc = Eigen::Matrix3d::Identity();
  Jc(2, 2) = 0;
  EXPECT_THROW(selection_map(Jc, Eigen::Vector3d::Ones(), SelectionInverse::jacobian_inverse),
               std::domain_error);
  // the force-controlled row may be singular for the pseudo-inverse: only S J_c is inverted
  Jc = Eigen::Matrix3d::Identity();
  Jc(1, 1) = 0;
  EXPECT_NO_THROW(selection_map(Jc, Eigen::Vector3d(1, 0, 1), SelectionInverse::pseudo_inverse));
}

}  // namespace
}  // namespace puma
