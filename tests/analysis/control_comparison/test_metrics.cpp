// The comparison's trace metrics (comparison.hpp) against lib/puma560/experiment's
// ExperimentSummary on the same run of a thesis controller: the two are computed independently
// (from the raw simulator trace here, from the experiment rows there) and must agree.
#include <gtest/gtest.h>

#include <cmath>

#include "comparison.hpp"
#include "puma560/control/pushed_reference.hpp"
#include "puma560/control/task_joint_reference.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"

using namespace puma;
using namespace puma::analysis;

namespace {

ComparisonSettings quick_settings() {
  ComparisonSettings s;
  s.scenarios_dir = std::string(PUMA_SOURCE_DIR) + "/scenarios";
  s.quick = true;
  return s;
}

void expect_metrics_match_the_experiment_summary(const Experiment& e) {
  const ExperimentResult r = run_experiment(e);
  const ExperimentSummary& x = r.summary;
  const RunMetrics m =
      trace_metrics(r.simulation, *e.reference, e.truth.kinematics, e.model.torque_limits_N_m(),
                    e.scenario.controller.gains.F_desired_N, 0.5, e.controller.get());
  ASSERT_EQ(m.status, "completed");
  ASSERT_TRUE(x.free_motion.present && x.contact.present);
  const double tol = 1e-12;
  EXPECT_NEAR(m.free_max_position_error_m, x.free_motion.max_position_error_m, tol);
  EXPECT_NEAR(m.free_max_orientation_error_deg, x.free_motion.max_orientation_error_deg, 1e-9);
  EXPECT_NEAR(m.hybrid_max_orientation_error_deg, x.contact.max_orientation_error_deg, 1e-9);
  EXPECT_NEAR(
      m.hybrid_max_tangential_error_m,
      std::max(x.contact.max_abs_compliance_error_m.x(), x.contact.max_abs_compliance_error_m.y()),
      tol);
  EXPECT_NEAR(m.hybrid_settled_max_tangential_error_m,
              std::max(x.contact.settled_max_abs_compliance_error_m.x(),
                       x.contact.settled_max_abs_compliance_error_m.y()),
              tol);
  EXPECT_NEAR(m.max_force_error_N, x.contact.max_force_error_N, 1e-12);
  EXPECT_NEAR(m.settled_max_force_error_N, x.contact.settled_max_force_error_N, 1e-12);
  EXPECT_NEAR(m.settled_rms_force_error_N, x.contact.settled_rms_force_error_N, 1e-12);
  EXPECT_NEAR(
      m.peak_torque_ratio,
      std::max(x.free_motion.peak_torque_ratio.maxCoeff(), x.contact.peak_torque_ratio.maxCoeff()),
      1e-15);
  EXPECT_EQ(m.torque_limits_respected, x.torque_limits_respected);
  EXPECT_EQ(m.onset_time_s, x.contact_onset_time_s);
  EXPECT_EQ(m.onset_normal_speed_m_s, x.contact_onset_normal_speed_m_s);
  EXPECT_EQ(m.contact_releases, x.contact_releases);
}

}  // namespace

TEST(ControlComparisonMetrics, AgreeWithTheExperimentSummaryOnThePlanarDnlRun) {
  const TaskSetup t = make_task_setup(quick_settings(), "planar");
  EXPECT_NO_FATAL_FAILURE(expect_metrics_match_the_experiment_summary(t.dnl));
}

TEST(ControlComparisonMetrics, AgreeWithTheExperimentSummaryOnThePlanarPassiveRun) {
  const TaskSetup t = make_task_setup(quick_settings(), "planar");
  EXPECT_NO_FATAL_FAILURE(expect_metrics_match_the_experiment_summary(t.passive));
}

TEST(ControlComparisonMetrics, TheThesisRowIsTheExperimentRun) {
  const ComparisonSettings s = quick_settings();
  const TaskSetup t = make_task_setup(s, "planar");
  const ExperimentResult r = run_experiment(t.dnl);
  const StructureRow row = run_structure(t, "dnl_pid", s);
  EXPECT_EQ(row.metrics.free_max_position_error_m, r.summary.free_motion.max_position_error_m);
  EXPECT_EQ(row.metrics.settled_max_force_error_N, r.summary.contact.settled_max_force_error_N);
}

TEST(TaskJointReference, ReproducesTheCartesianTaskAndItsRates) {
  const TaskSetup t = make_task_setup(quick_settings(), "sphere");
  const Experiment& e = t.dnl;
  const TaskJointReference jr(e.truth.kinematics, e.plant.free_joints, e.reference,
                              e.initial_state.q_rad, 3.0);
  for (double time :
       {0.3, 0.7, 1.3, 1.7, 2.6}) {  // away from the bang-bang switches (0, 0.5, 1.5, 2 s)
    const JointReferenceSample a = jr.sample(time);
    const TaskSample d = e.reference->sample(time).desired;
    EXPECT_LT((forward_kinematics(e.truth.kinematics, a.q_rad).translation() - d.p_0E_m).norm(),
              1e-12)
        << time;
    // Rates against central differences of the joint reference itself.
    const double h = 1e-5;
    const JointVector qd_fd = (jr.sample(time + h).q_rad - jr.sample(time - h).q_rad) / (2 * h);
    const JointVector qdd_fd =
        (jr.sample(time + h).qd_rad_s - jr.sample(time - h).qd_rad_s) / (2 * h);
    EXPECT_LT((qd_fd - a.qd_rad_s).cwiseAbs().maxCoeff(), 1e-6) << time;
    EXPECT_LT((qdd_fd - a.qdd_rad_s2).cwiseAbs().maxCoeff(), 1e-3) << time;
  }
}

TEST(PushedTaskReference, MovesThePointAlongTheInwardNormalWithConsistentRates) {
  const TaskSetup t = make_task_setup(quick_settings(), "sphere");
  const auto& p = std::get<SphereTaskParameters>(t.dnl.scenario.task);
  const PushedTaskReference pr(t.dnl.reference, t.contact_time_s, 0.01, 0.5,
                               SphereCentre{p.sphere_centre_0_m, p.sphere_radius_m});
  const double tc = t.contact_time_s;
  EXPECT_EQ(pr.sample(tc - 0.1).desired.p_0E_m, t.dnl.reference->sample(tc - 0.1).desired.p_0E_m);
  const ReferenceSample a = pr.sample(tc + 0.8);
  EXPECT_NEAR((a.desired.p_0E_m - p.sphere_centre_0_m).norm(), p.sphere_radius_m - 0.01, 1e-12);
  const double h = 1e-6;
  for (double time : {tc + 0.2, tc + 0.9}) {
    const Eigen::Vector3d v_fd =
        (pr.sample(time + h).desired.p_0E_m - pr.sample(time - h).desired.p_0E_m) / (2 * h);
    const Eigen::Vector3d a_fd =
        (pr.sample(time + h).desired.v_0E_m_s - pr.sample(time - h).desired.v_0E_m_s) / (2 * h);
    EXPECT_LT((v_fd - pr.sample(time).desired.v_0E_m_s).norm(), 1e-7);
    EXPECT_LT((a_fd - pr.sample(time).desired.a_0E_m_s2).norm(), 1e-5);
  }
  EXPECT_DOUBLE_EQ(push_depth_m(10, 0, 2000), 0.005);
  EXPECT_DOUBLE_EQ(push_depth_m(10, 1000, 2000), 0.015);
}
