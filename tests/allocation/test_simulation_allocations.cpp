// The simulator's integration loop allocates nothing per step in steady state (issue 19): a
// run twice as long makes exactly as many more allocations as it keeps more trace rows (one
// each: the row's controller-state vector), for RK4, Dormand-Prince and the sampled
// controller, in contact. The controller here allocates nothing itself.
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "allocation/allocation_counter.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/experiment/experiment.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "puma560/sim/simulate.hpp"
#include "support/contact_scene.hpp"

namespace {

using namespace puma;
using puma::testing::allocations_during;

// Gravity compensation, joint damping and J^T F with an integral of the force error (its
// state): the tool goes down onto the plane and pushes with about 10 N.
class PushController final : public Controller {
 public:
  explicit PushController(const DynamicModel& dm) : dm_(dm) {}
  int state_size() const override { return 1; }
  JointVector torque(const ControllerInput& in) const override {
    const double F = 10.0 + 0.5 * in.state[0];
    const Matrix6 J = geometric_jacobian(dm_.kinematics, in.q_rad);
    const Eigen::Vector3d F_e = -F * Eigen::Vector3d::UnitZ();  // on the environment
    return gravity_torque(dm_, in.q_rad) + J.topRows<3>().transpose() * F_e - 10.0 * in.qd_rad_s;
  }
  void state_rate(const ControllerInput& in, std::span<double> rate) const override {
    rate[0] = in.in_contact ? 10.0 - in.measured_force_N : 0.0;
  }

 private:
  const DynamicModel& dm_;
};

struct Run {
  long allocations = 0;
  long rows = 0;
  long steps = 0;
  long events = 0;
};

Run run(const SimulationModel& sm, SimulationOptions o, double end_s) {
  const PushController ctl(sm.robot);
  o.end_time_s = end_s;
  InitialState x0;
  x0.q_rad = test::contact_start_pose();
  Run out;
  SimulationResult r;
  out.allocations = allocations_during([&] { r = simulate(sm, ctl, x0, o); });
  EXPECT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  out.rows = static_cast<long>(r.trace.size());
  out.steps = r.summary.accepted_steps;
  out.events = static_cast<long>(r.summary.contact_events.size());
  return out;
}

// A run twice as long makes exactly one allocation more per extra trace row, in contact.
::testing::AssertionResult no_allocation_per_step(const SimulationOptions& o) {
  const SimulationModel sm = test::plane_below_start(1e-3);
  const Run a = run(sm, o, 0.6), b = run(sm, o, 1.2);
  if (a.events < 1) return ::testing::AssertionFailure() << "the tool never touched the plane";
  if (a.events != b.events)
    return ::testing::AssertionFailure() << a.events << " contact events, then " << b.events;
  if (!(b.steps > a.steps + 1000))
    return ::testing::AssertionFailure() << "steps " << a.steps << " then " << b.steps;
  if (b.allocations - a.allocations != b.rows - a.rows)
    return ::testing::AssertionFailure()
           << a.allocations << " allocations in " << a.steps << " steps (" << a.rows << " rows), "
           << b.allocations << " in " << b.steps << " (" << b.rows << " rows)";
  return ::testing::AssertionSuccess() << b.allocations << " allocations in a run of " << b.steps
                                       << " steps and " << b.rows << " trace rows";
}

TEST(SimulationAllocations, AStepAllocatesNothingInSteadyState) {
  SimulationOptions o;
  o.step_s = 2e-4;
  o.log_interval_s = 1e-2;
  o.absolute_tolerance = o.relative_tolerance = 1e-9;
  EXPECT_TRUE(no_allocation_per_step(o)) << "rk4";
  SimulationOptions sampled = o;
  sampled.controller_timing = ControllerTiming::sampled;
  sampled.sample_period_s = 1e-3;
  EXPECT_TRUE(no_allocation_per_step(sampled)) << "rk4, sampled controller";
  SimulationOptions dopri5 = o;
  dopri5.integrator = Integrator::dormand_prince;
  dopri5.max_step_s = 2e-4;
  EXPECT_TRUE(no_allocation_per_step(dopri5)) << "dopri5";
}

// For the record (tools/bench/README.md), not run by default: the allocations of a whole thesis
// run (the hybrid controller's own included) of two scenarios.
// allocation_tests --gtest_also_run_disabled_tests --gtest_filter='*ThesisRun*'
TEST(SimulationAllocations, DISABLED_ThesisRunForTheRecord) {
  for (const char* name : {"planar_dnl_case1", "sphere_passive_case1"}) {
    const std::string file = std::string(PUMA_SOURCE_DIR) + "/scenarios/" + name + ".json";
    const Experiment e = make_experiment(load_scenario_file(file), PUMA_SOURCE_DIR "/scenarios");
    SimulationResult r;
    const long n = allocations_during(
        [&] { r = simulate(e.plant, *e.controller, e.initial_state, e.scenario.simulation); });
    EXPECT_EQ(r.summary.status, SimulationStatus::completed);
    RecordProperty(std::string(name) + "_allocations", std::to_string(n));
    std::cout << name << ": " << n << " allocations, " << r.summary.accepted_steps << " steps, "
              << r.trace.size() << " trace rows\n";
  }
}

}  // namespace
