// Producing the golden sets from the library: the ten thesis experiments (downsampled
// traces) and the IK and dynamics reference sets. `step_scale` multiplies every scenario's
// integration step (the step-halving variant of tools/regen-golden uses 0.5).
#pragma once

#include <string>
#include <vector>

#include "golden_set.hpp"

namespace puma::golden {

inline constexpr double kTracePeriod_s = 0.05;  // one golden row every 50 ms
inline constexpr double kToleranceWindow_s = 1.0;
inline constexpr int kReferenceStates = 64;  // rows of the IK and dynamics sets

// The names of every golden set, in report order: the ten scenarios of scenarios/, then
// "ik_reference" and "dynamics_reference".
std::vector<std::string> set_names(const std::string& scenario_dir);

// One set by name. Traces run the scenario file scenario_dir/<name>.json; a run that
// diverges or fails is kept up to its end (its status and end time are part of the set).
// Throws std::invalid_argument for an unknown name, ScenarioError for a bad scenario file.
GoldenSet make_set(const std::string& name, const std::string& scenario_dir, double step_scale);

}  // namespace puma::golden
