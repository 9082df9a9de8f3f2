#include "pose_mobility.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "parallel.hpp"
#include "puma560/control/task_coordinates.hpp"
#include "puma560/kinematics/euler_zyz.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/sim/plant.hpp"
#include "sample_quantile.hpp"

namespace puma::normal_mobility {

namespace {

constexpr std::uint64_t kSampleStream = 1;

}  // namespace

const char* to_string(PoseStatus s) noexcept {
  switch (s) {
    case PoseStatus::evaluated: return "evaluated";
    case PoseStatus::euler_singular: return "euler_singular";
    case PoseStatus::rank_deficient: return "rank_deficient";
  }
  return "?";
}

ReferenceSample tool_frame_contact_reference(const KinematicParameters& kp, const JointVector& q) {
  const Pose X = forward_kinematics(kp, q);
  ReferenceSample ref;
  ref.mode = ControlMode::contact;
  ref.R_c0 = X.linear().transpose();
  TaskSample& d = ref.desired;
  d.phase = TaskPhase::contact;
  d.p_0E_m = X.translation();
  d.R_0E = X.linear();
  d.surface_normal_0 = -X.linear().col(2);
  fill_euler_zyz(d);
  if (!d.euler_defined)
    throw std::domain_error("tool frame reference: R_0E is at the Z-Y-Z Euler singularity");
  return ref;
}

PoseMobility pose_mobility(const DynamicModel& dm, const JointVector& q_rad) {
  if (!q_rad.allFinite()) throw std::invalid_argument("pose mobility: non-finite q");
  PoseMobility p;
  TaskCoordinates c;
  try {
    const ReferenceSample ref = tool_frame_contact_reference(dm.kinematics, q_rad);
    c = task_coordinates(dm.kinematics, kAllJoints, ControlSpace::spatial, ref, q_rad,
                         JointVector::Zero(), false);
  } catch (const std::domain_error&) {
    p.status = PoseStatus::euler_singular;
    return p;
  }
  try {
    p.mobility = force_mobility(dm, kAllJoints, q_rad, c);
  } catch (const std::domain_error&) {
    p.status = PoseStatus::rank_deficient;
    return p;
  }
  p.ratio = p.mobility.euclidean_per_kg / p.mobility.unconstrained_per_kg;
  return p;
}

Proportion wilson_interval(std::int64_t k, std::int64_t n, double z) {
  Proportion p;
  p.k = k;
  p.n = n;
  if (n <= 0) return p;
  const double nn = static_cast<double>(n);
  const double f = static_cast<double>(k) / nn;
  const double z2 = z * z;
  const double centre = (f + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(f * (1 - f) / nn + z2 / (4 * nn * nn));
  p.fraction = f;
  p.lower = std::max(0.0, centre - half);
  p.upper = std::min(1.0, centre + half);
  return p;
}

SampleStudy run_sample_study(const DynamicModel& dm, const SampleStudyOptions& o) {
  if (o.samples < 1) throw std::invalid_argument("sample study: samples must be at least 1");
  if (o.threads < 1) throw std::invalid_argument("sample study: threads must be at least 1");
  const auto n = static_cast<std::size_t>(o.samples);
  std::vector<PoseMobility> results(n);
  const JointVector lo = dm.kinematics.lower_limit_rad, hi = dm.kinematics.upper_limit_rad;
  analysis::parallel_for(n, o.threads, [&](std::size_t i) {
    SplitMix64 g = analysis::sample_generator(o.seed, kSampleStream, i);
    JointVector q;
    for (int j = 0; j < kDof; ++j) q[j] = g.uniform(lo[j], hi[j]);
    results[i] = pose_mobility(dm, q);
  });
  SampleStudy s;
  s.options = o;
  s.drawn = o.samples;
  std::int64_t nonpositive = 0, below = 0;
  std::vector<double> ratios;
  ratios.reserve(n);
  s.min_mu_per_kg = s.min_weighted_per_kg = INFINITY;
  s.max_mu_per_kg = -INFINITY;
  for (const PoseMobility& r : results) {
    if (r.status == PoseStatus::euler_singular) {
      ++s.euler_singular;
      continue;
    }
    if (r.status == PoseStatus::rank_deficient) {
      ++s.rank_deficient;
      continue;
    }
    ++s.evaluated;
    const double mu = r.mobility.euclidean_per_kg;
    if (mu <= 0) ++nonpositive;
    if (mu < kRouthMobilityPerKg) ++below;
    s.min_mu_per_kg = std::min(s.min_mu_per_kg, mu);
    s.max_mu_per_kg = std::max(s.max_mu_per_kg, mu);
    s.min_weighted_per_kg = std::min(s.min_weighted_per_kg, r.mobility.inertia_weighted_per_kg);
    ratios.push_back(r.ratio);
  }
  s.nonpositive = wilson_interval(nonpositive, s.evaluated);
  s.below_routh = wilson_interval(below, s.evaluated);
  std::sort(ratios.begin(), ratios.end());
  for (double p : kQuantiles)
    s.ratio_quantiles.push_back(ratios.empty() ? 0.0 : analysis::quantile(ratios, p));
  return s;
}

SliceMap run_slice_map(const DynamicModel& dm, const SliceOptions& o) {
  if (o.grid < 2) throw std::invalid_argument("slice map: grid must be at least 2");
  if (o.threads < 1) throw std::invalid_argument("slice map: threads must be at least 1");
  if (!std::isfinite(o.theta1_rad) || !std::isfinite(o.theta4_rad) ||
      !std::isfinite(o.theta5_rad) || !std::isfinite(o.theta6_rad))
    throw std::invalid_argument("slice map: non-finite slice angle");
  SliceMap m;
  m.options = o;
  m.theta2_lower_rad = dm.kinematics.lower_limit_rad[1];
  m.theta2_upper_rad = dm.kinematics.upper_limit_rad[1];
  m.theta3_lower_rad = dm.kinematics.lower_limit_rad[2];
  m.theta3_upper_rad = dm.kinematics.upper_limit_rad[2];
  const auto g = static_cast<std::size_t>(o.grid);
  m.cells.resize(g * g);
  const double d2 = (m.theta2_upper_rad - m.theta2_lower_rad) / o.grid;
  const double d3 = (m.theta3_upper_rad - m.theta3_lower_rad) / o.grid;
  analysis::parallel_for(g * g, o.threads, [&](std::size_t k) {
    SliceCell& c = m.cells[k];
    c.theta2_rad = m.theta2_lower_rad + (static_cast<double>(k % g) + 0.5) * d2;
    c.theta3_rad = m.theta3_lower_rad + (static_cast<double>(k / g) + 0.5) * d3;
    const JointVector q = (JointVector() << o.theta1_rad, c.theta2_rad, c.theta3_rad, o.theta4_rad,
                           o.theta5_rad, o.theta6_rad)
                              .finished();
    const PoseMobility p = pose_mobility(dm, q);
    c.status = p.status;
    c.mu_per_kg = p.mobility.euclidean_per_kg;
    c.ratio = p.ratio;
  });
  for (const SliceCell& c : m.cells) {
    if (c.status != PoseStatus::evaluated) continue;
    ++m.evaluated;
    if (c.mu_per_kg <= 0) ++m.nonpositive;
  }
  m.nonpositive_fraction =
      m.evaluated > 0 ? static_cast<double>(m.nonpositive) / static_cast<double>(m.evaluated) : 0;
  return m;
}

}  // namespace puma::normal_mobility
