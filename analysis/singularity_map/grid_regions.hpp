// The independent check of the arrangement: the sign pattern of the two arm factors of
// det J at the centres of a fine grid over the joint box, and its 4-connected regions
// (flood fill). Each region is one aspect seen at the grid's resolution; its area is its
// cell count times the cell area.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "singular_curves.hpp"

namespace puma::singularity_map {

// Bit 0: shoulder factor > 0; bit 1: elbow factor > 0 (a zero counts as negative).
int sign_pattern(const KinematicParameters& p, double theta2, double theta3) noexcept;

struct GridRegion {
  int pattern = 0;
  std::size_t cells = 0;
  double area_rad2 = 0;
  // The area uncertainty at this resolution: cell area times the number of cells, in the
  // region or 4-adjacent to it, whose corners do not all share their centre's pattern
  // (the cells a curve crosses).
  double area_tolerance_rad2 = 0;
  Eigen::Vector2d representative = Eigen::Vector2d::Zero();  // a cell centre of the region,
                                                             // the one nearest its centroid
};

struct GridRegions {
  int n2 = 0, n3 = 0;  // cells along theta2 and theta3
  double cell_area_rad2 = 0;
  std::size_t crossed_cells = 0;
  std::vector<GridRegion> regions;  // in raster order of their first cell
};

// With `periodic`, opposite sides of the box are glued (the box should then be one period,
// 2 pi x 2 pi: the torus without joint limits). Throws std::invalid_argument unless
// n2, n3 >= 2.
GridRegions flood_fill_regions(const KinematicParameters& p, const JointBox& box, int n2, int n3,
                               bool periodic = false);

}  // namespace puma::singularity_map
