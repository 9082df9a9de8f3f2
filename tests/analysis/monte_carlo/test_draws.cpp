// A draw run the study's short way (one reference experiment, with_model_error) gives the same
// metrics, bit for bit, as the scenario with model_error random_box built the long way
// (make_experiment of draw_scenario): the study runs what its files say.
#include <gtest/gtest.h>

#include "draws.hpp"
#include "puma560/model/data_directory.hpp"

using namespace puma::monte_carlo;

TEST(MonteCarloDraws, ShortWayEqualsTheScenarioBuiltTheLongWay) {
  const puma::Scenario s = puma::load_scenario_file(
      (puma::data_directory() / "scenarios" / "planar_passive_case1.json").string());
  const double end_time_s = 0.03;
  const puma::Experiment reference = reference_experiment(s, end_time_s);
  for (const int x : {50, 100}) {
    const std::uint64_t seed = draw_seed(7, s.name, x, 3);
    const DrawMetrics a = run_draw(reference, x, seed);
    const DrawMetrics b = measure(puma::make_experiment(draw_scenario(s, x, seed, end_time_s)));
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.end_time_s, b.end_time_s);
    EXPECT_EQ(a.free_max_position_error_m, b.free_max_position_error_m);
    EXPECT_EQ(a.peak_torque_ratio, b.peak_torque_ratio);
    EXPECT_TRUE(a.free_present);
    EXPECT_GT(a.free_max_position_error_m, 0.0);
    // The estimate is not the exact one: the error differs from the exact model's run.
    const DrawMetrics exact = measure(reference);
    EXPECT_NE(a.free_max_position_error_m, exact.free_max_position_error_m) << x;
  }
}
