// Issue 19: a control step allocates nothing once the controller is built. Every law of
// lib/puma560/control (tests/support/control_laws.hpp: the hybrid laws of each code path from
// the scenario files, the chapter-2 structures, the adaptive laws, on both tasks) is
// evaluated once (warm-up: a lazily built cache may allocate then), then the heap
// allocations of torque() and state_rate() are counted at states of each phase of the task:
// free motion, the transition ramp after the touch, settled contact.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <vector>

#include "allocation_counter.hpp"
#include "puma560/control/hybrid_controller.hpp"
#include "support/control_laws.hpp"

namespace puma {
namespace {

using testing::allocations_during;
using testing::control_laws;
using testing::control_probes;

constexpr int kProbes = 6;  // two of each phase

// "law phase: n allocations" for every (law, probe) where step(law, input) allocated.
template <class Step>
std::string allocating_steps(Step step) {
  std::ostringstream failures;
  for (const testing::ControlLaw& law : control_laws()) {
    const std::vector<testing::ControlProbe> probes = control_probes(law, kProbes, 19);
    for (const testing::ControlProbe& p : probes) {
      const ControllerInput in = p.input();
      step(law, in);  // warm-up
      const long n = allocations_during([&] { step(law, in); });
      if (n != 0) failures << law.name << ' ' << testing::to_string(p.phase) << ": " << n << '\n';
    }
  }
  return failures.str();
}

TEST(ControllerAllocations, TheFixtureCoversEveryPhaseOfEveryLaw) {
  EXPECT_GE(control_laws().size(), 30u);
  const std::vector<testing::ControlProbe> probes = control_probes(control_laws()[0], 3, 1);
  EXPECT_EQ(probes[0].phase, testing::ProbePhase::free_motion);
  EXPECT_EQ(probes[1].phase, testing::ProbePhase::transition);
  EXPECT_EQ(probes[2].phase, testing::ProbePhase::contact);
  // The hybrid law sees the three phases: free motion, the blend (0 < w < 1), contact (w = 1).
  const auto& hybrid = dynamic_cast<const HybridController&>(*control_laws()[0].controller);
  EXPECT_EQ(hybrid.evaluate(probes[0].input()).transition_weight, 0.0);
  const double w = hybrid.evaluate(probes[1].input()).transition_weight;
  EXPECT_GT(w, 0.0);
  EXPECT_LT(w, 1.0);
  EXPECT_EQ(hybrid.evaluate(probes[2].input()).transition_weight, 1.0);
}

TEST(ControllerAllocations, TorqueAllocatesNothing) {
  JointVector tau = JointVector::Zero();
  const std::string failures =
      allocating_steps([&](const testing::ControlLaw& law, const ControllerInput& in) {
        tau = law.controller->torque(in);
      });
  EXPECT_TRUE(failures.empty()) << "torque() allocated:\n" << failures;
}

TEST(ControllerAllocations, StateRateAllocatesNothing) {
  std::size_t largest = 0;  // the rate buffer, allocated before counting
  for (const testing::ControlLaw& law : control_laws())
    largest = std::max(largest, static_cast<std::size_t>(law.controller->state_size()));
  std::vector<double> rate(largest, 0.0);
  const std::string failures =
      allocating_steps([&](const testing::ControlLaw& law, const ControllerInput& in) {
        law.controller->state_rate(in, std::span<double>(rate).first(
                                           static_cast<std::size_t>(law.controller->state_size())));
      });
  EXPECT_TRUE(failures.empty()) << "state_rate() allocated:\n" << failures;
}

TEST(ControllerAllocations, HybridEvaluationAllocatesNothing) {
  HybridEvaluation ev;
  const std::string failures =
      allocating_steps([&](const testing::ControlLaw& law, const ControllerInput& in) {
        if (const auto* h = dynamic_cast<const HybridController*>(law.controller.get()))
          ev = h->evaluate(in);
      });
  EXPECT_TRUE(failures.empty()) << "HybridController::evaluate() allocated:\n" << failures;
}

}  // namespace
}  // namespace puma
