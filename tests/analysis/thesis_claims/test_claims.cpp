// The thesis-claims evaluation (analysis/thesis_claims/claims.hpp) on synthetic runs: facts
// written by hand, or rows built so that the expected numbers are known exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "claim_fixtures.hpp"
#include "claims.hpp"
#include "claims_report.hpp"

namespace {

using puma::claims::Claim;
using puma::claims::ExperimentFacts;
using puma::claims::Verdict;

using puma::claims::fixtures::claim;
using puma::claims::fixtures::does_not_hold_saying;
using puma::claims::fixtures::good_run;

TEST(OfOrder, WithinAFactorTenHoldsAsTheThesisOrder) {
  const auto r = puma::claims::of_order(3e-5, 1e-5, 10);
  EXPECT_EQ(r.verdict, Verdict::holds);
  EXPECT_NE(r.reading.find("of the thesis' order"), std::string::npos);
}

TEST(OfOrder, MuchSmallerHoldsAsAnUpperBound) {
  const auto r = puma::claims::of_order(1e-8, 1e-5, 10);
  EXPECT_EQ(r.verdict, Verdict::holds);
  EXPECT_NE(r.reading.find("upper bound"), std::string::npos);
}

TEST(OfOrder, MoreThanTenTimesLargerDoesNotHold) {
  EXPECT_EQ(puma::claims::of_order(1.01e-4, 1e-5, 10).verdict, Verdict::does_not_hold);
  EXPECT_EQ(puma::claims::of_order(0.99e-4, 1e-5, 10).verdict, Verdict::holds);
}

TEST(Combine, AFailureWinsThenAStoppedRunThenHolds) {
  using puma::claims::Evaluation;
  Evaluation h, f, n;
  h.verdict = Verdict::holds;
  f.verdict = Verdict::does_not_hold;
  n.verdict = Verdict::not_evaluable;
  EXPECT_EQ(puma::claims::combine({}), Verdict::not_measured);
  EXPECT_EQ(puma::claims::combine({h, h}), Verdict::holds);
  EXPECT_EQ(puma::claims::combine({h, n}), Verdict::not_evaluable);
  EXPECT_EQ(puma::claims::combine({n, f, h}), Verdict::does_not_hold);
}

TEST(Claims, EveryClaimIsListedInTheThesisOrder) {
  const std::vector<Claim> cs =
      puma::claims::evaluate_claims({good_run("planar_dnl_case1", "planar", "dnl_pid")});
  std::vector<std::string> ids;
  ids.reserve(cs.size());
  for (const Claim& c : cs) ids.push_back(c.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"1a", "1b", "2a", "2b", "3a", "3b", "3c", "4", "5", "6",
                                           "7a", "7b", "8", "9", "10", "11"}));
  // One DNL case-1 run: its own claims are measured, the comparisons and the Passive ones are not.
  EXPECT_EQ(claim(cs, "1a").verdict, Verdict::holds);
  EXPECT_EQ(claim(cs, "2a").verdict, Verdict::not_measured);
  EXPECT_EQ(claim(cs, "7a").verdict, Verdict::not_measured);
}

TEST(Claims, AGoodRunMeetsEveryPerRunClaim) {
  const std::vector<Claim> cs =
      puma::claims::evaluate_claims({good_run("planar_dnl_case1", "planar", "dnl_pid")});
  for (const char* id : {"1a", "1b", "3a", "3b", "3c", "4", "5", "6", "11"}) {
    EXPECT_EQ(claim(cs, id).verdict, Verdict::holds) << id << ": " << claim(cs, id).explanation;
    ASSERT_EQ(claim(cs, id).evaluations.size(), 1u) << id;
    EXPECT_EQ(claim(cs, id).evaluations[0].subject, "planar_dnl_case1");
  }
}

TEST(Claims, ALargeFreePhaseErrorDoesNotHoldAndSaysWhy) {
  ExperimentFacts f = good_run("planar_dnl_case1", "planar", "dnl_pid");
  f.free_max_position_error_m = 5e-4;  // 50 times the thesis' 1e-5 m
  const std::vector<Claim> cs = puma::claims::evaluate_claims({f});
  EXPECT_TRUE(does_not_hold_saying(claim(cs, "1a"), {"worse than the thesis' order"}));
}

TEST(Claims, FreePhaseClaimsApplyToTheExactModelPlanarRunOnly) {
  ExperimentFacts f = good_run("planar_dnl_case2", "planar", "dnl_pid");
  f.model_error_kind = "scaled";
  f.model_error_percent = 100;
  f.free_max_position_error_m = 5e-4;
  EXPECT_EQ(claim(puma::claims::evaluate_claims({f}), "1a").verdict, Verdict::not_measured);
}

TEST(Claims, ARunDivergedInContactIsNotEvaluableInContactButItsFreePhaseIs) {
  ExperimentFacts f = good_run("sphere_dnl_case1", "sphere", "dnl_pid");
  f.status = "diverged";
  f.reached_s = 4.3;
  f.message = "diverged at t = 4.3 s: penetration delta (m) = 0.05 (bound 0.05)";
  f.settled_rms_force_error_N = 12;  // up to the divergence: would fail if it were judged
  const std::vector<Claim> cs = puma::claims::evaluate_claims({f});
  for (const char* id : {"3a", "3b", "3c", "5", "6"}) {
    EXPECT_EQ(claim(cs, id).verdict, Verdict::not_evaluable) << id;
    EXPECT_EQ(std::string(puma::claims::to_string(claim(cs, id).verdict)),
              "not evaluable (run diverged)");
    EXPECT_NE(claim(cs, id).explanation.find("penetration"), std::string::npos)
        << id << ": " << claim(cs, id).explanation;
  }
  EXPECT_EQ(claim(cs, "4").verdict, Verdict::holds);  // the onset came before the divergence
  EXPECT_TRUE(does_not_hold_saying(claim(cs, "11"), {"diverged at t = 4.3 s"}));
}

TEST(Claims, ARunDivergedInTheFreePhaseIsNotEvaluableThere) {
  ExperimentFacts f = good_run("planar_dnl_case1", "planar", "dnl_pid");
  f.status = "diverged";
  f.reached_s = 1.0;
  f.message = "diverged at t = 1 s: joint speed";
  f.onset_time_s = -1;
  const std::vector<Claim> cs = puma::claims::evaluate_claims({f});
  EXPECT_EQ(claim(cs, "1a").verdict, Verdict::not_evaluable);
  EXPECT_EQ(claim(cs, "4").verdict, Verdict::not_evaluable);
}

TEST(Claims, ForceTrackedWithinFivePercentOfTheDesiredForce) {
  ExperimentFacts f = good_run("planar_dnl_case1", "planar", "dnl_pid");
  f.F_desired_N = 10;
  f.settled_rms_force_error_N = 0.49;
  EXPECT_EQ(claim(puma::claims::evaluate_claims({f}), "3a").verdict, Verdict::holds);
  f.settled_rms_force_error_N = 0.51;
  EXPECT_EQ(claim(puma::claims::evaluate_claims({f}), "3a").verdict, Verdict::does_not_hold);
}

TEST(Claims, ACompletedRunThatNeverTouchesFailsTheContactClaims) {
  ExperimentFacts f = good_run("planar_dnl_case1", "planar", "dnl_pid");
  f.onset_time_s = -1;
  f.settled_samples = 0;
  const std::vector<Claim> cs = puma::claims::evaluate_claims({f});
  EXPECT_EQ(claim(cs, "3a").verdict, Verdict::does_not_hold);
  EXPECT_TRUE(does_not_hold_saying(claim(cs, "4"), {"never reached"}));
}

TEST(Claims, AFastOnsetDoesNotHoldAndReportsTheGap) {
  ExperimentFacts f = good_run("planar_dnl_case2", "planar", "dnl_pid");
  f.onset_normal_speed_m_s = 0.2;  // faster than the 5 % of 0.14 m/s
  f.gap_at_contact_mode_start_m = 1.2e-4;
  const std::vector<Claim> cs = puma::claims::evaluate_claims({f});
  EXPECT_TRUE(does_not_hold_saying(claim(cs, "4"), {"0.12 mm"}));
}

TEST(Claims, TorqueAboveItsLimitDoesNotHold) {
  ExperimentFacts f = good_run("planar_dnl_case1", "planar", "dnl_pid");
  f.max_torque_ratio = 4.5;
  f.max_torque_joint = 3;
  f.max_torque_time_s = 3.0;  // at the switch, before the onset at 3.0
  const std::vector<Claim> cs = puma::claims::evaluate_claims({f});
  EXPECT_TRUE(does_not_hold_saying(claim(cs, "5"), {"tau_3", "switch to the hybrid law"}));
}

TEST(Claims, DnlMorePreciseWithAnExactModelNeedsBothPhases) {
  ExperimentFacts d = good_run("planar_dnl_case1", "planar", "dnl_pid");
  ExperimentFacts p = good_run("planar_passive_case1", "planar", "passive_pid");
  d.free_max_position_error_m = 1e-5;
  p.free_max_position_error_m = 3e-5;
  d.settled_max_tangential_error_m = 1e-4;
  p.settled_max_tangential_error_m = 2e-4;
  EXPECT_EQ(claim(puma::claims::evaluate_claims({d, p}), "7a").verdict, Verdict::holds);
  p.settled_max_tangential_error_m = 0.5e-4;  // Passive better in contact
  const std::vector<Claim> cs = puma::claims::evaluate_claims({d, p});
  EXPECT_TRUE(does_not_hold_saying(claim(cs, "7a"), {"Passive is the more precise"}));
  // The runs pair by case: a 100 % model-error pair belongs to 7b, not 7a.
  d.model_error_kind = p.model_error_kind = "scaled";
  d.model_error_percent = p.model_error_percent = 100;
  const std::vector<Claim> cs100 = puma::claims::evaluate_claims({d, p});
  EXPECT_EQ(claim(cs100, "7a").verdict, Verdict::not_measured);
  EXPECT_EQ(claim(cs100, "7b").evaluations.size(), 1u);
}

TEST(Claims, ThreeDLessPreciseThanPlanarComparesTheSameControllerAndCase) {
  ExperimentFacts pl = good_run("planar_passive_case1", "planar", "passive_pid");
  ExperimentFacts sp = good_run("sphere_passive_case1", "sphere", "passive_pid");
  sp.free_max_position_error_m = 2 * pl.free_max_position_error_m;
  sp.settled_max_tangential_error_m = 2 * pl.settled_max_tangential_error_m;
  ExperimentFacts other =
      good_run("sphere_dnl_case1", "sphere", "dnl_pid");  // no planar DNL: unpaired
  const std::vector<Claim> cs = puma::claims::evaluate_claims({pl, sp, other});
  const Claim& c = claim(cs, "8");
  ASSERT_EQ(c.evaluations.size(), 1u);
  EXPECT_EQ(c.evaluations[0].subject, "planar_passive_case1 vs sphere_passive_case1");
  EXPECT_EQ(c.verdict, Verdict::holds);
}

// Rows of a planar run in contact from t = 3 s, 1 ms apart, with |F - F^d| = `high` N over
// [t_high_from, t_high_to) and 0.01 N elsewhere.
std::vector<puma::ExperimentRow> contact_rows(double t_end, double high, double t_high_from,
                                              double t_high_to) {
  std::vector<puma::ExperimentRow> rows;
  for (int k = 0; k <= static_cast<int>(std::lround(t_end * 1000)); ++k) {
    puma::ExperimentRow r;
    r.t_s = k * 1e-3;
    r.mode = r.t_s < 3.0 ? puma::ControlMode::free_motion : puma::ControlMode::contact;
    r.in_contact = r.mode == puma::ControlMode::contact;
    r.q_rad.setZero();
    r.qd_rad_s.setZero();
    r.tau_N_m.setZero();
    r.tau_N_m(1) = (r.t_s >= 3.0 && r.t_s < 3.0095) ? 300.0 : 10.0;  // 10 ms over a 100 N m limit
    r.p_m.setZero();
    r.pd_m = Eigen::Vector3d(std::min(r.t_s, 3.0) * 0.1, 0, 0);  // 0.1 m/s in the free phase
    r.e_base_m.setZero();
    r.e_base_rot_rad.setZero();
    r.e_compliance_m = Eigen::Vector3d(2e-4, 0, 5e-3);
    r.e_orientation_rad.setZero();
    r.desired_force_N = r.in_contact ? 10.0 : 0.0;
    const bool is_high = r.t_s >= t_high_from && r.t_s < t_high_to;
    r.measured_force_N = r.in_contact ? 10.0 + (is_high ? high : 0.01) : 0.0;
    r.force_compliance_N.setZero();
    r.moment_compliance_N_m.setZero();
    r.penetration_m = r.in_contact ? 5e-3 : -1e-3;
    rows.push_back(r);
  }
  return rows;
}

puma::ExperimentSummary contact_summary(double t_end) {
  puma::ExperimentSummary s;
  s.name = "planar_dnl_case2";
  s.simulation.status = puma::SimulationStatus::completed;
  s.simulation.end_time_s = t_end;
  s.free_motion.present = s.contact.present = true;
  s.contact_onset_time_s = 3.0;
  s.contact_onset_normal_speed_m_s = 1e-3;
  return s;
}

puma::Scenario disturbed_scenario(double t_end) {
  puma::Scenario sc = puma::default_scenario(puma::TaskKind::planar, "dnl_pid");
  sc.name = "planar_dnl_case2";
  sc.environment.disturbance = {5.0, 1.0, 5.0};  // 5 N from t = 5 s for 1 s
  sc.simulation.end_time_s = t_end;
  return sc;
}

TEST(ExtractFacts, RecoveryIsTheTimeBackInsideTheForceBand) {
  const puma::JointVector limits = puma::JointVector::Constant(100);
  const ExperimentFacts f = puma::claims::extract_facts(
      disturbed_scenario(8), limits, contact_summary(8), contact_rows(8, 2.0, 4.9995, 5.1995));
  ASSERT_EQ(f.events.size(), 2u);
  EXPECT_EQ(f.events[0].kind, "disturbance on");
  EXPECT_DOUBLE_EQ(f.events[0].t_s, 5.0);
  EXPECT_DOUBLE_EQ(f.events[0].window_end_s, 6.0);
  EXPECT_NEAR(f.events[0].recovery_s, 0.2, 1e-9);
  EXPECT_NEAR(f.events[0].peak_force_error_N, 2.0, 1e-9);
  EXPECT_NEAR(f.events[0].baseline_max_force_error_N, 0.01, 1e-9);
  EXPECT_EQ(f.events[1].recovery_s, 0.0);
  EXPECT_EQ(claim(puma::claims::evaluate_claims({f}), "9").verdict, Verdict::holds);
}

TEST(ExtractFacts, ASlowRecoveryFailsTheDisturbanceClaim) {
  const puma::JointVector limits = puma::JointVector::Constant(100);
  const ExperimentFacts f = puma::claims::extract_facts(
      disturbed_scenario(8), limits, contact_summary(8), contact_rows(8, 2.0, 4.9995, 5.6995));
  EXPECT_NEAR(f.events[0].recovery_s, 0.7, 1e-9);
  const std::vector<Claim> cs = puma::claims::evaluate_claims({f});
  EXPECT_TRUE(does_not_hold_saying(claim(cs, "9"), {"0.7 s"}));
}

TEST(ExtractFacts, TorqueTimeOverTheLimitAndFreePhaseSpeed) {
  const puma::JointVector limits = puma::JointVector::Constant(100);
  const ExperimentFacts f = puma::claims::extract_facts(
      disturbed_scenario(8), limits, contact_summary(8), contact_rows(8, 0.0, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(f.max_torque_ratio, 3.0);
  EXPECT_EQ(f.max_torque_joint, 2);
  EXPECT_NEAR(f.time_over_torque_limit_s, 0.010, 1e-9);
  EXPECT_NEAR(f.free_peak_desired_speed_m_s, 0.1, 1e-9);
  EXPECT_NEAR(f.settled_max_tangential_error_m, 2e-4,
              1e-15);  // x_c only: z_c (5 mm) is the force direction
  EXPECT_NEAR(f.gap_at_contact_mode_start_m, -5e-3, 1e-15);
  EXPECT_NEAR(f.settled_from_s, 3.5, 1e-12);
}

TEST(ExtractFacts, ADivergedRunMakesTheDisturbanceNotEvaluable) {
  const puma::JointVector limits = puma::JointVector::Constant(100);
  puma::ExperimentSummary s = contact_summary(4.0);
  s.simulation.status = puma::SimulationStatus::diverged;
  s.simulation.message = "diverged at t = 4 s: penetration delta (m) = 0.05 (bound 0.05)";
  const ExperimentFacts f =
      puma::claims::extract_facts(disturbed_scenario(8), limits, s, contact_rows(4.0, 0, 0, 0));
  EXPECT_EQ(f.status, "diverged");
  EXPECT_EQ(claim(puma::claims::evaluate_claims({f}), "9").verdict, Verdict::not_evaluable);
}

TEST(Report, JsonNamesEveryClaimAndMarkdownEscapesPipes) {
  const ExperimentFacts f = good_run("planar_dnl_case1", "planar", "dnl_pid");
  const puma::claims::Criteria c;
  const puma::claims::ClaimsTable t = puma::claims::evaluate_claims_table({f}, {}, c);
  const nlohmann::json j = nlohmann::json::parse(puma::claims::claims_json(t, c));
  EXPECT_EQ(j["format"], "puma560-thesis-claims/2");
  ASSERT_EQ(j["claims"].size(), t.claims.size());
  EXPECT_EQ(j["claims"][0]["id"], "1a");
  EXPECT_EQ(j["claims"][0]["reference"]["verdict"], "holds");
  EXPECT_EQ(j["experiments"][0]["name"], "planar_dnl_case1");
  const std::string md = puma::claims::claims_markdown(t, c);
  EXPECT_NE(md.find("| claim | thesis value | reference configuration | stress variants |"),
            std::string::npos);
  EXPECT_NE(md.find("max \\|tau_j\\| / limit_j"),
            std::string::npos);  // a |x| inside a cell does not split it
}

}  // namespace
