// The robot linearisation and the sweep under the three sensor readings, against the simulator:
// the closed loop of the assembled model (assemble_force_loop) equals lib/puma560/sim's own
// closed-loop linearisation (lib/puma560/sim/closed_loop_linearisation.hpp) for the readings of the
// state, and, for the (1.85) reading of a moving mass, the central-difference Jacobian of the
// closed loop with the sensor's algebraic loop solved the way lib/puma560/sim solves it, and a full
// simulator run from the equilibrium. The reading analysed is the one the scenario sets (Scenario
// structs and a temporary scenario folder).
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include "linear_loop.hpp"
#include "puma560/scenario/scenario.hpp"
#include "puma560/sim/closed_loop_linearisation.hpp"
#include "puma560/sim/simulate.hpp"
#include "robot_linearisation.hpp"
#include "sensor_reading.hpp"
#include "support/run_program.hpp"
#include "sweep.hpp"

using namespace puma;
using namespace puma::gain_margins;
using puma::testing::run_program;
using puma::testing::slurp;
using puma::testing::TempDir;

namespace {

std::string scenario_path(const std::string& name) {
  return std::string(PUMA_SOURCE_DIR) + "/scenarios/" + name;
}

Experiment planar_dnl(SensorReading r) {
  Scenario sc = load_scenario_file(scenario_path("planar_dnl_case1.json"));
  sc.environment = with_reading(sc.environment, r);
  return make_experiment(sc);
}

// The closed-loop rates (q_dot, q_dd, z') on the free joints with the (1.85) reading solved as
// lib/puma560/sim's close_sensor_loop does: the law is affine in the reading, so two evaluations of
// F -> f_m(Gamma(F)) - F give the fixed point.
Eigen::VectorXd rates_with_sensor_loop(const OperatingSetup& s, const Eigen::VectorXd& x) {
  const auto& free = s.plant.free_joints;
  const auto n = static_cast<Eigen::Index>(free.size());
  JointVector q = s.q_guess_rad, qd = JointVector::Zero();
  for (Eigen::Index r = 0; r < n; ++r) {
    q(free[static_cast<std::size_t>(r)]) = x(r);
    qd(free[static_cast<std::size_t>(r)]) = x(n + r);
  }
  const double z = x(2 * n);
  const ContactGeometry geo = contact_geometry(s.plant, q, qd);
  ControllerInput in;
  in.t_s = s.t0_s;
  in.q_rad = q;
  in.qd_rad_s = qd;
  in.in_contact = true;
  in.outward_normal_0 = geo.pen.outward_normal_0;
  in.penetration_m = geo.pen.delta_m;
  in.penetration_rate_m_s = geo.pen.delta_dot_m_s;
  in.state = std::span<const double>(&z, 1);
  PlantRates pr;
  auto residual = [&](double F) {
    in.measured_force_N = F;
    in.measured_wrench_0E.setZero();
    in.measured_wrench_0E.head<3>() = -F * geo.pen.outward_normal_0;
    pr = plant_rates(s.plant, s.t0_s, q, qd, geo, geo.pen.delta_m, geo.pen.delta_dot_m_s, true,
                     s.controller->torque(in));
    return sensed_force_N(s.plant, s.t0_s, geo, true, pr.contact_force_N) - F;
  };
  const double F0 = measured_force_N(s.plant, s.t0_s, geo, true);
  const double h0 = residual(F0), h1 = residual(F0 + 1);
  const double F = F0 - h0 / (h1 - h0);
  EXPECT_LT(std::abs(residual(F)), 1e-9 * std::max(1.0, std::abs(F)));
  Eigen::VectorXd out(2 * n + 1);
  for (Eigen::Index r = 0; r < n; ++r) {
    out(r) = x(n + r);
    out(n + r) = pr.qdd_rad_s2(free[static_cast<std::size_t>(r)]);
  }
  std::vector<double> rate(1, 0.0);
  s.controller->state_rate(in, rate);
  out(2 * n) = rate[0];
  return out;
}

Eigen::MatrixXd jacobian_with_sensor_loop(const OperatingSetup& s, const Eigen::VectorXd& x0) {
  const Eigen::Index N = x0.size();
  Eigen::MatrixXd A(N, N);
  for (Eigen::Index j = 0; j < N; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(x0(j)));
    Eigen::VectorXd xp = x0, xm = x0;
    xp(j) += h;
    xm(j) -= h;
    A.col(j) = (rates_with_sensor_loop(s, xp) - rates_with_sensor_loop(s, xm)) / (2 * h);
  }
  return A;
}

Eigen::VectorXd equilibrium_state(const OperatingSetup& s, const RobotLinearisation& L) {
  const auto& free = s.plant.free_joints;
  const auto n = static_cast<Eigen::Index>(free.size());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * n + 1);
  for (Eigen::Index r = 0; r < n; ++r)
    x(r) = L.equilibrium.q_rad(free[static_cast<std::size_t>(r)]);
  x(2 * n) = L.equilibrium.z_N_s;
  return x;
}

double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / b.norm();
}

// The controller started from the equilibrium's force integral plus a kick.
class StartedController final : public Controller {
 public:
  StartedController(const Controller& c, double z0) : c_(c), z0_(z0) {}
  int state_size() const override { return 1; }
  std::vector<double> initial_state() const override { return {z0_}; }
  JointVector torque(const ControllerInput& in) const override { return c_.torque(in); }
  void state_rate(const ControllerInput& in, std::span<double> rate) const override {
    c_.state_rate(in, rate);
  }

 private:
  const Controller& c_;
  double z0_;
};

}  // namespace

// For the readings of the state (rigid surface, moving mass read as k_e delta) the assembled
// model's closed loop is lib/puma560/sim's linearisation of the closed loop; for (1.85) it is the
// closed loop with the sensor loop solved (lib/puma560/sim's closed_loop_linearisation reads k_e
// delta and does not apply). The readings give three different loops, and only (1.85) has a reading
// that depends on the torque.
TEST(RobotSensorReadings, ClosedLoopIsTheSimulatorsUnderEachReading) {
  std::vector<Eigen::MatrixXd> closed;
  for (SensorReading r : kAllSensorReadings) {
    SCOPED_TRACE(to_string(r));
    const Experiment e = planar_dnl(r);
    const double t0 = task_point_time_s(e, 0);
    const OperatingSetup s = make_operating_setup(e, t0, 2000, ForceLoopGains{}, e.estimate);
    const RobotLinearisation L = linearise(s);
    EXPECT_EQ(L.reading, r);
    EXPECT_NEAR(L.equilibrium.force_N, 10, 1e-8);
    const Eigen::MatrixXd A = closed_loop_matrix(continuous_open_loop(L.loop));
    Eigen::MatrixXd oracle;
    if (r == SensorReading::moving_mass_interaction) {
      EXPECT_GT(L.reading_per_torque.norm(), 1e-3);
      EXPECT_LT(L.loop.d_u, -0.1);  // -K_f dF/du: the reading's feedthrough
      oracle = jacobian_with_sensor_loop(s, equilibrium_state(s, L));
    } else {
      EXPECT_EQ(L.reading_per_torque.norm(), 0);
      EXPECT_EQ(L.loop.d_u, 0);
      const ClosedLoopLinearisation C =
          linearise_closed_loop(s.plant, *s.controller, s.t0_s, L.equilibrium.q_rad,
                                JointVector::Zero(), {L.equilibrium.z_N_s}, true);
      oracle = C.A;
    }
    EXPECT_LT(relative_difference(A, oracle), 1e-7) << "\n" << A << "\n\n" << oracle;
    closed.push_back(A);
  }
  EXPECT_GT(relative_difference(closed[0], closed[1]), 1e-4);
  EXPECT_GT(relative_difference(closed[2], closed[1]), 1e-4);
}

// The (1.85) model against lib/puma560/sim itself: the robot started at the equilibrium with the
// force integral kicked, simulated (the sensor's loop solved exactly at every evaluation), follows
// the linear model's prediction of the reading.
TEST(RobotSensorReadings, InteractionReadingModelPredictsTheSimulatedForce) {
  const Experiment e = planar_dnl(SensorReading::moving_mass_interaction);
  const double t0 = task_point_time_s(e, 0);
  const OperatingSetup s = make_operating_setup(e, t0, 2000, ForceLoopGains{}, e.estimate);
  const RobotLinearisation L = linearise(s);
  const double dz = 1e-3;  // a 0.1 N step of the force command
  const StartedController ctl(*s.controller, L.equilibrium.z_N_s + dz);
  InitialState x0;
  x0.q_rad = L.equilibrium.q_rad;
  SimulationOptions so;
  so.end_time_s = 0.1;
  so.step_s = 1e-4;
  so.log_interval_s = 1e-3;
  const SimulationResult sim = simulate(s.plant, ctl, x0, so);
  ASSERT_EQ(sim.summary.status, SimulationStatus::completed) << sim.summary.message;
  const OpenLoop l = continuous_open_loop(L.loop);
  const Eigen::MatrixXd A = closed_loop_matrix(l);
  const auto N = static_cast<Eigen::Index>(A.rows());
  Eigen::VectorXd X0 = Eigen::VectorXd::Zero(N);
  X0(N - 1) = dz;
  double peak = 0, worst = 0;
  for (const TraceSample& ts : sim.trace) {
    const Eigen::VectorXd X = (A * ts.t_s).exp() * X0;
    const double u = (l.C.dot(X)) / (1 - l.D);  // the bracket's deviation
    // F = G_x x + g_u u with G_x = -C_z, g_u = -d_z.
    const double F = -(L.loop.C_z.dot(X.head(N - 1)) + L.loop.d_z * u);
    const double simulated = ts.measured_force_N - 10;
    peak = std::max(peak, std::abs(F));
    worst = std::max(worst, std::abs(simulated - F));
  }
  EXPECT_GT(peak, 5e-4);  // K_fi dz / K_f = 1 mN quasi-static
  EXPECT_LT(worst, 1e-4 * peak) << "peak " << peak;
}

// The sweep's case analyses the reading of the scenario it is given (Scenario structs): the
// point mass's polynomial is that reading's, and so is the full model.
TEST(RobotSensorReadings, CaseAnalysesTheScenariosReading) {
  SweepSettings st;
  st.sample_periods_s = {};
  for (SensorReading r : kAllSensorReadings) {
    SCOPED_TRACE(to_string(r));
    const Experiment e = planar_dnl(r);
    const CaseResult c = analyse_case(e, st, {}, 0, 0);
    ASSERT_TRUE(c.equilibrium_found) << c.failure;
    EXPECT_EQ(c.reading, r);
    ASSERT_FALSE(c.reduced.empty());
    for (const ReducedModel& m : c.reduced) {
      EXPECT_EQ(m.reading, r);
      const double a0 = r == SensorReading::rigid_surface             ? m.mass_kg
                        : r == SensorReading::moving_mass_penetration ? m.mass_kg + 0.3
                                                                      : m.mass_kg + 100 * 0.3;
      EXPECT_NEAR(m.polynomial.front(), a0, 1e-12 * a0);
    }
    const RobotLinearisation L =
        linearise(make_operating_setup(e, c.t0_s, 2000, ForceLoopGains{}, e.estimate));
    const Stability direct = stability(continuous_open_loop(L.loop));
    EXPECT_NEAR(c.loops.front().stability.growth_rate_s, direct.growth_rate_s, 1e-9);
  }
}

// The program reads the environment block of the scenario files: a folder whose planar and
// sphere DNL files say "rigid_surface" is analysed as the rigid surface, and the side-by-side
// comparison holds all three readings with the scenario's flagged.
TEST(RobotSensorReadings, ProgramFollowsTheEnvironmentOfTheScenarioFiles) {
  TempDir d;
  const std::filesystem::path in = d.path() / "scenarios", out = d.path() / "out";
  std::filesystem::create_directories(in);
  // The quick run's cases: two reference runs and the old-placement 3-D DNL variant (the
  // unstable case it keeps).
  std::filesystem::create_directories(in / "variants");
  for (const char* name : {"planar_dnl_case1.json", "sphere_dnl_case1.json",
                           "variants/sphere_dnl_case1_old_placement.json"}) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(slurp(scenario_path(name)));
    j["environment"]["dynamics"] = "rigid_surface";
    j["environment"]["sensor"] = "penetration";
    std::ofstream(in / name) << j.dump(2);
  }
  const auto r = run_program(GAIN_MARGINS_BINARY, {"--quick", "--no-sim", "--scenarios",
                                                   in.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(out / "gain_margins.json"));
  ASSERT_EQ(j["cases"].size(), 2u);
  for (const auto& c : j["cases"]) {
    EXPECT_EQ(c["sensor_reading"], "rigid_surface");
    EXPECT_TRUE(c["scenario_reading"].get<bool>());
    for (const auto& m : c["reduced_point_mass"]) {
      EXPECT_EQ(m["sensor_reading"], "rigid_surface");
      EXPECT_NEAR(m["polynomial_s3_s2_s1_s0"][0].get<double>(), m["mass_kg"].get<double>(),
                  1e-12 * std::abs(m["mass_kg"].get<double>()));
    }
  }
  const auto& cmp = j["sensor_reading_comparison"];
  ASSERT_EQ(cmp.size(), 6u);
  const char* names[] = {"rigid_surface", "moving_mass_penetration",
                         "moving_mass_interaction_force"};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(cmp[i]["sensor_reading"], names[i % 3]) << i;
    EXPECT_EQ(cmp[i]["scenario_reading"].get<bool>(), i % 3 == 0) << i;
  }
  // The scenario's own reading in the comparison is its case.
  EXPECT_EQ(cmp[0]["eigenvalues_continuous"], j["cases"][0]["eigenvalues_continuous"]);
  EXPECT_NE(cmp[2]["eigenvalues_continuous"], j["cases"][0]["eigenvalues_continuous"]);
  EXPECT_NE(slurp(out / "gain_margins.md").find("| planar_dnl_case1 | rigid_surface * |"),
            std::string::npos);
}
