// The plant evaluation of the simulator allocates nothing (issue 19): contact_geometry,
// measured_force_N, sensed_force_N and both forms of plant_rates, for the planar model (joints
// 1, 4, 6 locked) and the spatial one, out of contact and in contact, with each environment
// kind (none, the mass-damper-spring of (1.84) with each sensor, the rigid surface of §1.4)
// and both surfaces (plane, sphere).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "allocation/allocation_counter.hpp"
#include "puma560/sim/plant.hpp"
#include "support/contact_scene.hpp"

namespace {

using namespace puma;
using puma::testing::allocations_during;

struct Case {
  std::string name;
  SimulationModel sm;
};

// The contact scene with the tool 2 mm inside the material (in contact) at the start pose.
std::vector<Case> cases() {
  std::vector<Case> out;
  for (const bool planar : {false, true}) {
    const std::string joints = planar ? "planar" : "spatial";
    SimulationModel none = test::plane_below_start(-2e-3);
    none.environment.reset();
    none.robot.options.include_friction = true;  // the smooth-sign friction of the thesis runs
    out.push_back({joints + "/free space", none});
    for (const EnvironmentDynamics d :
         {EnvironmentDynamics::mass_damper_spring, EnvironmentDynamics::rigid_surface}) {
      for (const ForceSensor s : {ForceSensor::penetration, ForceSensor::interaction_force}) {
        for (const bool sphere : {false, true}) {
          SimulationModel sm = test::plane_below_start(-2e-3, d);
          sm.robot.options.include_friction = true;
          sm.environment->sensor = s;
          sm.environment->stiffness.steps = {{0.5, 3000}, {0.7, 2000}};
          sm.environment->disturbance = {0.2, 0.4, 1.5};
          if (sphere) {
            const Eigen::Vector3d p = std::get<PlaneSurface>(sm.environment->surface).point_0_m;
            sm.environment->surface = SphereSurface{p - Eigen::Vector3d(0, 0, 0.14), 0.14};
          }
          if (planar) sm.free_joints = kPlanarFreeJoints;
          out.push_back({joints + (d == EnvironmentDynamics::rigid_surface ? "/rigid" : "/mds") +
                             (s == ForceSensor::penetration ? "/penetration" : "/interaction") +
                             (sphere ? "/sphere" : "/plane"),
                         sm});
        }
      }
    }
  }
  return out;
}

TEST(PlantAllocations, RatesGeometryAndSensorReadingsAllocateNothing) {
  JointVector q = test::contact_start_pose();
  JointVector qd;
  qd << 0.0, 0.2, -0.1, 0.0, 0.3, 0.0;
  JointVector tau;
  tau << 1, 2, 3, 4, 5, 6;
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    JointVector qd_c = qd;
    for (int j = 0; j < kDof; ++j)
      if (std::find(c.sm.free_joints.begin(), c.sm.free_joints.end(), j) == c.sm.free_joints.end())
        qd_c(j) = 0;
    const double t = 0.3;  // inside the pulse, before the stiffness steps
    ContactGeometry g;
    PlantRates r;
    double reading = 0;
    EXPECT_EQ(allocations_during([&] { g = contact_geometry(c.sm, q, qd_c); }), 0);
    if (c.sm.environment) {
      EXPECT_GT(g.pen.delta_m, 0);  // the tool is in the material
    }
    for (const bool in_contact : {false, true}) {
      SCOPED_TRACE(in_contact ? "in contact" : "out of contact");
      EXPECT_EQ(allocations_during(
                    [&] { r = plant_rates(c.sm, t, q, qd_c, g, 1e-3, 0.01, in_contact, tau); }),
                0);
      EXPECT_TRUE(r.qdd_rad_s2.allFinite());
      EXPECT_NE(r.qdd_rad_s2.norm(), 0);
      EXPECT_EQ(allocations_during(
                    [&] { r = plant_rates(c.sm, t, q, qd_c, 1e-3, 0.01, in_contact, tau); }),
                0);
      EXPECT_EQ(allocations_during([&] { reading = measured_force_N(c.sm, t, g, in_contact); }), 0);
      EXPECT_EQ(allocations_during(
                    [&] { reading += sensed_force_N(c.sm, t, g, in_contact, r.contact_force_N); }),
                0);
      EXPECT_TRUE(std::isfinite(reading));
      // The locked joints stay put.
      for (int j = 0; j < kDof; ++j)
        if (std::find(c.sm.free_joints.begin(), c.sm.free_joints.end(), j) ==
            c.sm.free_joints.end()) {
          EXPECT_EQ(r.qdd_rad_s2(j), 0) << "joint " << j + 1;
        }
    }
  }
}

}  // namespace
