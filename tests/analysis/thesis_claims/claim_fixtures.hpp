// Synthetic facts shared by the claim-logic tests (test_claims.cpp, test_variants.cpp).
#pragma once

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "claims.hpp"

namespace puma::claims::fixtures {

// A completed run that meets every claim on its own: small errors, force tracked, soft onset.
inline ExperimentFacts good_run(const std::string& name, const std::string& task,
                                const std::string& controller) {
  ExperimentFacts f;
  f.name = name;
  f.task = task;
  f.controller = controller;
  f.model_error_kind = "none";
  f.planned_end_s = 10;
  f.reached_s = 10;
  f.contact_mode_start_s = 3;
  f.free_present = f.contact_present = true;
  f.free_max_position_error_m = 1e-5;
  f.free_rms_position_error_m = 5e-6;
  f.free_max_rotation_deg = 1e-4;
  f.free_peak_desired_speed_m_s = 0.14;
  f.onset_time_s = 3.0;
  f.onset_normal_speed_m_s = 1e-3;
  f.settled_from_s = 3.5;
  f.settled_samples = 6500;
  f.settled_rms_force_error_N = 0.05;
  f.settled_max_tangential_error_m = 1e-4;
  f.settled_max_rotation_deg = 0.01;
  f.max_torque_ratio = 0.5;
  f.min_joint_limit_margin_rad = 0.3;
  return f;
}

// The claim with this id; throws std::runtime_error when there is none.
inline const Claim& claim(const std::vector<Claim>& cs, const std::string& id) {
  const auto it = std::find_if(cs.begin(), cs.end(), [&](const Claim& c) { return c.id == id; });
  if (it == cs.end()) throw std::runtime_error("no claim " + id);
  return *it;
}

// Success when `c` does not hold and its explanation says each of `words` (why it fails).
inline ::testing::AssertionResult does_not_hold_saying(const Claim& c,
                                                       const std::vector<std::string>& words) {
  if (c.verdict != Verdict::does_not_hold)
    return ::testing::AssertionFailure() << "claim " << c.id << " is '" << to_string(c.verdict)
                                         << "', not 'does not hold': " << c.explanation;
  for (const std::string& w : words)
    if (c.explanation.find(w) == std::string::npos)
      return ::testing::AssertionFailure()
             << "claim " << c.id << " does not say '" << w << "': " << c.explanation;
  return ::testing::AssertionSuccess();
}

}  // namespace puma::claims::fixtures
