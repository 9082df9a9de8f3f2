// What every KDL comparison builds per tool length: our kinematic parameters and the two
// chains made from the model data alone (support/kdl_chain.hpp).
#pragma once

#include <string>
#include <vector>

#include <kdl/chain.hpp>

#include "golden/oracle_states.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"
#include "support/kdl_chain.hpp"

namespace puma::testing {

struct ToolChains {
  double l6_m = 0;
  KinematicParameters p;
  KDL::Chain oracle;  // the literal SPEC chain, 13 segments
  KDL::Chain fast;    // the same body in 6 segments
  std::string trace() const { return "l6 = " + std::to_string(l6_m) + " m"; }
};

inline ToolChains tool_chains_at(const Model& model, double l6_m) {
  return {.l6_m = l6_m,
          .p = kinematic_parameters(model, l6_m),
          .oracle = make_oracle_chain(model, l6_m),
          .fast = make_fast_chain(model, l6_m)};
}

// One ToolChains for each of kToolLengths_m.
inline std::vector<ToolChains> tool_chains(const Model& model) {
  std::vector<ToolChains> out;
  for (double l6 : kToolLengths_m) out.push_back(tool_chains_at(model, l6));
  return out;
}

}  // namespace puma::testing
