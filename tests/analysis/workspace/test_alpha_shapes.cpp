// The CGAL boundaries on point sets with known answers: a sampled annulus (the alpha shape
// keeps the hole, its area converges to pi (R^2 - r^2) with a tolerance that shrinks with N),
// a sampled ball (the convex hull volume converges to 4/3 pi r^3 from below), and the
// exported meshes (closed, outward).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "alpha_shapes.hpp"
#include "sampling.hpp"

namespace {

using namespace puma::workspace;
constexpr double kPi = std::numbers::pi;

// n points uniform in the annulus r <= |p| <= R (rejection from the square).
std::vector<Eigen::Vector2d> annulus_points(double r, double R, std::size_t n, std::uint64_t seed) {
  std::vector<Eigen::Vector2d> pts;
  for (std::uint64_t i = 0; pts.size() < n; ++i) {
    SplitMix64 g = sample_generator(seed, Stream::test, i);
    const Eigen::Vector2d p(R * (2 * g.uniform() - 1), R * (2 * g.uniform() - 1));
    if (p.norm() >= r && p.norm() <= R) pts.push_back(p);
  }
  return pts;
}

std::vector<Eigen::Vector3d> ball_points(double r, std::size_t n, std::uint64_t seed) {
  std::vector<Eigen::Vector3d> pts;
  for (std::uint64_t i = 0; pts.size() < n; ++i) {
    SplitMix64 g = sample_generator(seed, Stream::test, i);
    const Eigen::Vector3d p(r * (2 * g.uniform() - 1), r * (2 * g.uniform() - 1),
                            r * (2 * g.uniform() - 1));
    if (p.norm() <= r) pts.push_back(p);
  }
  return pts;
}

TEST(AlphaShape2, AreaOfASampledAnnulusConvergesToTheAnnulusArea) {
  const double r = 0.5, R = 1, exact = kPi * (R * R - r * r), alpha = 0.1;
  // The missing boundary strip shrinks like the gap between boundary samples, about
  // 1 / sqrt(N): the tolerance is 4 / sqrt(N) relative (0.089 at N = 2000, 0.022 at 32000;
  // measured 0.050 and 0.0082), and the finer sample must be closer. A shape that filled the
  // hole would be 33 % off.
  double previous_error = 1;
  for (const std::size_t n : {2000u, 32000u}) {
    const AlphaShape2 a = alpha_shape_2(annulus_points(r, R, n, 7), alpha);
    const double error = std::abs(a.area_m2 - exact) / exact;
    EXPECT_LT(error, 4 / std::sqrt(static_cast<double>(n)))
        << "N = " << n << ", area " << a.area_m2;
    EXPECT_LT(a.area_m2, exact) << "N = " << n;  // inscribed: the shape lies inside the annulus
    EXPECT_LT(error, previous_error) << "N = " << n;
    previous_error = error;
    // The convex hull fills the hole: it tends to pi R^2, not to the annulus.
    EXPECT_GT(a.hull_area_m2, exact + 0.9 * kPi * r * r) << "N = " << n;
  }
}

TEST(AlphaShape2, BoundaryHasTheInteriorOnItsLeftAndEncloses) {
  const AlphaShape2 a = alpha_shape_2(annulus_points(0.5, 1, 8000, 3), 0.1);
  ASSERT_FALSE(a.boundary.empty());
  // Green's theorem over the oriented boundary gives the area of the shape.
  double twice_area = 0;
  for (const auto& e : a.boundary) twice_area += e[0].x() * e[1].y() - e[1].x() * e[0].y();
  EXPECT_NEAR(0.5 * twice_area, a.area_m2, 1e-9 * a.area_m2);
}

TEST(AlphaShape2, RejectsABadAlphaOrTooFewPoints) {
  const std::vector<Eigen::Vector2d> three = {{0, 0}, {1, 0}, {0, 1}};
  EXPECT_THROW(alpha_shape_2(three, 0), std::invalid_argument);
  EXPECT_THROW(alpha_shape_2(three, NAN), std::invalid_argument);
  EXPECT_THROW(alpha_shape_2({{0, 0}, {1, 0}}, 1), std::invalid_argument);
  EXPECT_NEAR(alpha_shape_2(three, 10).area_m2, 0.5, 1e-15);
}

TEST(ConvexHull3, VolumeOfASampledBallConvergesToFourThirdsPiRCubed) {
  const double r = 0.5, exact = 4 * kPi / 3 * r * r * r;
  // The hull of points inside the ball is inside it; the deficit of a random polytope in a
  // smooth convex body of R^d falls like N^(-2/(d+1)) (Rényi-Sulanke, Wieacker), N^(-1/2) in
  // 3-D: measured 4.5 / sqrt(N), the tolerance is 6 / sqrt(N) (0.13 at 2000, 0.034 at 32000).
  double previous_error = 1;
  for (const std::size_t n : {2000u, 32000u}) {
    const AlphaShape3 a = alpha_shape_3(ball_points(r, n, 11), 0.1, false);
    const double error = (exact - a.hull_volume_m3) / exact;
    EXPECT_GT(error, 0) << "N = " << n;
    EXPECT_LT(error, 6 / std::sqrt(static_cast<double>(n)))
        << "N = " << n << ", hull " << a.hull_volume_m3;
    EXPECT_LT(error, previous_error);
    previous_error = error;
    EXPECT_LE(a.volume_m3, a.hull_volume_m3 * (1 + 1e-12));  // the alpha shape is part of the hull
  }
}

TEST(AlphaShape3, VolumeGrowsWithAlphaTowardsTheHull) {
  // Alpha complexes are nested: a larger alpha keeps every tetrahedron of a smaller one. The
  // hull is not reached exactly at any finite alpha (flat tetrahedra on the hull have huge
  // circumradii).
  const std::vector<Eigen::Vector3d> pts = ball_points(0.5, 3000, 5);
  double previous = 0, hull = 0;
  for (const double alpha : {0.05, 0.1, 0.2, 1.0, 100.0}) {
    const AlphaShape3 a = alpha_shape_3(pts, alpha, false);
    EXPECT_GE(a.volume_m3, previous) << "alpha " << alpha;
    EXPECT_LE(a.volume_m3, a.hull_volume_m3) << "alpha " << alpha;
    previous = a.volume_m3;
    hull = a.hull_volume_m3;
  }
  EXPECT_NEAR(previous, hull, 1e-5 * hull);
}

TEST(AlphaShape3, MeshesAreClosedAndOutward) {
  const AlphaShape3 a = alpha_shape_3(ball_points(0.5, 4000, 9), 0.15, true);
  for (const TriangleMesh* m : {&a.boundary, &a.hull}) {
    ASSERT_FALSE(m->triangles.empty());
    // Closed and consistently oriented: every directed edge is matched by its reverse.
    std::map<std::pair<int, int>, int> directed;
    double signed_volume = 0;
    for (const auto& t : m->triangles) {
      for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
      signed_volume += m->vertices[t[0]].dot(m->vertices[t[1]].cross(m->vertices[t[2]])) / 6;
    }
    for (const auto& [e, count] : directed) {
      EXPECT_EQ(count, 1);
      EXPECT_EQ(directed.count({e.second, e.first}), 1u);
    }
    // Outward normals: the divergence theorem gives the enclosed volume with a + sign.
    EXPECT_NEAR(signed_volume, m == &a.hull ? a.hull_volume_m3 : a.volume_m3, 1e-9);
  }
}

}  // namespace
