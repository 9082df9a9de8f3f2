// The arrangement of the singular curves inside the joint-limit box, built with CGAL's 2-D
// arrangements (exact predicates and constructions, segment traits, over the polylines of
// singular_curves.hpp), and its bounded faces: the aspects of the arm (Chablat & Wenger
// 1998), i.e. the connected regions of the box where no arm factor of det J vanishes.
// This is the only file that includes CGAL; the faces come back as plain polygons.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "singular_curves.hpp"

namespace puma::singularity_map {

struct ArrangementFace {
  std::vector<Eigen::Vector2d> outer;               // counter-clockwise, (theta2, theta3) rad
  std::vector<std::vector<Eigen::Vector2d>> holes;  // clockwise
  double area_rad2 = 0;  // computed exactly on the arrangement's coordinates, then rounded
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  // A point deep inside (the chord midpoint farthest from the boundary, over a few heights),
  // confirmed to lie in this face by CGAL's point location.
  Eigen::Vector2d interior_point = Eigen::Vector2d::Zero();
};

struct Arrangement {
  std::size_t vertices = 0, edges = 0;
  std::size_t input_segments = 0;      // box sides + curve segments inserted
  std::vector<ArrangementFace> faces;  // bounded faces, sorted by centroid (theta2, then theta3)
};

// Inserts the four sides of the box and every piece's segments, and returns the bounded
// faces. Throws std::runtime_error when a face has no interior point CGAL confirms (a
// degenerate face) or when a piece leaves the box.
Arrangement build_arrangement(const JointBox& box, const std::vector<CurvePiece>& pieces);

}  // namespace puma::singularity_map
