// Check (2) of singularity_map: the singular curves, their CGAL arrangement in the joint
// box, and the independent grid flood fill.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "arrangement.hpp"
#include "aspects.hpp"
#include "grid_regions.hpp"
#include "singular_curves.hpp"

namespace puma::singularity_map {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

KinematicParameters params() { return kinematic_parameters(default_model()); }

// The aspect count derived by hand for the model's box, theta2 in [-225, 45] deg (x) and
// theta3 in [-45, 225] deg (y):
//  - elbow: d4 c3 - a3 s3 = 0 at theta3 = atan2(d4, a3) = 92.68 deg (stretched) and at
//    92.68 - 180 = -87.32 deg (folded, outside the box): one horizontal line across the box.
//  - shoulder: theta2 = phi(theta3) + pi/2 + k pi with phi = atan2(E, P) falling monotonically
//    from 69.2 deg (theta3 = -45) to -66.4 deg (theta3 = 225). In the box this gives
//      k = -1: theta2 = phi - 90, from (-20.9, -45) at the bottom to (-156.4, 225) at the top:
//              a curve across the whole box, crossing the elbow line once;
//      k = -2: theta2 = phi - 270, from (-200.9, -45) to the left side at theta3 = 3.3 deg:
//              it cuts off the bottom-left corner;
//      k =  0: theta2 = phi + 90, from the right side at theta3 = 190 deg to (23.6, 225):
//              it cuts off the top-right corner.
//  Adding the arcs one at a time, each arc from boundary to boundary adds one face plus one
//  per crossing with earlier arcs: 1 (box) + 1 (k = -1) + 2 (elbow, one crossing) + 1 + 1
//  (the two corners) = 6 faces. The corners have the sign pattern of the opposite side of
//  the k = -1 curve (two shoulder curves crossed), so 6 faces carry only 4 distinct labels.
constexpr std::size_t kHandCountedFaces = 6;

TEST(SingularityMapCurves, CurvePointsLieOnTheSingularSet) {
  const KinematicParameters p = params();
  const SingularCurves c = singular_curves(p, joint_box(p), 1e-7);
  ASSERT_EQ(c.pieces.size(), 4u);  // three shoulder pieces and one elbow line
  int shoulder = 0, elbow = 0;
  // |d(shoulder factor)/d theta2| = R <= a2 + sqrt(a3^2 + d4^2) < 0.9 m.
  const double clipped_tolerance = 0.9 * c.deviation_bound_rad;
  for (const CurvePiece& piece : c.pieces) {
    for (std::size_t i = 0; i < piece.points.size(); ++i) {
      const Eigen::Vector2d& x = piece.points[i];
      if (piece.kind == CurveKind::shoulder) {
        // Sampled vertices are on the curve; an end on a theta2 side of the box is where
        // the chord crosses it, within the deviation bound.
        const bool clipped = (i == 0 || i + 1 == piece.points.size()) &&
                             (x.x() == joint_box(p).theta2_min || x.x() == joint_box(p).theta2_max);
        EXPECT_LT(std::abs(shoulder_factor(p, x.x(), x.y())), clipped ? clipped_tolerance : 1e-12);
      } else {
        EXPECT_LT(std::abs(elbow_factor(p, x.y())), 1e-15);
      }
    }
    (piece.kind == CurveKind::shoulder ? shoulder : elbow)++;
  }
  EXPECT_EQ(shoulder, 3);
  EXPECT_EQ(elbow, 1);
}

TEST(SingularityMapCurves, PhaseSecondDerivativeMatchesFiniteDifferences) {
  const KinematicParameters p = params();
  for (double t : {-0.7, 0.0, 0.4, 1.6, 2.5, 3.9}) {
    const double h = 1e-4;
    auto phi = [&](double x) { return shoulder_phase(p, x); };
    const double fd = (phi(t + h) - 2 * phi(t) + phi(t - h)) / (h * h);
    EXPECT_NEAR(shoulder_phase_second_derivative(p, t), fd, 1e-6) << "theta3 = " << t;
    EXPECT_LE(std::abs(shoulder_phase_second_derivative(p, t)),
              shoulder_phase_curvature_bound(p, t - 0.1, t + 0.1));
  }
}

TEST(SingularityMapCurves, PolylineDeviationStaysWithinItsBound) {
  const KinematicParameters p = params();
  for (double tol : {1e-3, 1e-5, 1e-7}) {
    const SingularCurves c = singular_curves(p, joint_box(p), tol, 4);
    EXPECT_LE(c.deviation_bound_rad, tol);
    EXPECT_LE(c.measured_deviation_rad, c.deviation_bound_rad);
    EXPECT_GT(c.measured_deviation_rad, 0.1 * c.deviation_bound_rad);  // the bound is not loose
  }
}

TEST(SingularityMapArrangement, FaceCountEqualsGridRegionsAndTheHandCount) {
  const KinematicParameters p = params();
  const JointBox box = joint_box(p);
  EXPECT_NEAR(box.theta2_min, -225 * kDeg, 1e-12);
  EXPECT_NEAR(box.theta3_max, 225 * kDeg, 1e-12);
  const Arrangement a = build_arrangement(box, singular_curves(p, box, 1e-7).pieces);
  const GridRegions g = flood_fill_regions(p, box, 400, 400);
  EXPECT_EQ(a.faces.size(), kHandCountedFaces);
  EXPECT_EQ(g.regions.size(), kHandCountedFaces);
  // Region by region: each grid region lies in one face, with its area within the grid's
  // resolution.
  const FaceLocator locator(a.faces);
  std::vector<int> hits(a.faces.size(), 0);
  for (const GridRegion& r : g.regions) {
    const int f = locator.locate(r.representative);
    ASSERT_GE(f, 0);
    ++hits[f];
    EXPECT_NEAR(r.area_rad2, a.faces[f].area_rad2, r.area_tolerance_rad2);
    EXPECT_EQ(r.pattern,
              sign_pattern(p, a.faces[f].interior_point.x(), a.faces[f].interior_point.y()));
  }
  for (int h : hits) EXPECT_EQ(h, 1);
}

TEST(SingularityMapArrangement, AspectAreasSumToTheBoxArea) {
  const KinematicParameters p = params();
  const JointBox box = joint_box(p);
  const Arrangement a = build_arrangement(box, singular_curves(p, box, 1e-6).pieces);
  double sum = 0;
  for (const ArrangementFace& f : a.faces) {
    EXPECT_GT(f.area_rad2, 0.05);
    EXPECT_TRUE(f.holes.empty());
    sum += f.area_rad2;
  }
  EXPECT_NEAR(sum, box.area(), 1e-12 * box.area());
  EXPECT_NEAR(box.area(), std::pow(270 * kDeg, 2), 1e-12);
}

TEST(SingularityMapArrangement, FaceCountAndAreasAreStableUnderRefinement) {
  const KinematicParameters p = params();
  const JointBox box = joint_box(p);
  const SingularCurves fine = singular_curves(p, box, 1e-9);
  const Arrangement ref = build_arrangement(box, fine.pieces);
  for (double tol : {1e-3, 1e-5}) {
    const SingularCurves c = singular_curves(p, box, tol);
    const Arrangement a = build_arrangement(box, c.pieces);
    ASSERT_EQ(a.faces.size(), ref.faces.size()) << "tolerance " << tol;
    const FaceLocator locator(a.faces);
    for (const ArrangementFace& f : ref.faces) {
      const int k = locator.locate(f.interior_point);
      ASSERT_GE(k, 0);
      EXPECT_LE(std::abs(a.faces[k].area_rad2 - f.area_rad2),
                c.area_error_bound_rad2 + fine.area_error_bound_rad2);
    }
  }
}

TEST(SingularityMapArrangement, ArrangementOfAKnownLineSplitsTheBoxInTwo) {
  // A box and one straight "curve" from corner to corner of known area split.
  const JointBox box{0, 2, 0, 1};
  CurvePiece diagonal{CurveKind::shoulder, 0, {Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 1)}};
  CurvePiece cross{CurveKind::elbow, 0, {Eigen::Vector2d(0, 0.5), Eigen::Vector2d(2, 0.5)}};
  const Arrangement a = build_arrangement(box, {diagonal, cross});
  ASSERT_EQ(a.faces.size(), 4u);
  double sum = 0;
  for (const ArrangementFace& f : a.faces) sum += f.area_rad2;
  EXPECT_DOUBLE_EQ(sum, 2.0);
  // Sorted by centroid theta2: the lower-left triangle (area 0.25 below the line y = 0.5
  // and above the diagonal, 0 <= x <= 1) comes first.
  EXPECT_DOUBLE_EQ(a.faces.front().area_rad2, 0.25);
}

TEST(SingularityMapGrid, TorusWithoutLimitsHasFourArmRegions) {
  // On the whole torus the two elbow circles cut it into two annuli and the two shoulder
  // curves (each crossing every elbow circle once) cut each annulus in two: 4 regions,
  // one per sign pattern (shoulder, elbow).
  const KinematicParameters p = params();
  const GridRegions g = flood_fill_regions(p, JointBox{-kPi, kPi, -kPi, kPi}, 600, 600, true);
  ASSERT_EQ(g.regions.size(), 4u);
  int patterns = 0;
  for (const GridRegion& r : g.regions) patterns |= 1 << r.pattern;
  EXPECT_EQ(patterns, 0xF);
}

}  // namespace
}  // namespace puma::singularity_map
