// Issue 17: the reference sphere scenarios (scenarios/sphere_*.json) keep the force-loop mobility
// of the thesis' Euclidean (S J_c)^+ DNL law positive with the stated margin
// (sphere_placement.hpp: mu >= 0.2 J_n A^-1 J_n^T and >= 1.0e-2 /kg) at every sample of their
// desired contact path, the contact point included, on the IK branch the simulation follows;
// the old placement (scenarios/variants/*_old_placement.json) does not (mu < 0 at the contact
// point). mu is computed here without the library's formula: by the constrained solve of
// proofs/hybrid_control.md section 7 (A dq_dd = J_n^T + A B^T lambda, B dq_dd = 0) as a KKT system.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "puma560/control/task_coordinates.hpp"
#include "puma560/control/task_reference.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/experiment/experiment.hpp"
#include "puma560/scenario/scenario.hpp"
#include "puma560/sim/plant.hpp"
#include "puma560/trajectory/reachability.hpp"
#include "sphere_placement.hpp"

namespace puma::normal_mobility {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(PUMA_SOURCE_DIR) / "scenarios";

struct PathSample {
  double t_s = 0, mu_per_kg = 0, unconstrained_per_kg = 0;
};

// Normal acceleration per unit force command with the Euclidean law's reaction A B^T lambda.
PathSample constrained(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Jc, int normal_row,
                       double t) {
  const Eigen::Index n = A.rows();
  Eigen::MatrixXd B(n - 1, n);
  for (Eigen::Index i = 0, r = 0; i < n; ++i)
    if (i != normal_row) B.row(r++) = Jc.row(i);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2 * n - 1, 2 * n - 1);
  K.topLeftCorner(n, n) = A;
  K.topRightCorner(n, n - 1) = -(B * A).transpose();
  K.bottomLeftCorner(n - 1, n) = B;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * n - 1);
  rhs.head(n) = Jc.row(normal_row).transpose();
  const Eigen::VectorXd x = K.fullPivLu().solve(rhs);
  const Eigen::VectorXd free = A.fullPivLu().solve(rhs.head(n));
  return {t, Jc.row(normal_row).dot(x.head(n)), Jc.row(normal_row).dot(free)};
}

// Every contact-mode sample (t >= T1) of the scenario's desired path at 0.01 s, on the IK
// continuation of `puma sim --check` / make_experiment.
std::vector<PathSample> contact_path(const std::string& stem) {
  const Scenario s = load_scenario_file((kScenarios / (stem + ".json")).string());
  const Model model = scenario_model(s, kScenarios.string());
  SphereTaskParameters p = std::get<SphereTaskParameters>(s.task);
  p.tool_length_m = s.tool_length_m;
  const SphereTrajectory traj = make_sphere_trajectory(p);
  const SphereTaskReference reference(traj);
  DynamicModel dm = dynamic_model(model);
  dm.kinematics = kinematic_parameters(model, p.tool_length_m);
  EXPECT_TRUE(dm.options.include_rotor_inertia);
  std::vector<PathSample> out;
  ReachabilityOptions ro;
  ro.on_sample = [&](double t, const TaskSample&, const JointVector& q) {
    if (t < traj.contact_time_s) return;
    const TaskCoordinates c = task_coordinates(dm.kinematics, kAllJoints, ControlSpace::spatial,
                                               reference.sample(t), q, JointVector::Zero(), false);
    out.push_back(constrained(joint_space_inertia(dm, q), c.P * c.J, c.normal_row, t));
  };
  const ReachabilityReport r = check_reachability(
      dm.kinematics, [&](double t) { return sphere_task_sample(traj, t); }, 0.0, traj.end_time_s,
      ro);
  EXPECT_TRUE(r.reachable) << to_string(r);
  EXPECT_TRUE(meets(r)) << to_string(r);
  EXPECT_NEAR(out.front().t_s, traj.contact_time_s, 1e-12);  // the contact point is included
  EXPECT_NEAR(out.back().t_s, traj.end_time_s, 1e-12);
  return out;
}

TEST(ReferenceSpheres, EuclideanMobilityStaysAboveTheMarginAlongTheWholeContactPath) {
  const PlacementCriteria criteria;
  for (const char* stem :
       {"sphere_dnl_case1", "sphere_dnl_case2", "sphere_passive_case1", "sphere_passive_case2"}) {
    SCOPED_TRACE(stem);
    const std::vector<PathSample> path = contact_path(stem);
    EXPECT_GE(path.size(), 601u);  // 6 s of path at 0.01 s
    for (const PathSample& s : path) {
      ASSERT_GE(s.mu_per_kg, criteria.min_mu_per_kg) << "t = " << s.t_s;
      ASSERT_GE(s.mu_per_kg, criteria.min_ratio * s.unconstrained_per_kg) << "t = " << s.t_s;
    }
  }
}

TEST(ReferenceSpheres, OldPlacementVariantsHaveANegativeMobilityAtTheContactPoint) {
  for (const char* stem :
       {"variants/sphere_dnl_case1_old_placement", "variants/sphere_dnl_case2_old_placement",
        "variants/sphere_dnl_case1_inertia_weighted"}) {
    SCOPED_TRACE(stem);
    const std::vector<PathSample> path = contact_path(stem);
    EXPECT_LT(path.front().mu_per_kg, 0);
    EXPECT_GT(path.front().unconstrained_per_kg, 0.05);  // proofs section 7: 0.109 /kg
  }
}

// The library's path evaluation agrees with the independent solve above.
TEST(ReferenceSpheres, LibraryPathMobilityAgreesWithTheConstrainedSolve) {
  const Scenario s = load_scenario_file((kScenarios / "sphere_dnl_case1.json").string());
  SphereTaskParameters p = std::get<SphereTaskParameters>(s.task);
  p.tool_length_m = s.tool_length_m;
  const SpherePathMobility m = sphere_path_mobility(scenario_model(s), p, 0.01);
  const std::vector<PathSample> path = contact_path("sphere_dnl_case1");
  double min_mu = 1e300;
  for (const PathSample& x : path) min_mu = std::min(min_mu, x.mu_per_kg);
  EXPECT_EQ(m.contact_samples, static_cast<int>(path.size()));
  EXPECT_NEAR(m.min_mu_per_kg, min_mu, 1e-9 * std::abs(min_mu));
  EXPECT_NEAR(m.at_contact_point.euclidean_per_kg, path.front().mu_per_kg,
              1e-9 * path.front().unconstrained_per_kg);
  EXPECT_TRUE(meets(m, PlacementCriteria{}));
}

// What the margin is for: the thesis' Euclidean DNL law on the reference placement runs through
// the 2.5 s after the touch in which it diverges at the old placement (4.29 s, penetration
// bound; HybridControl.InertiaWeightedInverseRestoresThe3dDnlForceLoop) and tracks the force.
TEST(ReferenceSpheres, DnlCase1RunsPastWhereTheOldPlacementDiverged) {
  Scenario s = load_scenario_file((kScenarios / "sphere_dnl_case1.json").string());
  ASSERT_EQ(s.controller.pseudo_inverse, PseudoInverse::euclidean);
  s.simulation.end_time_s = 4.5;
  const ExperimentResult r = run_experiment(make_experiment(s, kScenarios.string()));
  ASSERT_EQ(r.summary.simulation.status, SimulationStatus::completed)
      << r.summary.simulation.message;
  EXPECT_LT(r.summary.contact.settled_max_force_error_N, 0.5);
  EXPECT_LT(r.summary.contact.settled_max_abs_compliance_error_m.head<2>().maxCoeff(), 1e-4);
  EXPECT_EQ(r.summary.contact_releases, 0);
}

// Placing the base task at its own sphere and contact point gives the base task back: the
// approach is carried rigidly with the contact frame.
TEST(SpherePlacement, PlacingTheBaseAtItsOwnContactPointReproducesIt) {
  const SphereTaskParameters base = old_sphere_task();
  const SphereTaskParameters p =
      placed_sphere_task(base, SpherePlacement{.centre_0_m = base.sphere_centre_0_m,
                                               .radius_m = base.sphere_radius_m,
                                               .u_start_rad = base.u_start_rad,
                                               .v_start_rad = base.v_start_rad});
  EXPECT_LT((p.approach_start_0_m - base.approach_start_0_m).norm(), 1e-14);
  const Eigen::Matrix3d R = make_sphere_trajectory(p).R_start_0;
  const Eigen::Matrix3d R0 = make_sphere_trajectory(base).R_start_0;
  EXPECT_LT((R - R0).norm(), 1e-13);
  EXPECT_NEAR(p.u_end_rad, base.u_end_rad, 1e-15);
  EXPECT_NEAR(p.v_end_rad, base.v_end_rad, 1e-15);
  // Moved elsewhere, the start keeps its offset and relative rotation in the contact frame.
  const SphereTaskParameters q =
      placed_sphere_task(base, SpherePlacement{.centre_0_m = Eigen::Vector3d(0.4, 0.6, 0.4),
                                               .radius_m = 0.12,
                                               .u_start_rad = 1.6,
                                               .v_start_rad = 4.1});
  const SphereTrajectory tb = make_sphere_trajectory(base), tq = make_sphere_trajectory(q);
  EXPECT_LT((tq.R_contact_0.transpose() * (tq.p_start_0_m - tq.p_contact_0_m) -
             tb.R_contact_0.transpose() * (tb.p_start_0_m - tb.p_contact_0_m))
                .norm(),
            1e-14);
  EXPECT_NEAR(tq.approach_angle_rad, tb.approach_angle_rad, 1e-12);
}

// The library default (and so the reference scenarios, ScenarioFiles.TaskGeometryIs...) is the
// old task placed at the chosen sphere: centre (0.39, 0.64, 0.39) m, rho 0.14 m, u0 95 deg,
// v0 232 deg (normal_mobility --place-sphere, seed 1).
TEST(SpherePlacement, LibraryDefaultIsTheOldTaskPlacedAtTheChosenSphere) {
  constexpr double kDeg = 3.14159265358979323846 / 180;
  const SphereTaskParameters p = placed_sphere_task(
      old_sphere_task(), SpherePlacement{.centre_0_m = Eigen::Vector3d(0.39, 0.64, 0.39),
                                         .radius_m = 0.14,
                                         .u_start_rad = 95 * kDeg,
                                         .v_start_rad = 232 * kDeg});
  const SphereTaskParameters d;
  EXPECT_LT((p.approach_start_0_m - d.approach_start_0_m).norm(), 1e-14);
  EXPECT_NEAR(p.approach_start_orientation.alpha_rad, d.approach_start_orientation.alpha_rad,
              1e-13);
  EXPECT_NEAR(p.approach_start_orientation.beta_rad, d.approach_start_orientation.beta_rad, 1e-13);
  EXPECT_NEAR(p.approach_start_orientation.gamma_rad, d.approach_start_orientation.gamma_rad,
              1e-13);
  EXPECT_NEAR(p.u_end_rad, d.u_end_rad, 1e-14);
  EXPECT_NEAR(p.v_end_rad, d.v_end_rad, 1e-14);
  EXPECT_EQ(p.sphere_centre_0_m, d.sphere_centre_0_m);
  EXPECT_EQ(p.sphere_radius_m, d.sphere_radius_m);
}

TEST(SpherePlacement, SearchDoesNotDependOnTheThreadCountAndMeetsItsCriterion) {
  PlacementSearchOptions o;
  o.candidates = 300;
  o.finalists = 3;
  o.threads = 1;
  const SphereTaskParameters base = old_sphere_task();
  const PlacementSearch a = place_sphere(default_model(), base, o);
  o.threads = 3;
  const PlacementSearch b = place_sphere(default_model(), base, o);
  ASSERT_EQ(a.found, b.found);
  EXPECT_EQ(a.screened_pass, b.screened_pass);
  ASSERT_TRUE(a.found);  // seed 1: 4 of the 300 pass the screening
  EXPECT_EQ(a.best.index, b.best.index);
  EXPECT_EQ(a.best.path.min_mu_per_kg, b.best.path.min_mu_per_kg);
  EXPECT_TRUE(meets(a.best.path, o.criteria));
  EXPECT_GE(placement_margin(a.best.path, o.criteria), 1.0);
  // The old placement does not meet it.
  EXPECT_FALSE(meets(sphere_path_mobility(default_model(), base), o.criteria));
}

}  // namespace
}  // namespace puma::normal_mobility
