#include "workspace.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/output/number_format.hpp"
#include "reachability.hpp"

namespace puma::workspace {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

double relative(double value, double reference) { return (value - reference) / reference; }

void fill_changes(std::vector<Level>& levels, std::optional<double> reference) {
  for (std::size_t k = 0; k < levels.size(); ++k) {
    Level& l = levels[k];
    l.relative_change = k == 0 || l.value == 0 ? 0 : (l.value - levels[k - 1].value) / l.value;
    if (reference && *reference != 0) l.relative_error = relative(l.value, *reference);
  }
}

// The progress callback of one stage.
std::function<void(std::size_t, std::size_t)> stage(const Progress& progress,
                                                    const std::string& name) {
  if (!progress) return {};
  return [progress, name](std::size_t done, std::size_t total) { progress(name, done, total); };
}

// The grid of the arm-plane maps: square cells covering |x1|, |z| <= extent.
Map empty_map(double extent_m, double cell_m) {
  Map m;
  m.cell_m = cell_m;
  m.nx = m.nz = std::max(1, static_cast<int>(std::ceil(2 * extent_m / cell_m)));
  m.x0_m = m.z0_m = -0.5 * m.nx * cell_m + 0.5 * cell_m;
  m.value.assign(static_cast<std::size_t>(m.nx) * m.nz, kNaN);
  return m;
}

// The centre of cell c of an arm-plane map, in frame 0 (the plane y0 = o_m).
Eigen::Vector3d cell_centre(const Map& m, std::size_t c, double o_m) {
  const int ix = static_cast<int>(c % static_cast<std::size_t>(m.nx));
  const int iz = static_cast<int>(c / static_cast<std::size_t>(m.nx));
  return {m.x0_m + ix * m.cell_m, o_m, m.z0_m + iz * m.cell_m};
}

// Every cell of `m` set to value(x), x its centre (cell_centre), on `threads` threads.
template <class CellValue>
void fill_map(Map& m, double o_m, int threads, CellValue value,
              const std::function<void(std::size_t, std::size_t)>& progress) {
  parallel_for(
      0, m.value.size(), threads,
      [&](std::size_t c) { m.value[c] = value(cell_centre(m, c, o_m)); }, progress);
}

// of(q) for n configurations q uniform in `box`, sample i from (seed, stream, i) alone.
template <class Of>
auto sample_configurations(const JointBox& box, std::uint64_t seed, Stream stream, std::size_t n,
                           int threads, Of of,
                           const std::function<void(std::size_t, std::size_t)>& progress = {}) {
  std::vector<decltype(of(JointVector{}))> out(n);
  parallel_for(
      0, n, threads,
      [&](std::size_t i) {
        SplitMix64 g = sample_generator(seed, stream, i);
        out[i] = of(uniform_joint_vector(box, g));
      },
      progress);
  return out;
}

double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return kNaN;
  const std::size_t i =
      static_cast<std::size_t>(std::llround(q * static_cast<double>(sorted.size() - 1)));
  return sorted[std::min(i, sorted.size() - 1)];
}

}  // namespace

void validate(const Options& o) {
  require(o.samples >= 100 && o.samples <= 100'000'000, "--samples must be between 100 and 1e8");
  require(o.levels >= 1 && o.levels <= 8, "--levels must be between 1 and 8");
  // The largest level holds N 4^(L-1) points, each in the alpha shape's triangulation: the
  // product is the memory (1e4 x 4^7 was std::bad_alloc), bounded on its own.
  require(static_cast<double>(o.samples) * std::pow(4.0, o.levels - 1) <= 1e7,
          "--samples N and --levels L: the largest level, N 4^(L-1), must be at most 1e7 samples");
  require(o.threads >= 1 && o.threads <= 256, "--threads must be between 1 and 256");
  require(std::isfinite(o.tool_length_m) && o.tool_length_m >= 0 && o.tool_length_m <= 1,
          "--tool must be a length in [0, 1] m");
  require(std::isfinite(o.alpha_3d_m) && o.alpha_3d_m > 0 && o.alpha_3d_m <= 1,
          "--alpha3 must be in (0, 1] m");
  require(std::isfinite(o.alpha_2d_m) && o.alpha_2d_m > 0 && o.alpha_2d_m <= 1,
          "--alpha2 must be in (0, 1] m");
  require(!o.heights_m.empty() && o.heights_m.size() <= 100, "--heights takes 1 to 100 heights");
  for (std::size_t i = 0; i < o.heights_m.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      require(o.heights_m[i] != o.heights_m[j], "--heights: a height given twice");
  for (const double h : o.heights_m)
    require(std::isfinite(h) && std::abs(h) <= 2, "--heights must be within [-2, 2] m");
  require(o.orientations >= 1 && o.orientations <= 100000,
          "--orientations must be between 1 and 1e5");
  require(o.dexterity_positions >= 1 && o.dexterity_positions <= 10'000'000,
          "--dexterity-positions must be between 1 and 1e7");
  // About 9 s per 1e6 orientation tests: 1e8 is a quarter of an hour (1e12 was 100 days).
  require(static_cast<double>(o.orientations) * static_cast<double>(o.dexterity_positions) <= 1e8,
          "--orientations K and --dexterity-positions M: K M must be at most 1e8 tests");
  require(std::isfinite(o.map_cell_m) && o.map_cell_m >= 0.002 && o.map_cell_m <= 0.5,
          "--map-cell must be in [0.002, 0.5] m");
  require(o.reference_intervals >= 16 && o.reference_intervals <= 10'000'000,
          "reference quadrature intervals must be between 16 and 1e7");
}

std::vector<std::size_t> level_sizes(std::size_t base, int levels) {
  std::vector<std::size_t> n;
  n.reserve(static_cast<std::size_t>(std::max(levels, 0)));
  for (int k = 0; k < levels; ++k) n.push_back(base << (2 * k));
  return n;
}

std::vector<Eigen::Vector3d> sample_wrist_centres(const KinematicParameters& p, const JointBox& box,
                                                  std::uint64_t seed, Stream stream, std::size_t n,
                                                  int threads) {
  return sample_configurations(box, seed, stream, n, threads,
                               [&p](const JointVector& q) { return wrist_centre(p, q); });
}

std::vector<Eigen::Vector3d> sample_tool_points(const KinematicParameters& p, const JointBox& box,
                                                std::uint64_t seed, Stream stream, std::size_t n,
                                                int threads) {
  return sample_configurations(box, seed, stream, n, threads, [&p](const JointVector& q) {
    return Eigen::Vector3d(forward_kinematics(p, q).translation());
  });
}

std::vector<Eigen::Vector2d> sample_arm_plane(const KinematicParameters& p, const JointBox& box,
                                              std::uint64_t seed, Stream stream, std::size_t n,
                                              int threads) {
  return sample_configurations(box, seed, stream, n, threads, [&p](const JointVector& q) {
    return Eigen::Vector2d(arm_plane_wrist(p, q[1], q[2]));
  });
}

PlaneSample sample_horizontal_plane(const KinematicParameters& p, const JointBox& box, double z_m,
                                    double half_width_m, std::uint64_t seed, std::size_t n,
                                    int threads) {
  const KinematicParameters wrist = wrist_centre_parameters(p, box);
  // Each height its own stream of candidates (the height's bits mixed into the seed).
  std::uint64_t z_bits = 0;
  std::memcpy(&z_bits, &z_m, sizeof z_bits);
  const std::uint64_t plane_seed = SplitMix64{seed ^ z_bits}.next();
  PlaneSample s;
  s.candidates.resize(n);
  s.reachable.resize(n);
  parallel_for(0, n, threads, [&](std::size_t i) {
    SplitMix64 g = sample_generator(plane_seed, Stream::horizontal, i);
    const double x = half_width_m * (2 * g.uniform() - 1), y = half_width_m * (2 * g.uniform() - 1);
    s.candidates[i] = {x, y};
    s.reachable[i] = wrist_centre_reachable(wrist, {x, y, z_m}) ? 1 : 0;
  });
  return s;
}

std::vector<Level> volume_levels(const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<std::size_t>& drawn,
                                 const std::vector<std::size_t>& used, double alpha_m,
                                 std::optional<double> reference, AlphaShape3* finest,
                                 bool finest_meshes) {
  std::vector<Level> levels;
  for (std::size_t k = 0; k < used.size(); ++k) {
    require(used[k] <= points.size(), "a level uses more points than were sampled");
    const std::vector<Eigen::Vector3d> prefix(
        points.begin(), points.begin() + static_cast<std::ptrdiff_t>(used[k]));
    const bool last = k + 1 == used.size();
    AlphaShape3 a = alpha_shape_3(prefix, alpha_m, last && finest_meshes);
    levels.push_back({drawn[k], used[k], a.volume_m3, a.hull_volume_m3, 0, std::nullopt});
    if (last && finest) *finest = std::move(a);
  }
  fill_changes(levels, reference);
  return levels;
}

std::vector<Level> area_levels(const std::vector<Eigen::Vector2d>& points,
                               const std::vector<std::size_t>& drawn,
                               const std::vector<std::size_t>& used, double alpha_m,
                               std::optional<double> reference, AlphaShape2* finest) {
  std::vector<Level> levels;
  for (std::size_t k = 0; k < used.size(); ++k) {
    require(used[k] <= points.size(), "a level uses more points than were sampled");
    const std::vector<Eigen::Vector2d> prefix(
        points.begin(), points.begin() + static_cast<std::ptrdiff_t>(used[k]));
    AlphaShape2 a = alpha_shape_2(prefix, alpha_m);
    levels.push_back({drawn[k], used[k], a.area_m2, a.hull_area_m2, 0, std::nullopt});
    if (k + 1 == used.size() && finest) *finest = std::move(a);
  }
  fill_changes(levels, reference);
  return levels;
}

namespace {

// What the studies of one run share: the model with the tool of the options, the level sizes
// (N, 4N, ...), the joint boxes, and the extent of the wrist-centre workspace.
struct Setup {
  KinematicParameters p;
  std::vector<std::size_t> sizes;
  std::size_t n_max = 0;  // the finest level's sample count
  JointBox limits, free_arm;
  Annulus annulus;     // the planar wrist centre of the free arm (about the shoulder point)
  double o_m = 0;      // shoulder offset d2 + d3 [m]
  double rho_max = 0;  // farthest wrist centre from z0 [m]
  int nr = 0;          // reference quadrature intervals
  std::string limits_text = "joint limits of the model";
};

Setup make_setup(const KinematicParameters& p_model, const Options& o) {
  Setup w;
  w.p = p_model;
  w.p.tool_length_m = o.tool_length_m;
  w.sizes = level_sizes(o.samples, o.levels);
  w.n_max = w.sizes.back();
  w.limits = joint_limit_box(w.p);
  w.free_arm = free_arm_box(w.p);
  w.annulus = planar_wrist_annulus(w.p);
  w.o_m = w.p.shoulder_offset_m();
  w.rho_max = std::hypot(w.annulus.outer_m, w.o_m);
  w.nr = o.reference_intervals;
  return w;
}

// The Monte-Carlo estimate of a study: `hits` of `draws` uniform draws in a box of measure
// `box` (m^3 or m^2) were inside; the estimate and its standard error (binomial).
void set_monte_carlo(Study& study, std::size_t hits, std::size_t draws, double box) {
  const double f = static_cast<double>(hits) / static_cast<double>(draws);
  study.monte_carlo = f * box;
  study.monte_carlo_stderr = box * std::sqrt(f * (1 - f) / static_cast<double>(draws));
}

// A 3-D study named `name`, in m^3 at the alpha of the options (levels still to add).
Solid solid_study(const std::string& name, const std::string& description, const Options& o) {
  Solid s;
  s.study.name = name;
  s.study.description = description;
  s.study.unit = "m^3";
  s.study.alpha_m = o.alpha_3d_m;
  return s;
}

// The alpha-shape volumes of pts at every sample size, against s.study.reference where set.
void add_volume_levels(Solid& s, const std::vector<Eigen::Vector3d>& pts, const Setup& w,
                       const Options& o, const Progress& progress, const std::string& stage) {
  if (progress) progress(stage, 0, 1);
  s.study.levels =
      volume_levels(pts, w.sizes, w.sizes, o.alpha_3d_m, s.study.reference, &s.finest, o.meshes);
}

// 3-D: the wrist centre under the joint limits (joints 1-3 inside them): alpha shapes, the
// quadrature reference and a Monte-Carlo estimate by the analytic inverse kinematics.
Solid wrist_centre_solid(const Setup& w, const Options& o, const Progress& progress) {
  const KinematicParameters& p = w.p;
  const JointBox& limits = w.limits;
  const Annulus& annulus = w.annulus;
  const double rho_max = w.rho_max;
  const int nr = w.nr;
  const std::size_t n_max = w.n_max;
  const std::vector<Eigen::Vector3d> pts =
      sample_wrist_centres(p, limits, o.seed, Stream::wrist, n_max, o.threads);
  Solid s = solid_study("wrist_centre", "wrist centre p_0W, q uniform in the " + w.limits_text, o);
  if (progress) progress("wrist-centre volume reference (quadrature)", 0, 1);
  s.study.reference = wrist_volume_reference(p, limits, std::max(16, nr / 4), nr, o.threads);
  s.study.reference_method =
      "quadrature: horizontal slices int X M(X) dX (exact arcs of theta1, closed-form planar "
      "IK membership), " +
      std::to_string(std::max(16, nr / 4)) + " x " + std::to_string(nr) + " midpoint cells";
  // Monte Carlo: candidates uniform in the box |x|, |y| <= rho_max, |z| <= R, kept when the
  // analytic inverse kinematics reaches them with joints 1-3 inside the limits.
  const KinematicParameters wrist = wrist_centre_parameters(p, limits);
  std::vector<char> hit(n_max);
  parallel_for(
      0, n_max, o.threads,
      [&](std::size_t i) {
        SplitMix64 g = sample_generator(o.seed, Stream::monte_carlo, i);
        const Eigen::Vector3d c(rho_max * (2 * g.uniform() - 1), rho_max * (2 * g.uniform() - 1),
                                annulus.outer_m * (2 * g.uniform() - 1));
        hit[i] = wrist_centre_reachable(wrist, c) ? 1 : 0;
      },
      stage(progress, "wrist-centre Monte-Carlo volume (IK)"));
  std::size_t hits = 0;
  for (const char h : hit) hits += static_cast<std::size_t>(h);
  const double box_volume = 4 * rho_max * rho_max * 2 * annulus.outer_m;
  set_monte_carlo(s.study, hits, n_max, box_volume);
  add_volume_levels(s, pts, w, o, progress, "wrist-centre alpha shapes");
  return s;
}

// 3-D: the wrist centre with joints 1-3 free over the full circle, against the analytic shell.
Solid free_arm_wrist_centre_solid(const Setup& w, const Options& o, const Progress& progress) {
  const std::vector<Eigen::Vector3d> pts =
      sample_wrist_centres(w.p, w.free_arm, o.seed, Stream::wrist_free, w.n_max, o.threads);
  Solid s =
      solid_study("wrist_centre_free_arm",
                  "wrist centre p_0W, joints 1-3 uniform over the full circle (no limits)", o);
  s.study.reference = free_arm_wrist_volume(w.p);
  s.study.reference_method =
      "analytic: 4 pi/3 (R^3 - r^3), R = a2 + sqrt(a3^2 + d4^2), r = |a2 - sqrt(a3^2 + d4^2)|";
  add_volume_levels(s, pts, w, o, progress, "free-arm wrist-centre alpha shapes");
  return s;
}

// 3-D: the tool point under the joint limits (no closed-form reference).
Solid tool_point_solid(const Setup& w, const Options& o, const Progress& progress) {
  const std::vector<Eigen::Vector3d> pts =
      sample_tool_points(w.p, w.limits, o.seed, Stream::tool, w.n_max, o.threads);
  Solid s = solid_study("tool",
                        "tool point p_0E (l6 = " + significant(o.tool_length_m, 6) +
                            " m), q uniform in the " + w.limits_text,
                        o);
  s.study.reference_method = "none (no closed form with the wrist limits)";
  add_volume_levels(s, pts, w, o, progress, "tool-point alpha shapes");
  return s;
}

// 2-D: the arm plane, joints 2-3 free (against the annulus) or under the limits (against
// the quadrature).
Section arm_plane_section(const Setup& w, const Options& o, const Progress& progress, bool free) {
  const KinematicParameters& p = w.p;
  const JointBox& limits = w.limits;
  const JointBox& free_arm = w.free_arm;
  const Annulus& annulus = w.annulus;
  const int nr = w.nr;
  const std::size_t n_max = w.n_max;
  const std::vector<std::size_t>& sizes = w.sizes;
  const std::string& limits_text = w.limits_text;
  const JointBox& box = free ? free_arm : limits;
  const std::vector<Eigen::Vector2d> pts = sample_arm_plane(
      p, box, o.seed, free ? Stream::arm_plane_free : Stream::arm_plane, n_max, o.threads);
  Section s;
  s.plane = "arm plane y0 = d2 + d3 (theta1 = 0)";
  s.axes[0] = "x1 = x0 (m)";
  s.axes[1] = "z0 (m)";
  s.study.name = free ? "arm_plane_free" : "arm_plane";
  s.study.description =
      free ? "planar wrist centre, theta2 and theta3 uniform over the full circle"
           : "planar wrist centre, theta2 and theta3 uniform in the " + limits_text;
  s.study.unit = "m^2";
  s.study.alpha_m = o.alpha_2d_m;
  if (free) {
    s.annulus = annulus;
    s.study.reference = annulus.area_m2();
    s.study.reference_method = "analytic: annulus pi (R^2 - r^2) about the shoulder point";
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (const Eigen::Vector2d& x : pts) {
      lo = std::min(lo, x.norm());
      hi = std::max(hi, x.norm());
    }
    s.min_radius_m = lo;
    s.max_radius_m = hi;
  } else {
    s.study.reference = arm_plane_area_reference(p, box, 256 * nr);
    s.study.reference_method =
        "quadrature: int r m(r) dr, m(r) exact (arcs of theta2 per elbow solution), " +
        std::to_string(256 * nr) + " midpoint intervals";
  }
  if (progress) progress("arm-plane alpha shapes", 0, 1);
  AlphaShape2 finest;
  s.study.levels = area_levels(pts, sizes, sizes, o.alpha_2d_m, s.study.reference, &finest);
  s.boundary = std::move(finest.boundary);
  s.points = pts;
  return s;
}

// 2-D: the horizontal section z0 = h of the wrist-centre workspace under the limits.
Section horizontal_section(const Setup& w, const Options& o, const Progress& progress, double h) {
  const KinematicParameters& p = w.p;
  const JointBox& limits = w.limits;
  const double rho_max = w.rho_max;
  const int nr = w.nr;
  const std::size_t n_max = w.n_max;
  const std::vector<std::size_t>& sizes = w.sizes;
  const std::string& limits_text = w.limits_text;
  const PlaneSample ps = sample_horizontal_plane(p, limits, h, rho_max, o.seed, n_max, o.threads);
  std::vector<Eigen::Vector2d> pts;
  std::vector<std::size_t> used;
  for (std::size_t i = 0, k = 0; i < n_max; ++i) {
    if (ps.reachable[i]) pts.push_back(ps.candidates[i]);
    if (i + 1 == sizes[k]) {
      used.push_back(pts.size());
      ++k;
    }
  }
  Section s;
  s.plane = "z0 = " + significant(h, 6) + " m";
  s.axes[0] = "x0 (m)";
  s.axes[1] = "y0 (m)";
  s.study.name = "horizontal_z" + significant(h, 6);
  s.study.description = "wrist centre in the plane z0 = " + significant(h, 6) +
                        " m, candidates uniform in |x0|, |y0| <= " + significant(rho_max, 6) +
                        " m kept when the IK reaches them inside the " + limits_text;
  s.study.unit = "m^2";
  s.study.alpha_m = o.alpha_2d_m;
  s.study.reference = wrist_horizontal_area_reference(p, limits, h, 64 * nr);
  s.study.reference_method =
      "quadrature: int X M(X) dX (exact arcs of theta1, closed-form planar IK membership), " +
      std::to_string(64 * nr) + " midpoint intervals";
  const double square = 4 * rho_max * rho_max;
  set_monte_carlo(s.study, pts.size(), n_max, square);
  if (progress) progress("horizontal section " + s.plane, 0, 1);
  bool enough = true;
  for (const std::size_t u : used) enough = enough && u >= 3;
  if (enough) {
    AlphaShape2 finest;
    s.study.levels = area_levels(pts, sizes, used, o.alpha_2d_m, s.study.reference, &finest);
    s.boundary = std::move(finest.boundary);
  }
  s.points = std::move(pts);
  return s;
}

// Dexterity: the fraction of sampled positions (tool point and wrist centre) reachable in every
// test orientation, its map on the arm plane, and the exact wrist-centre test when the limits
// allow it.
Dexterity dexterity(const Setup& w, const Options& o, const Progress& progress) {
  const KinematicParameters& p = w.p;
  Dexterity d;
  const std::vector<Eigen::Matrix3d> R = test_orientations(o.seed, o.orientations);
  d.orientations = o.orientations;
  d.positions = o.dexterity_positions;
  for (const int t : {o.orientations / 4, o.orientations / 2, o.orientations})
    if (t >= 1 && (d.tested.empty() || t > d.tested.back())) d.tested.push_back(t);
  KinematicParameters at_wrist = p;
  at_wrist.tool_length_m = 0;
  // How many test orientations, in order, each sampled position reaches: {tool, wrist centre}.
  const std::vector<std::array<int, 2>> prefix = sample_configurations(
      w.limits, o.seed, Stream::dexterity, d.positions, o.threads,
      [&](const JointVector& q) {
        return std::array{
            reachable_orientation_prefix(p, forward_kinematics(p, q).translation(), R),
            reachable_orientation_prefix(at_wrist, wrist_centre(p, q), R)};
      },
      stage(progress, "dexterity of sampled positions"));
  for (const int t : d.tested) {
    std::size_t nt = 0, nw = 0;
    for (const std::array<int, 2>& reached : prefix) {
      nt += reached[0] >= t ? 1 : 0;
      nw += reached[1] >= t ? 1 : 0;
    }
    d.fraction_tool.push_back(static_cast<double>(nt) / static_cast<double>(d.positions));
    d.fraction_wrist.push_back(static_cast<double>(nw) / static_cast<double>(d.positions));
  }
  d.map = empty_map(w.annulus.outer_m + o.tool_length_m + o.map_cell_m, o.map_cell_m);
  fill_map(
      d.map, w.o_m, o.threads,
      [&](const Eigen::Vector3d& x) {
        const int n = reachable_orientation_count(p, x, R);
        return n == 0 ? kNaN : static_cast<double>(n) / o.orientations;
      },
      stage(progress, "dexterity map"));
  for (const double v : d.map.value) {
    if (std::isnan(v)) continue;
    ++d.map_reachable_cells;
    if (v == 1) ++d.map_dexterous_cells;
  }
  bool exact = true;
  try {
    wrist_dexterity_exact(p, wrist_centre(p, JointVector::Zero()));
  } catch (const std::invalid_argument&) {
    exact = false;  // limits without the structure the exact test needs
  }
  if (exact) {
    const std::vector<double> margin = sample_configurations(
        w.limits, o.seed, Stream::dexterity, d.positions, o.threads,
        [&p](const JointVector& q) { return wrist_dexterity_exact(p, wrist_centre(p, q)).margin; },
        stage(progress, "exact wrist dexterity of sampled positions"));
    std::size_t n = 0;
    d.exact_max_margin = -INFINITY;
    for (const double m : margin) {
      n += m >= 0 ? 1 : 0;
      d.exact_max_margin = std::max(d.exact_max_margin, m);
    }
    d.exact_fraction_wrist = static_cast<double>(n) / static_cast<double>(d.positions);
    d.margin_map = empty_map(w.annulus.outer_m + o.map_cell_m, o.map_cell_m);
    fill_map(
        d.margin_map, w.o_m, o.threads,
        [&p](const Eigen::Vector3d& x) {
          const WristDexterity wd = wrist_dexterity_exact(p, x);
          return wd.arm_solutions == 0 ? kNaN : wd.margin;
        },
        stage(progress, "exact wrist dexterity map"));
    for (const double v : d.margin_map.value) d.margin_map_dexterous_cells += v >= 0 ? 1 : 0;
  }
  return d;
}

// Distance to singularity: quantiles of the smallest singular value of the wrist Jacobian at
// random configurations and its best value over the arm plane.
Singularity distance_to_singularity(const Setup& w, const Options& o, const Progress& progress) {
  const KinematicParameters& p = w.p;
  Singularity s;
  s.samples = o.samples;
  std::vector<double> sorted = sample_configurations(
      w.limits, o.seed, Stream::sigma, s.samples, o.threads,
      [&p](const JointVector& q) { return sigma_min_wrist(p, q); },
      stage(progress, "sigma_min of random configurations"));
  std::sort(sorted.begin(), sorted.end());
  for (const double q : {0.0, 0.01, 0.1, 0.5, 0.9, 0.99, 1.0})
    s.quantiles.emplace_back(q, quantile(sorted, q));
  for (const double t : {1e-3, 1e-2, 5e-2}) {
    const auto it = std::lower_bound(sorted.begin(), sorted.end(), t);
    s.below.emplace_back(
        t, static_cast<double>(it - sorted.begin()) / static_cast<double>(sorted.size()));
  }
  const KinematicParameters wrist = wrist_centre_parameters(p, w.limits);
  s.map = empty_map(w.annulus.outer_m + o.map_cell_m, o.map_cell_m);
  fill_map(
      s.map, w.o_m, o.threads,
      [&](const Eigen::Vector3d& x) {
        double best = kNaN;
        for (JointVector q : wrist_centre_solutions(wrist, x)) {
          q[3] = 0;
          q[4] = std::numbers::pi / 2;  // the wrist farthest from its own singularity (s5 = 1)
          q[5] = 0;
          const double v = sigma_min_wrist(p, q);
          if (std::isnan(best) || v > best) best = v;
        }
        return best;
      },
      stage(progress, "sigma_min map"));
  return s;
}

}  // namespace

Result run_workspace(const KinematicParameters& p_model, const Options& o,
                     const Progress& progress) {
  validate(o);
  const Setup w = make_setup(p_model, o);
  Result result;
  result.options = o;
  result.solids.push_back(wrist_centre_solid(w, o, progress));
  result.solids.push_back(free_arm_wrist_centre_solid(w, o, progress));
  result.solids.push_back(tool_point_solid(w, o, progress));
  for (const bool free : {true, false})
    result.sections.push_back(arm_plane_section(w, o, progress, free));
  for (const double h : o.heights_m)
    result.sections.push_back(horizontal_section(w, o, progress, h));
  result.dexterity = dexterity(w, o, progress);
  result.singularity = distance_to_singularity(w, o, progress);
  return result;
}

}  // namespace puma::workspace
