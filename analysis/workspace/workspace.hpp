// The workspace analysis of the PUMA 560 (issue 6) as one pure computation: options in,
// results out (no files, no clock; outputs do not depend on the thread count).
//
//  - 3-D: wrist-centre and tool positions of joint vectors uniform in the joint limits, and
//    the wrist centre with joints 1-3 free; regularized alpha-shape volume and convex-hull
//    volume at N, 4N, 16N, ... samples (nested: each level extends the previous one), with
//    the relative change between levels and the error against the reference where one exists
//    (analytic 4 pi/3 (R^3 - r^3) with joints 1-3 free; quadrature under the limits; a
//    Monte-Carlo estimate by inverse kinematics as a third opinion).
//  - 2-D sections: the arm plane (theta1 = 0, the vertical plane y0 = d2 + d3 parallel to
//    x0 z0 that contains the arm) with joints 2, 3 free (the annulus) and under the limits,
//    and horizontal planes z0 = h of the wrist-centre workspace (points drawn uniformly in the
//    plane and kept when the inverse kinematics reaches them within the limits); alpha-shape
//    areas against the analytic annulus or the quadrature.
//  - The dexterous region: positions where every one of K test orientations is reachable
//    within all six joint limits (fractions for the first K/4, K/2 and K orientations).
//  - The distance to singularity: sigma_min of J_0W over random joint vectors, and maps of
//    sigma_min and of the reachable-orientation fraction on the arm plane.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "alpha_shapes.hpp"
#include "analytic.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"
#include "sampling.hpp"

namespace puma::workspace {

struct Options {
  std::size_t samples = 10000;  // N: level k has N 4^k samples
  int levels = 3;
  std::uint64_t seed = 1;
  int threads = 2;
  double tool_length_m = 0.1;  // l6 of the tool positions and the dexterity test
  double alpha_3d_m = 0.1;     // alpha radius of the 3-D shapes
  double alpha_2d_m = 0.05;    // alpha radius of the sections
  std::vector<double> heights_m = {-0.4, 0.0, 0.4};  // horizontal sections, z0 (m)
  int orientations = 64;                             // K, the dexterity test
  std::size_t dexterity_positions = 2000;
  double map_cell_m = 0.02;        // cell of the arm-plane maps
  int reference_intervals = 4000;  // quadrature intervals in r or x (volume: a quarter in z)
  bool meshes = true;              // keep the finest 3-D boundaries for export
};

// Throws std::invalid_argument naming the option that is out of range.
void validate(const Options& o);

struct Level {
  std::size_t samples = 0;  // points drawn (for the horizontal sections: candidates in the plane)
  std::size_t points = 0;   // points in the shape (sections: the reachable candidates)
  double value = 0;         // alpha-shape area (m^2) or volume (m^3)
  double hull = 0;          // convex hull area or volume
  double relative_change = 0;            // (value - previous level's) / value; 0 at the first level
  std::optional<double> relative_error;  // (value - reference) / reference
};

struct Study {
  std::string name;
  std::string description;
  std::string unit;  // "m^3" or "m^2"
  double alpha_m = 0;
  std::optional<double> reference;
  std::string reference_method;
  std::optional<double> monte_carlo;  // rejection estimate at the finest level
  double monte_carlo_stderr = 0;
  std::vector<Level> levels;
};

struct Solid {
  Study study;
  AlphaShape3 finest;  // meshes when Options::meshes
};

struct Section {
  Study study;
  std::string plane;    // "arm plane y0 = d2 + d3 (theta1 = 0)" or "z0 = h"
  std::string axes[2];  // what the 2-D coordinates are
  std::vector<std::array<Eigen::Vector2d, 2>> boundary;  // finest alpha-shape boundary
  std::vector<Eigen::Vector2d> points;                   // the finest level's points
  std::optional<Annulus> annulus;                        // the analytic boundary, if any
  // Arm plane, joints free: the extreme distances of the samples to the shoulder point.
  std::optional<double> min_radius_m, max_radius_m;
};

// A scalar map on a grid of the arm plane (x1 along columns, z along rows; NaN: unreachable).
struct Map {
  double x0_m = 0, z0_m = 0, cell_m = 0;  // centre of cell (0, 0)
  int nx = 0, nz = 0;
  std::vector<double> value;  // row-major, row = z index
  double at(int ix, int iz) const { return value[static_cast<std::size_t>(iz) * nx + ix]; }
};

struct Dexterity {
  int orientations = 0;
  std::size_t positions = 0;
  std::vector<int> tested;              // K/4, K/2, K (distinct, increasing)
  std::vector<double> fraction_tool;    // dexterous fraction of the sampled tool positions
  std::vector<double> fraction_wrist;   // same with l6 = 0 (tool point at the wrist centre)
  Map map;                              // reachable fraction of the K orientations (tool)
  std::size_t map_reachable_cells = 0;  // some orientation reachable
  std::size_t map_dexterous_cells = 0;  // all K reachable
  // The exact test of the wrist centre (l6 = 0, reachability.hpp), when the limits allow it:
  // the dexterous fraction of the same sampled wrist centres, the largest margin among them,
  // and a map of the margin on the arm plane (>= 0: dexterous).
  std::optional<double> exact_fraction_wrist;
  double exact_max_margin = 0;
  Map margin_map;
  std::size_t margin_map_dexterous_cells = 0;
};

struct Singularity {
  std::size_t samples = 0;
  std::vector<std::pair<double, double>> quantiles;  // (q, sigma_min quantile)
  std::vector<std::pair<double, double>> below;      // (threshold, fraction below)
  Map map;  // max over the in-plane configurations of sigma_min at (0, th2, th3, 0, pi/2, 0)
};

struct Result {
  Options options;
  std::vector<Solid> solids;
  std::vector<Section> sections;
  Dexterity dexterity;
  Singularity singularity;
};

// Progress of a long stage: (stage name, done, total).
using Progress = std::function<void(const std::string&, std::size_t, std::size_t)>;

// The whole analysis for the kinematic parameters p (their joint limits and, replaced by
// o.tool_length_m, their tool). Throws std::invalid_argument on bad options.
Result run_workspace(const KinematicParameters& p, const Options& o, const Progress& progress = {});

// ---- the building blocks (also used by the tests) ----

// Wrist centres (or tool points, l6 of p) of samples [0, n) of the stream, q uniform in box.
std::vector<Eigen::Vector3d> sample_wrist_centres(const KinematicParameters& p, const JointBox& box,
                                                  std::uint64_t seed, Stream stream, std::size_t n,
                                                  int threads);
std::vector<Eigen::Vector3d> sample_tool_points(const KinematicParameters& p, const JointBox& box,
                                                std::uint64_t seed, Stream stream, std::size_t n,
                                                int threads);
// The planar wrist centre (arm_plane_wrist) of theta2, theta3 uniform in the box.
std::vector<Eigen::Vector2d> sample_arm_plane(const KinematicParameters& p, const JointBox& box,
                                              std::uint64_t seed, Stream stream, std::size_t n,
                                              int threads);

// Candidates uniform in the square |x|, |y| <= half_width_m of the plane z0 = z_m; `reachable`
// (same length) tells which the wrist centre reaches with joints 1-3 in the box.
struct PlaneSample {
  std::vector<Eigen::Vector2d> candidates;
  std::vector<char> reachable;
};
PlaneSample sample_horizontal_plane(const KinematicParameters& p, const JointBox& box, double z_m,
                                    double half_width_m, std::uint64_t seed, std::size_t n,
                                    int threads);

// The alpha shapes of growing prefixes of `points`: level k uses the first used[k] points
// (drawn[k] samples drawn for them), with the relative change to the previous level and the
// error against `reference`.
std::vector<Level> volume_levels(const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<std::size_t>& drawn,
                                 const std::vector<std::size_t>& used, double alpha_m,
                                 std::optional<double> reference, AlphaShape3* finest = nullptr,
                                 bool finest_meshes = false);
std::vector<Level> area_levels(const std::vector<Eigen::Vector2d>& points,
                               const std::vector<std::size_t>& drawn,
                               const std::vector<std::size_t>& used, double alpha_m,
                               std::optional<double> reference, AlphaShape2* finest = nullptr);

// N, 4N, 16N, ... (`levels` terms).
std::vector<std::size_t> level_sizes(std::size_t base, int levels);

}  // namespace puma::workspace
