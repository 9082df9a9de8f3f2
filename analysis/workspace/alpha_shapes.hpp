// Boundaries of sampled point sets with CGAL: the regularized alpha shape (Edelsbrunner &
// Mücke) in 2-D and 3-D, its area or volume, and the convex hull. The only file that
// includes CGAL (its headers dominate compile time).
//
// Alpha is given as a radius (m): a Delaunay triangle (tetrahedron) belongs to the shape when
// its circumradius is at most alpha_m (CGAL's alpha is the squared radius). For points dense
// in a region whose complement is a union of balls of radius alpha_m, the shape's area
// (volume) converges to the region's as the sample grows; a hole or concavity narrower
// than alpha_m is filled.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace puma::workspace {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
};

struct AlphaShape2 {
  double alpha_m = 0;
  double area_m2 = 0;       // sum of the interior Delaunay triangles
  double hull_area_m2 = 0;  // convex hull: every finite Delaunay triangle
  std::size_t points = 0;
  std::size_t interior_triangles = 0;
  // Boundary edges (regular edges of the regularized shape), each oriented with the
  // interior on its left.
  std::vector<std::array<Eigen::Vector2d, 2>> boundary;
};

// Throws std::invalid_argument when alpha_m is not positive and finite or fewer than 3
// points are given.
AlphaShape2 alpha_shape_2(const std::vector<Eigen::Vector2d>& points, double alpha_m);

struct AlphaShape3 {
  double alpha_m = 0;
  double volume_m3 = 0;       // sum of the interior Delaunay tetrahedra
  double hull_volume_m3 = 0;  // convex hull: every finite Delaunay tetrahedron
  double boundary_area_m2 = 0;
  std::size_t points = 0;
  std::size_t interior_cells = 0;
  TriangleMesh boundary;  // the regular facets (filled when meshes are asked for)
  TriangleMesh hull;      // the convex hull's facets (idem)
};

// Throws std::invalid_argument when alpha_m is not positive and finite or fewer than 4
// points are given.
AlphaShape3 alpha_shape_3(const std::vector<Eigen::Vector3d>& points, double alpha_m,
                          bool with_meshes);

}  // namespace puma::workspace
