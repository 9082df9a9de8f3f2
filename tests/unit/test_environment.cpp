#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "puma560/environment/contact_model.hpp"

namespace puma {
namespace {

// Tool motion p(t) = p0 + v0 t + a0 t^2 / 2 on a circle-ish path for finite differences.
struct Path {
  Eigen::Vector3d p0, v0, a0;
  Eigen::Vector3d p(double t) const { return p0 + v0 * t + 0.5 * a0 * t * t; }
  Eigen::Vector3d v(double t) const { return v0 + a0 * t; }
};

void check_rates_by_finite_differences(const Surface& s, const Path& path) {
  const double h = 1e-5;
  auto delta = [&](double t) { return penetration(s, path.p(t), path.v(t), path.a0).delta_m; };
  const Penetration pen = penetration(s, path.p(0), path.v(0), path.a0);
  EXPECT_NEAR(pen.delta_dot_m_s, (delta(h) - delta(-h)) / (2 * h), 1e-9);
  EXPECT_NEAR(pen.delta_ddot_m_s2, (delta(h) - 2 * delta(0) + delta(-h)) / (h * h), 1e-4);
}

TEST(Environment, PlanePenetrationIsMinusSignedDistance) {
  const Eigen::Vector3d n = Eigen::Vector3d(1, 0, 1).normalized();
  const PlaneSurface plane{Eigen::Vector3d(0.5, 0.1, 0.2), n};
  const Penetration pen = penetration(plane, Eigen::Vector3d(0.5, 0.1, 0.2) - 0.003 * n,
                                      Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(pen.delta_m, 0.003, 1e-15);
  EXPECT_EQ(pen.outward_normal_0, n);
  check_rates_by_finite_differences(
      plane, {Eigen::Vector3d(0.4, 0.1, 0.3), Eigen::Vector3d(0.2, -0.1, 0.3),
              Eigen::Vector3d(-1.0, 0.5, 2.0)});
}

TEST(Environment, SpherePenetrationAndItsRatesIncludeCurvature) {
  const SphereSurface sphere{Eigen::Vector3d(0.45, 0.6, 0.2), 0.15};
  const Penetration pen = penetration(sphere, Eigen::Vector3d(0.45, 0.6, 0.2 + 0.149),
                                      Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(pen.delta_m, 0.001, 1e-15);
  EXPECT_LT((pen.outward_normal_0 - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  // Tangential motion over the top: the curvature term is -|v_t|^2 / r.
  const Penetration slide = penetration(sphere, Eigen::Vector3d(0.45, 0.6, 0.35),
                                        Eigen::Vector3d(0.3, 0, 0), Eigen::Vector3d::Zero());
  EXPECT_NEAR(slide.curvature_term_m_s2, -0.09 / 0.15, 1e-12);
  check_rates_by_finite_differences(
      sphere, {Eigen::Vector3d(0.5, 0.7, 0.35), Eigen::Vector3d(0.2, -0.1, 0.3),
               Eigen::Vector3d(-1.0, 0.5, 2.0)});
}

TEST(Environment, ForceFollowsEq184) {
  EnvironmentParameters env;
  Penetration pen;
  pen.delta_m = 0.005;
  pen.delta_dot_m_s = 0.01;
  pen.delta_ddot_m_s2 = 0.2;
  // f = M_e dd + B_e d + k_e delta = 0.3*0.2 + 1*0.01 + 2000*0.005
  EXPECT_DOUBLE_EQ(contact_force_N(env, 0.0, pen), 0.06 + 0.01 + 10.0);
  env.disturbance = {5.0, 1.0, 5.0};
  EXPECT_DOUBLE_EQ(contact_force_N(env, 5.5, pen), 0.06 + 0.01 + 10.0 + 5.0);
  EXPECT_DOUBLE_EQ(contact_force_N(env, 6.0, pen), 0.06 + 0.01 + 10.0);  // pulse is [5, 6)
}

TEST(Environment, StiffnessScheduleOfCase3) {
  StiffnessSchedule k{2000, {{5.0, 3000}, {7.0, 2000}}};
  EXPECT_EQ(k.at(4.5), 2000);
  EXPECT_EQ(k.at(5.0), 3000);
  EXPECT_EQ(k.at(6.99), 3000);
  EXPECT_EQ(k.at(7.0), 2000);
}

TEST(Environment, ContactIsUnilateral) {
  EXPECT_TRUE(is_in_contact(0.001, 2.0));
  EXPECT_FALSE(is_in_contact(0.001, -0.1));  // would pull: releases
  EXPECT_FALSE(is_in_contact(-0.001, 2.0));  // not touching
  Penetration pen;
  pen.outward_normal_0 = Eigen::Vector3d::UnitZ();
  EXPECT_EQ(reaction_on_tool_0(4.0, pen, true), Eigen::Vector3d(0, 0, 4.0));
  EXPECT_EQ(reaction_on_tool_0(4.0, pen, false), Eigen::Vector3d::Zero());
}

TEST(Environment, BadParametersAreRejected) {
  EnvironmentParameters env;
  EXPECT_NO_THROW(validate(env));
  env.mass_kg = -1;
  EXPECT_THROW(validate(env), std::invalid_argument);
  env = {};
  env.stiffness.steps = {{5.0, 3000}, {4.0, 2000}};
  EXPECT_THROW(validate(env), std::invalid_argument);
  env = {};
  env.surface = SphereSurface{Eigen::Vector3d::Zero(), 0.0};
  EXPECT_THROW(validate(env), std::invalid_argument);
  env = {};
  env.surface = PlaneSurface{Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 2)};
  EXPECT_THROW(validate(env), std::invalid_argument);
  env = {};
  env.disturbance.amplitude_N = NAN;
  EXPECT_THROW(validate(env), std::invalid_argument);
  EXPECT_THROW(penetration(SphereSurface{Eigen::Vector3d::Zero(), 0.1}, Eigen::Vector3d::Zero(),
                           Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
               std::invalid_argument);
}

}  // namespace
}  // namespace puma
