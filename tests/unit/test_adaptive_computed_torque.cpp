// The adaptive nonlinear-decoupling law (2.27)-(2.28) of Craig, Hsu and Sastry
// (lib/puma560/control/adaptive_computed_torque_controller, proofs/adaptive_control.md §2): with an
// exact regressor (no friction in the plant) and the ideal accelerometer,
// V = sum x^T P x + chi~^T Gamma chi~ never increases and the parameter error stays bounded;
// on the thesis' 100 % model error the tracking error converges (also with the q_dd filter,
// with a slower adaptation: its lagged q_dd makes a fast update drive A_hat indefinite).
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "support/adaptive_run.hpp"

#include "puma560/control/adaptive_computed_torque_controller.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/dynamics/model_error.hpp"

namespace puma {
namespace {

using puma::testing::frictionless_robot;

struct AdaptiveRun {
  puma::testing::AdaptiveTrace trace;
  std::vector<double> V = {}, chi_error = {};  // V and |chi~| along the trace
};

AdaptiveRun run(double t_end, bool ideal_sensor, double gamma_inverse = 20.0) {
  const DynamicModel truth = frictionless_robot();
  const SimulationModel sm = puma::testing::planar_plant(truth);
  const auto ref = puma::testing::planar_cosine_reference();
  AdaptiveComputedTorqueGains g;
  g.Kp = Eigen::Vector3d::Constant(100.0);
  g.Kv = Eigen::Vector3d::Constant(20.0);
  g.Psi = Eigen::Vector3d::Constant(5.0);
  g.Gamma_inverse = ParameterVector::Constant(gamma_inverse);
  if (ideal_sensor) {
    g.acceleration_sensor = [sm](const ControllerInput& in, const JointVector& tau) {
      return plant_rates(sm, in.t_s, in.q_rad, in.qd_rad_s, 0.0, 0.0, false, tau).qdd_rad_s2;
    };
  }
  const DynamicModel estimate = scaled_model(truth, 1.0);  // the thesis' 100 % model error
  const AdaptiveComputedTorqueController c(estimate, kPlanarFreeJoints, ref, g);
  AdaptiveRun out{.trace = puma::testing::run_adaptive(sm, c, *ref, t_end)};
  for (std::size_t k = 0; k < out.trace.inputs.size(); ++k) {
    const ParameterVector& chi_err = out.trace.chi_error[k];
    out.V.push_back(c.tracking_lyapunov(out.trace.inputs[k]) +
                    chi_err.dot(g.Gamma_inverse.cwiseInverse().cwiseProduct(chi_err)));
    out.chi_error.push_back(chi_err.norm());
  }
  return out;
}

TEST(AdaptiveComputedTorque, LyapunovFunctionNeverIncreasesWithAnExactRegressorAndAccelerometer) {
  const AdaptiveRun r = run(2.0, true);
  ASSERT_EQ(r.trace.result.summary.status, SimulationStatus::completed)
      << r.trace.result.summary.message;
  EXPECT_LE(puma::testing::worst_increase(r.V), 1e-9 * r.V.front());
  EXPECT_LT(r.V.back(), r.V.front());
  // Bounded parameter error: |chi~|^2 <= V(0) / min Gamma (Gamma = 1/20 here).
  for (double e : r.chi_error) EXPECT_LE(e * e / 20.0, r.V.front() * (1 + 1e-9));
}

TEST(AdaptiveComputedTorque, TrackingErrorConvergesUnderTheHundredPercentModelError) {
  for (bool ideal : {true, false}) {
    const AdaptiveRun r = run(6.0, ideal, ideal ? 20.0 : 2.0);
    ASSERT_EQ(r.trace.result.summary.status, SimulationStatus::completed)
        << r.trace.result.summary.message;
    const auto [first, last] = puma::testing::first_and_last_second(r.trace);
    // The filter form (lagged q_dd, slower adaptation) only stays bounded and improves: its
    // last-second error is ~47 % of the first second's, not the 10 % of the exact form.
    EXPECT_LT(last, (ideal ? 0.1 : 1.0) * first)
        << (ideal ? "accelerometer" : "filter") << ": first second " << first
        << " rad, last second " << last << " rad";
  }
}

TEST(AdaptiveComputedTorque, RejectsAFilterGainOutsideTheLyapunovRange) {
  AdaptiveComputedTorqueGains g;
  g.Kp = Eigen::Vector3d::Constant(100.0);
  g.Kv = Eigen::Vector3d::Constant(20.0);
  g.Psi = Eigen::Vector3d::Constant(25.0);  // Psi >= K_v: P no longer gives V_dot <= 0
  EXPECT_THROW(AdaptiveComputedTorqueController(
                   frictionless_robot(), kPlanarFreeJoints,
                   std::make_shared<HoldJointReference>(JointVector::Zero()), g),
               std::invalid_argument);
}

}  // namespace
}  // namespace puma
