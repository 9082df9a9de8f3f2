// The robot most tests simulate or linearise: the default model's dynamics with a tool along
// z_6 (the thesis' experiments carry a 0.1 m tool), friction as in the data file.
#pragma once

#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/model/model.hpp"

namespace puma::testing {

inline DynamicModel robot_with_tool(double tool_length_m = 0.1) {
  DynamicModel dm = dynamic_model(default_model());
  dm.kinematics = kinematic_parameters(default_model(), tool_length_m);
  return dm;
}

}  // namespace puma::testing
