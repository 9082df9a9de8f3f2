// Check (1) of singularity_map: the closed form of det J against the numeric determinant.
#include <cmath>

#include <gtest/gtest.h>

#include "determinant_check.hpp"
#include "puma560/kinematics/singularities.hpp"
#include "singular_curves.hpp"

namespace puma::singularity_map {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(SingularityMapDeterminant, ClosedFormMatchesTheNumericDeterminantAtRandomStates) {
  const DeterminantCheck c = check_determinant(default_model(), {0.0, 0.2}, 2000, 7, 2);
  EXPECT_EQ(c.comparisons, 2000 * 2 * 4);
  EXPECT_LT(c.worst_relative, 1e-9);
  EXPECT_LT(c.worst_scaled, 1e-13);
  EXPECT_GT(c.smallest_abs_closed, 0);
}

TEST(SingularityMapDeterminant, ClosedFormIsTheHandProductAtAKnownState) {
  // Hand evaluation from the DH table of SPEC.md: a2 = 0.4318, a3 = -0.0203, d4 = 0.4331.
  const KinematicParameters p = kinematic_parameters(default_model());
  const JointVector q = (JointVector() << 0.3, -0.5, 1.0, 0.2, 0.7, 0.1).finished();
  const double a2 = 0.4318, a3 = -0.0203, d4 = 0.4331;
  const double elbow = d4 * std::cos(1.0) - a3 * std::sin(1.0);
  const double shoulder = d4 * std::sin(0.5) + a2 * std::cos(-0.5) + a3 * std::cos(0.5);
  const double hand = a2 * elbow * shoulder * std::sin(0.7);
  for (JacobianPoint point : {JacobianPoint::tool, JacobianPoint::wrist})
    for (JacobianFrame frame : {JacobianFrame::base, JacobianFrame::tool}) {
      const DeterminantComparison c = compare_determinant(p, q, point, frame);
      EXPECT_NEAR(c.closed_form, hand, 1e-15);
      EXPECT_LT(c.relative_mismatch(), 1e-12);
    }
}

// A state where exactly one factor vanishes: both determinants are zero there (to rounding
// of J's entries), and a step of 1e-3 rad away makes them clearly non-zero again, so the
// zero is the factor's and not a degenerate comparison.
void expect_singular_state(const KinematicParameters& p, JointVector q, int joint,
                           const char* what) {
  SCOPED_TRACE(what);
  const DeterminantComparison at =
      compare_determinant(p, q, JacobianPoint::tool, JacobianFrame::base);
  EXPECT_LT(std::abs(at.closed_form), 1e-15);
  EXPECT_LT(std::abs(at.numeric) / at.hadamard, 1e-14);
  q[joint] += 1e-3;
  const DeterminantComparison off =
      compare_determinant(p, q, JacobianPoint::tool, JacobianFrame::base);
  EXPECT_GT(std::abs(off.numeric) / off.hadamard, 1e-6);
  EXPECT_LT(off.relative_mismatch(), 1e-9);
}

TEST(SingularityMapDeterminant, EachFactorMakesBothDeterminantsVanish) {
  const KinematicParameters p = kinematic_parameters(default_model(), 0.1);
  // Wrist: theta5 = 0.
  expect_singular_state(p, (JointVector() << 0.2, -0.6, 1.0, 0.3, 0.0, 0.5).finished(), 4, "wrist");
  // Elbow: theta3 = atan2(d4, a3), the stretched arm.
  expect_singular_state(
      p, (JointVector() << 0.2, -0.6, std::atan2(p.d4_m, p.a3_m), 0.3, 0.8, 0.5).finished(), 2,
      "elbow");
  // Shoulder: theta2 = phi(theta3) - pi/2 on the curve of singular_curves.hpp.
  const double t3 = 0.7;
  const double t2 = shoulder_phase(p, t3) - kPi / 2;
  const JointVector q = (JointVector() << 0.2, t2, t3, 0.3, 0.8, 0.5).finished();
  EXPECT_LT(std::abs(singular_factors(p, q).shoulder_m), 1e-15);
  expect_singular_state(p, q, 1, "shoulder");
}

TEST(SingularityMapDeterminant, ResultDoesNotDependOnTheThreadCount) {
  const DeterminantCheck a = check_determinant(default_model(), {0.0}, 700, 3, 1);
  const DeterminantCheck b = check_determinant(default_model(), {0.0}, 700, 3, 2);
  EXPECT_EQ(a.worst_relative, b.worst_relative);
  EXPECT_EQ(a.worst_relative_q, b.worst_relative_q);
  EXPECT_EQ(a.smallest_abs_closed, b.smallest_abs_closed);
}

}  // namespace
}  // namespace puma::singularity_map
