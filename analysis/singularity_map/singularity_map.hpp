// The singularity_map analysis as one library call (issue 6): the det J check, the
// arrangement of the singular curves in the (theta2, theta3) joint-limit box and its
// refinement study, the grid flood-fill cross-check (box and torus), the aspects' labels
// and their constancy, the non-cuspidality check, and the Cartesian images. main.cpp
// parses options and writes files; the tests call this directly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "arrangement.hpp"
#include "aspects.hpp"
#include "cartesian_images.hpp"
#include "determinant_check.hpp"
#include "grid_regions.hpp"
#include "singular_curves.hpp"

namespace puma::singularity_map {

struct MapOptions {
  int samples = 100000;  // det J states, label-constancy points and IK poses, each
  std::uint64_t seed = 1;
  int threads = 2;              // does not change any result
  int grid = 1000;              // flood-fill cells per side
  double tolerance_rad = 1e-7;  // polyline deviation bound of the default arrangement
};

// The arrangement rebuilt with another curve tolerance: the face count must not change
// and the areas only within the approximation bounds.
struct RefinementLevel {
  double tolerance_rad = 0;
  double deviation_bound_rad = 0;
  double area_error_bound_rad2 = 0;
  int curve_segments = 0;
  std::size_t faces = 0;
  std::vector<double> areas_rad2;   // in the order of the default arrangement's faces
                                    // (matched by interior point), empty if counts differ
  double max_area_change_rad2 = 0;  // vs the default arrangement
};

// One arrangement face matched with its grid region.
struct GridMatch {
  int region = -1;  // index into grid.regions, -1 if none
  double area_difference_rad2 = 0;
  double allowed_rad2 = 0;  // grid tolerance + the polyline area bound
  bool ok = false;          // bijective match, same sign pattern, area within allowed
};

struct MapResults {
  std::string model_origin;
  double tool_length_m = 0;
  MapOptions options;
  DeterminantCheck determinant;
  JointBox box;
  SingularCurves curves;
  Arrangement arrangement;
  std::vector<RefinementLevel> refinement;
  std::vector<FaceLabel> labels;
  GridRegions grid;
  std::vector<GridMatch> grid_match;  // per face
  bool grid_agrees = false;           // same count and every match ok
  GridRegions torus_grid;             // the whole torus (no limits), periodic flood fill
  std::vector<WristInterval> wrist;
  LabelConstancy label_constancy;
  CuspidalityCheck cuspidality;
  std::vector<SingularSurface> surfaces;
  std::size_t aspects_6d() const noexcept { return arrangement.faces.size() * wrist.size(); }
};

// Runs every step; progress on stderr. Throws std::invalid_argument for bad options.
MapResults run_singularity_map(const Model& model, const MapOptions& options);

}  // namespace puma::singularity_map
