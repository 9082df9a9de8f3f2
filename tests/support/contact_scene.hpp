// The contact scene of the simulator tests: the full arm (friction off) at a fixed start pose
// and a horizontal plane a given gap below its tool point, with the thesis' environment
// (k_e = 2000 N/m, B_e = 1 kg/s, M_e = 0.3 kg, §3.3.4).
#pragma once

#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/sim/plant.hpp"

namespace puma::test {

inline JointVector contact_start_pose() {
  JointVector q;
  q << 0.3, -1.0, 0.5, 0.2, 0.4, 0.1;
  return q;
}

inline SimulationModel plane_below_start(
    double gap_m, EnvironmentDynamics dynamics = EnvironmentDynamics::mass_damper_spring) {
  SimulationModel sm;
  sm.robot = dynamic_model(default_model());
  sm.robot.options.include_friction = false;
  EnvironmentParameters env;
  PlaneSurface plane;
  plane.point_0_m = forward_kinematics(sm.robot.kinematics, contact_start_pose()).translation() -
                    Eigen::Vector3d(0, 0, gap_m);
  plane.outward_normal_0 = Eigen::Vector3d::UnitZ();
  env.surface = plane;
  env.dynamics = dynamics;
  sm.environment = env;
  return sm;
}

}  // namespace puma::test
