// The study's small parts: quantiles (definition 7) against hand-computed values, the --shard
// syntax, the shard assignment and the draw seeds.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "program_options.hpp"
#include "quantiles.hpp"
#include "report.hpp"
#include "shards.hpp"

using namespace puma::monte_carlo;

// {3, 1, 4, 1, 5, 9, 2, 6} sorted is {1, 1, 2, 3, 4, 5, 6, 9}; h = 7 p:
// p = 0.05: h = 0.35, 1 + 0.35 (1 - 1) = 1;   p = 0.25: h = 1.75, 1 + 0.75 (2 - 1) = 1.75;
// p = 0.5: h = 3.5, 3 + 0.5 (4 - 3) = 3.5;     p = 0.75: h = 5.25, 5 + 0.25 (6 - 5) = 5.25;
// p = 0.95: h = 6.65, 6 + 0.65 (9 - 6) = 7.95; min 1, max 9.
TEST(MonteCarloQuantiles, MatchAHandComputedExample) {
  const std::array<double, 7> q = quantiles({3, 1, 4, 1, 5, 9, 2, 6});
  const std::array<double, 7> expected = {1, 1, 1.75, 3.5, 5.25, 7.95, 9};
  for (std::size_t k = 0; k < q.size(); ++k) EXPECT_NEAR(q[k], expected[k], 1e-14) << k;
}

TEST(MonteCarloQuantiles, OneValueIsEveryQuantileAndEmptyOrBadLevelsThrow) {
  for (const double v : quantiles({2.5})) EXPECT_EQ(v, 2.5);
  EXPECT_THROW(quantile({}, 0.5), std::invalid_argument);
  EXPECT_THROW(quantile({1, 2}, 1.5), std::invalid_argument);
  EXPECT_THROW(quantile({1, 2}, -0.1), std::invalid_argument);
}

TEST(MonteCarloShards, ParseKOverNAndRefuseTheRestNamingTheOption) {
  const ShardSpec s = parse_shard("2/3");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 3u);
  for (const char* bad : {"3/2", "0/0", "x", "1/", "/2", "-1/2", "1/2/3", "1.0/2", " 1/2"}) {
    try {
      parse_shard(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const puma::analysis::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos) << e.what();
    }
  }
}

TEST(MonteCarloShards, EveryDrawBelongsToExactlyOneShardAndCountsAddUp) {
  StudySettings s;
  s.samples = 10;
  s.percents = {50, 100};
  s.experiments = {{"a", "0"}, {"b", "0"}, {"c", "0"}};
  std::uint64_t total = 0;
  for (std::uint64_t k = 0; k < 4; ++k) {
    s.shard = {k, 4};
    total += s.draws_in_shard();
  }
  EXPECT_EQ(total, 10u * 2 * 3);
  for (std::uint64_t i = 0; i < 10; ++i) {
    int owners = 0;
    for (std::uint64_t k = 0; k < 4; ++k) owners += ShardSpec{k, 4}.owns(i) ? 1 : 0;
    EXPECT_EQ(owners, 1) << i;
  }
}

TEST(MonteCarloSeeds, DependOnSeedExperimentLevelAndIndexAndNothingElse) {
  const std::uint64_t a = draw_seed(1, "planar_dnl_case1", 50, 0);
  EXPECT_EQ(a, draw_seed(1, "planar_dnl_case1", 50, 0));
  std::set<std::uint64_t> seen = {
      a, draw_seed(2, "planar_dnl_case1", 50, 0), draw_seed(1, "planar_dnl_case2", 50, 0),
      draw_seed(1, "planar_dnl_case1", 100, 0), draw_seed(1, "planar_dnl_case1", 50, 1)};
  EXPECT_EQ(seen.size(), 5u);
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);   // the FNV-1a offset basis
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);  // published test vector
}

// Counts and quantiles per level: a diverged and a failed draw count in the divergence rate and
// in no quantile; a completed draw without a settled contact phase counts in the free-phase and
// torque metrics only.
TEST(MonteCarloSummary, DivergenceRateAndQuantilesCountTheRightDraws) {
  StudySettings s;
  s.samples = 5;
  s.percents = {50};
  s.experiments = {{"e", "0"}};
  const auto draw = [](std::uint64_t i, const std::string& status, bool settled, double force,
                       double torque) {
    return Draw{.experiment = "e",
                .percent = 50,
                .index = i,
                .metrics = {.status = status,
                            .free_present = true,
                            .settled_present = settled,
                            .free_max_position_error_m = 1e-4 * double(i + 1),
                            .settled_rms_force_error_N = force,
                            .peak_torque_ratio = torque}};
  };
  const std::vector<Draw> draws = {
      draw(0, "completed", true, 0.1, 0.5), draw(1, "diverged", false, 0, 60.0),
      draw(2, "completed", true, 0.3, 0.7), draw(3, "failed", false, 0, 9.0),
      draw(4, "completed", false, 0, 0.6)};
  const std::vector<LevelSummary> levels = summarise(s, draws);
  ASSERT_EQ(levels.size(), 1u);
  const LevelSummary& l = levels[0];
  EXPECT_EQ(l.draws, 5u);
  EXPECT_EQ(l.completed, 3u);
  EXPECT_EQ(l.diverged, 1u);
  EXPECT_EQ(l.failed, 1u);
  EXPECT_DOUBLE_EQ(l.divergence_rate, 0.4);
  ASSERT_EQ(l.metrics.size(), metric_infos().size());
  const MetricSummary& force = l.metrics[0];  // settled RMS force error: draws 0 and 2
  EXPECT_EQ(force.count, 2u);
  EXPECT_DOUBLE_EQ(force.quantiles[3], 0.2);  // the median of {0.1, 0.3}
  EXPECT_DOUBLE_EQ(force.quantiles[6], 0.3);
  const MetricSummary& torque = l.metrics[3];  // peak torque: the three completed draws
  EXPECT_EQ(torque.count, 3u);
  EXPECT_DOUBLE_EQ(torque.quantiles[6], 0.7);  // not the diverged draw's 60
  EXPECT_DOUBLE_EQ(torque.quantiles[0], 0.5);
}
