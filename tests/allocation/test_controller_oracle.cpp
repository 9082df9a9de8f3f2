// The allocation-free hybrid DNL law (issue 19) against a straightforward dynamic-size
// evaluation of (3.18)-(3.20) + (3.28)-(3.29) written here: Eigen::MatrixXd/VectorXd
// throughout, the pseudo-inverse (S J_c)^+ from a complete orthogonal decomposition (not the
// law's Gram-matrix form B^T (B B^T)^-1), the force bracket typed out. Only the library's
// kinematics (task_coordinates) and inverse dynamics are shared. On the fixture's free-motion
// and settled-contact states (no transition blend, no guarded move) of the planar and 3-D
// DNL laws, the torques agree to 1e-9 of their size.
#include <gtest/gtest.h>

#include <Eigen/QR>

#include "puma560/control/hybrid_controller.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/experiment/experiment.hpp"
#include "puma560/scenario/scenario.hpp"
#include "support/control_laws.hpp"

namespace puma {
namespace {

// Gamma of the DNL law with S from the reference's mode, F^d at its full value.
JointVector dnl_oracle(const Experiment& e, const ControllerInput& in) {
  const ControllerGains& g = e.scenario.controller.gains;
  const std::vector<int>& free = e.plant.free_joints;
  const ReferenceSample ref = e.reference->sample(in.t_s);
  const TaskCoordinates c = task_coordinates(e.estimate.kinematics, free, e.reference->space(), ref,
                                             in.q_rad, in.qd_rad_s, false);
  const Eigen::MatrixXd P = c.P, J = c.J;
  const Eigen::VectorXd Kp = Eigen::Map<const Eigen::VectorXd>(g.Kp.data(), c.m);
  const Eigen::VectorXd Kv = Eigen::Map<const Eigen::VectorXd>(g.Kv.data(), c.m);
  const Eigen::VectorXd e_c = P * Eigen::VectorXd(c.e_X), e_c_dot = P * Eigen::VectorXd(c.e_X_dot);
  const Eigen::VectorXd u =
      P * Eigen::VectorXd(c.Xd_ddot) + Kv.cwiseProduct(e_c_dot) + Kp.cwiseProduct(e_c);  // (3.19)
  const Eigen::VectorXd rhs = u - P * Eigen::VectorXd(c.J_dot_qdot);
  std::vector<int> rows;
  for (int i = 0; i < c.m; ++i)
    if (ref.mode != ControlMode::contact || i != c.normal_row) rows.push_back(i);
  const Eigen::MatrixXd B = (P * J)(rows, Eigen::all);
  const Eigen::VectorXd qdd_star = B.completeOrthogonalDecomposition().pseudoInverse() *
                                   Eigen::VectorXd(rhs(rows));  // (3.18), (2.20)
  JointVector qdd = JointVector::Zero();
  qdd(free) = qdd_star;
  JointVector tau = inverse_dynamics(e.estimate, in.q_rad, in.qd_rad_s, qdd);
  tau(free) += Eigen::MatrixXd(c.J_0E).transpose() * in.measured_wrench_0E;  // + J^T F_e
  if (ref.mode == ControlMode::contact) {                                    // (3.28) along z_c
    const Eigen::VectorXd Jn = (P.row(c.normal_row) * J).transpose();
    const Eigen::VectorXd qd = in.qd_rad_s(free);
    const double Fd = g.F_desired_N, F = in.measured_force_N;
    const double b = Fd + g.K_f * (Fd - F) - g.K_fv * Jn.dot(qd) + g.K_fi * in.state[0];
    tau(free) += Jn * b;
  }
  JointVector out = JointVector::Zero();
  out(free) = tau(free);  // (3.29), zero on locked joints
  return out;
}

TEST(ControllerOracle, TheDnlLawIsTheDynamicSizeFormula) {
  for (const char* name : {"planar_dnl_case1", "sphere_dnl_case1"}) {
    const Experiment e = make_experiment(
        load_scenario_file(std::string(PUMA_SOURCE_DIR) + "/scenarios/" + name + ".json"));
    const testing::ControlLaw law{name, e.reference->space() == ControlSpace::spatial,
                                  e.controller};
    int compared = 0;
    for (const testing::ControlProbe& p : testing::control_probes(law, 30, 23)) {
      if (p.phase == testing::ProbePhase::transition) continue;  // the blend: not in the oracle
      const ControllerInput in = p.input();
      const JointVector expected = dnl_oracle(e, in);
      const JointVector tau = e.controller->torque(in);
      EXPECT_LE((tau - expected).norm(), 1e-9 * std::max(1.0, expected.norm()))
          << name << " " << testing::to_string(p.phase) << " t = " << in.t_s << "\n"
          << tau.transpose() << "\n"
          << expected.transpose();
      ++compared;
    }
    EXPECT_EQ(compared, 20) << name;
  }
}

}  // namespace
}  // namespace puma
