#include "singularity_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace puma::singularity_map {

namespace {

void progress(const char* what) { fmt::print(stderr, "singularity_map: {}\n", what); }

std::vector<GridMatch> match_grid(const Arrangement& arr, const std::vector<FaceLabel>& labels,
                                  const GridRegions& grid, double curve_area_bound, bool& agrees) {
  const FaceLocator locator(arr.faces);
  std::vector<GridMatch> m(arr.faces.size());
  agrees = grid.regions.size() == arr.faces.size();
  for (std::size_t r = 0; r < grid.regions.size(); ++r) {
    const int f = locator.locate(grid.regions[r].representative);
    if (f < 0 || m[f].region >= 0) {
      agrees = false;  // a region in no face, or two regions in one face
      continue;
    }
    GridMatch& g = m[f];
    g.region = static_cast<int>(r);
    g.area_difference_rad2 = grid.regions[r].area_rad2 - arr.faces[f].area_rad2;
    g.allowed_rad2 = grid.regions[r].area_tolerance_rad2 + curve_area_bound;
    g.ok = grid.regions[r].pattern == labels[f].pattern &&
           std::abs(g.area_difference_rad2) <= g.allowed_rad2;
  }
  for (const GridMatch& g : m) agrees = agrees && g.ok;
  return m;
}

}  // namespace

MapResults run_singularity_map(const Model& model, const MapOptions& o) {
  if (o.samples < 1) throw std::invalid_argument("--samples must be at least 1");
  if (o.threads < 1) throw std::invalid_argument("--threads must be at least 1");
  if (o.grid < 8) throw std::invalid_argument("--grid must be at least 8");
  if (!(o.tolerance_rad > 0 && o.tolerance_rad < 0.1))
    throw std::invalid_argument("--tolerance must be in (0, 0.1) rad");
  MapResults r;
  r.model_origin = model.origin;
  r.tool_length_m = model.tool_length_m;
  r.options = o;
  const KinematicParameters p = kinematic_parameters(model);

  progress("(1) det J: closed form against the numeric determinant");
  r.determinant = check_determinant(model, {model.tool_length_m, model.tool_length_m + 0.2},
                                    o.samples, o.seed, o.threads);

  progress("(2) singular curves and their CGAL arrangement in the joint-limit box");
  r.box = joint_box(p);
  r.curves = singular_curves(p, r.box, o.tolerance_rad);
  r.arrangement = build_arrangement(r.box, r.curves.pieces);
  r.labels = label_faces(p, r.arrangement.faces);
  r.wrist = wrist_intervals(p);

  progress("(2) refinement study: arrangements at 16x coarser and 16x finer curve tolerance");
  for (double factor : {16.0, 1.0 / 16}) {
    const SingularCurves c = singular_curves(p, r.box, o.tolerance_rad * factor);
    const Arrangement a = build_arrangement(r.box, c.pieces);
    RefinementLevel lvl;
    lvl.tolerance_rad = c.tolerance_rad;
    lvl.deviation_bound_rad = c.deviation_bound_rad;
    lvl.area_error_bound_rad2 = c.area_error_bound_rad2;
    lvl.curve_segments = c.segments;
    lvl.faces = a.faces.size();
    if (lvl.faces == r.arrangement.faces.size()) {
      const FaceLocator loc(a.faces);
      for (const ArrangementFace& f : r.arrangement.faces) {
        const int k = loc.locate(f.interior_point);
        const double area = k >= 0 ? a.faces[k].area_rad2 : std::nan("");
        lvl.areas_rad2.push_back(area);
        lvl.max_area_change_rad2 = std::max(lvl.max_area_change_rad2, std::abs(area - f.area_rad2));
        if (k < 0) lvl.max_area_change_rad2 = std::numeric_limits<double>::infinity();
      }
    }
    r.refinement.push_back(lvl);
  }

  progress("(2) grid flood fill of the factors' sign pattern (box and torus)");
  r.grid = flood_fill_regions(p, r.box, o.grid, o.grid);
  r.grid_match =
      match_grid(r.arrangement, r.labels, r.grid, r.curves.area_error_bound_rad2, r.grid_agrees);
  const double pi = std::numbers::pi;
  r.torus_grid = flood_fill_regions(p, JointBox{-pi, pi, -pi, pi}, o.grid, o.grid, true);

  progress("(2) branch labels inside each aspect");
  r.label_constancy =
      check_label_constancy(p, r.arrangement.faces, r.labels, o.samples, o.seed, o.threads);

  progress("(3) non-cuspidality: IK solutions of random poses, assigned to aspects");
  r.cuspidality =
      check_non_cuspidality(p, r.arrangement.faces, r.labels, o.samples, o.seed, o.threads);

  progress("(4) Cartesian images of the singular curves");
  r.surfaces = cartesian_images(p, r.curves);
  return r;
}

}  // namespace puma::singularity_map
