#include "sphere_placement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "parallel.hpp"
#include "puma560/control/task_coordinates.hpp"
#include "puma560/control/task_reference.hpp"
#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/kinematics/euler_zyz.hpp"
#include "puma560/sim/plant.hpp"

namespace puma::normal_mobility {

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr std::uint64_t kPlacementStream = 2;

}  // namespace

double placement_margin(const SpherePathMobility& m, const PlacementCriteria& c) noexcept;

namespace {

// A whole number of units in [lo, hi] (in units), returned as that number / per_unit: the
// decimal value a scenario file spells exactly (e.g. 0.45 m, not 0.45 + rounding).
double grid_value(SplitMix64& g, double lo, double hi, double per_unit = 1) {
  const auto first = static_cast<std::int64_t>(std::ceil(lo * per_unit - 1e-9));
  const auto last = static_cast<std::int64_t>(std::floor(hi * per_unit + 1e-9));
  const auto count = static_cast<std::uint64_t>(last - first + 1);
  return static_cast<double>(first + static_cast<std::int64_t>(g.next() % count)) / per_unit;
}

bool better(const PlacementCandidate& a, const PlacementCandidate& b, const PlacementCriteria& c) {
  const double ma = placement_margin(a.path, c), mb = placement_margin(b.path, c);
  if (ma != mb) return ma > mb;
  return a.index < b.index;
}

}  // namespace

SpherePathMobility sphere_path_mobility(const Model& model, const SphereTaskParameters& p,
                                        double sample_period_s) {
  const SphereTrajectory traj = make_sphere_trajectory(p);  // validates
  const SphereTaskReference reference(traj);
  DynamicModel dm = dynamic_model(model);  // rotor inertias on, as the plant
  dm.kinematics = kinematic_parameters(model, p.tool_length_m);
  SpherePathMobility out;
  ReachabilityOptions ro;  // make_experiment's branch and continuation
  ro.sample_period_s = sample_period_s;
  // A coarse screening period allows proportionally larger joint steps.
  ro.max_joint_step_rad *= std::max(1.0, sample_period_s / 0.01);
  ro.on_sample = [&](double t, const TaskSample&, const JointVector& q) {
    if (t < traj.contact_time_s) return;
    const ReferenceSample ref = reference.sample(t);
    ++out.contact_samples;
    ForceMobility m;
    try {
      const TaskCoordinates c = task_coordinates(dm.kinematics, kAllJoints, ControlSpace::spatial,
                                                 ref, q, JointVector::Zero(), false);
      m = force_mobility(dm, kAllJoints, q, c);
    } catch (const std::domain_error&) {
      ++out.failed_samples;
      return;
    }
    if (out.contact_samples == 1) {
      out.at_contact_point = m;
      out.q_contact_rad = q;
    }
    const double ratio = m.euclidean_per_kg / m.unconstrained_per_kg;
    if (m.euclidean_per_kg < out.min_mu_per_kg) {
      out.min_mu_per_kg = m.euclidean_per_kg;
      out.min_mu_time_s = t;
    }
    if (ratio < out.min_ratio) {
      out.min_ratio = ratio;
      out.min_ratio_time_s = t;
    }
    out.min_weighted_per_kg = std::min(out.min_weighted_per_kg, m.inertia_weighted_per_kg);
    out.min_unconstrained_per_kg = std::min(out.min_unconstrained_per_kg, m.unconstrained_per_kg);
    out.max_unconstrained_per_kg = std::max(out.max_unconstrained_per_kg, m.unconstrained_per_kg);
  };
  const KinematicParameters kp = kinematic_parameters(model, p.tool_length_m);
  out.reachability = check_reachability(
      kp, [&](double t) { return sphere_task_sample(traj, t); }, 0.0, traj.end_time_s, ro);
  return out;
}

double placement_margin(const SpherePathMobility& m, const PlacementCriteria& c) noexcept {
  return std::min(m.min_mu_per_kg / c.min_mu_per_kg, m.min_ratio / c.min_ratio);
}

bool meets(const SpherePathMobility& m, const PlacementCriteria& c) noexcept {
  return puma::meets(m.reachability, c.reachability) && m.contact_samples > 0 &&
         m.failed_samples == 0 && m.min_ratio >= c.min_ratio && m.min_mu_per_kg >= c.min_mu_per_kg;
}

SphereTaskParameters placed_sphere_task(const SphereTaskParameters& base,
                                        const SpherePlacement& s) {
  const SphereTrajectory b = make_sphere_trajectory(base);
  const Eigen::Vector3d d_c = b.R_contact_0.transpose() * (b.p_start_0_m - b.p_contact_0_m);
  const Eigen::Matrix3d R_rel = b.R_contact_0.transpose() * b.R_start_0;
  SphereTaskParameters p = base;
  p.sphere_centre_0_m = s.centre_0_m;
  p.sphere_radius_m = s.radius_m;
  p.u_start_rad = s.u_start_rad;
  p.u_end_rad = s.u_start_rad + (base.u_end_rad - base.u_start_rad);
  p.v_start_rad = s.v_start_rad;
  p.v_end_rad = s.v_start_rad + (base.v_end_rad - base.v_start_rad);
  const Eigen::Matrix3d R_contact = sphere_contact_rotation(p.u_start_rad, p.v_start_rad);
  const Eigen::Vector3d p_contact =
      p.sphere_centre_0_m + p.sphere_radius_m * sphere_normal(p.u_start_rad, p.v_start_rad);
  p.approach_start_0_m = p_contact + R_contact * d_c;
  p.approach_start_orientation = euler_zyz_from_rotation(R_contact * R_rel).angles;
  return p;
}

SphereTaskParameters old_sphere_task() {
  SphereTaskParameters p;
  p.sphere_centre_0_m = Eigen::Vector3d(0.45, 0.60, 0.20);
  p.sphere_radius_m = 0.15;
  p.approach_start_0_m = Eigen::Vector3d(0.31, 0.44, 0.41);
  p.approach_start_orientation = EulerZyz{1.24, 2.51, 1.15};
  p.u_start_rad = 0.8;
  p.u_end_rad = 1.1;
  p.v_start_rad = 4.0;
  p.v_end_rad = 4.8;
  return p;
}

PlacementSearch place_sphere(const Model& model, const SphereTaskParameters& base,
                             const PlacementSearchOptions& o) {
  if (o.candidates < 1) throw std::invalid_argument("place sphere: candidates must be >= 1");
  if (o.threads < 1) throw std::invalid_argument("place sphere: threads must be >= 1");
  const double du = base.u_end_rad - base.u_start_rad;
  const double u_margin = std::asin(o.criteria.reachability.min_euler_sin_beta);
  // u between its ends stays in [u_margin, pi - u_margin].
  const double u_lo = std::max(u_margin, u_margin - du);
  const double u_hi = std::min(std::numbers::pi - u_margin, std::numbers::pi - u_margin - du);
  const auto n = static_cast<std::size_t>(o.candidates);
  std::vector<PlacementCandidate> all(n);
  analysis::parallel_for(n, o.threads, [&](std::size_t i) {
    SplitMix64 g = analysis::sample_generator(o.seed, kPlacementStream, i);
    PlacementCandidate& c = all[i];
    c.index = i;
    SpherePlacement& s = c.placement;
    for (int k = 0; k < 3; ++k)
      s.centre_0_m[k] = grid_value(g, o.centre_lower_0_m[k], o.centre_upper_0_m[k], 100);
    s.radius_m = grid_value(g, 0.10, 0.20, 100);
    s.u_start_rad = kDeg * grid_value(g, u_lo / kDeg, u_hi / kDeg);
    s.v_start_rad = kDeg * grid_value(g, 0, 359);
    if (std::hypot(s.centre_0_m.x(), s.centre_0_m.y()) < s.radius_m + o.base_axis_clearance_m) {
      c.meets = false;
      return;
    }
    try {
      c.path = sphere_path_mobility(model, placed_sphere_task(base, s), o.screen_period_s);
      c.meets = meets(c.path, o.criteria);
    } catch (const std::invalid_argument&) {
      c.meets = false;  // e.g. the carried approach start enters the sphere: not a candidate
    }
  });
  PlacementSearch r;
  r.options = o;
  std::vector<PlacementCandidate> screened;
  for (const PlacementCandidate& c : all)
    if (c.meets) screened.push_back(c);
  r.screened_pass = static_cast<int>(screened.size());
  const auto by_margin = [&](const PlacementCandidate& a, const PlacementCandidate& b) {
    return better(a, b, o.criteria);
  };
  std::sort(screened.begin(), screened.end(), by_margin);
  if (static_cast<int>(screened.size()) > o.finalists) screened.resize(o.finalists);
  analysis::parallel_for(screened.size(), o.threads, [&](std::size_t i) {
    PlacementCandidate& c = screened[i];
    c.path = sphere_path_mobility(model, placed_sphere_task(base, c.placement), 0.01);
    c.meets = meets(c.path, o.criteria);
  });
  std::sort(screened.begin(), screened.end(), [&](const auto& a, const auto& b) {
    if (a.meets != b.meets) return a.meets;
    return by_margin(a, b);
  });
  for (const PlacementCandidate& c : screened)
    if (c.meets) ++r.dense_pass;
  r.top = screened;
  if (!screened.empty() && screened.front().meets) {
    r.found = true;
    r.best = screened.front();
    r.task = placed_sphere_task(base, r.best.placement);
  }
  return r;
}

}  // namespace puma::normal_mobility
