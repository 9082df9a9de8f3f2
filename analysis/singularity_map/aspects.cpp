#include "aspects.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "grid_regions.hpp"
#include "puma560/kinematics/singularities.hpp"
#include "puma560/model/angles.hpp"
#include "sampling.hpp"

namespace puma::singularity_map {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNearSingular_m = 1e-9;  // label check: skip closer configurations
constexpr double kGenericMargin = 1e-6;   // cuspidality check: |factor| below this is not generic

bool same_configuration(const JointVector& a, const JointVector& b, double tol) noexcept {
  for (int j = 0; j < kDof; ++j)
    if (angle_distance(a[j], b[j]) > tol) return false;
  return true;
}

JointVector random_configuration(const KinematicParameters& p, SplitMix64& rng) noexcept {
  JointVector q;
  for (int j = 0; j < kDof; ++j) q[j] = rng.uniform(p.lower_limit_rad[j], p.upper_limit_rad[j]);
  return q;
}

// of(q) for `samples` configurations q uniform in the joint limits, sample i drawn from
// sample_rng(seed, stream, i) alone, so the results (in index order) do not depend on `threads`.
template <class OfConfiguration>
auto over_random_configurations(const KinematicParameters& p, int samples, std::uint64_t seed,
                                Stream stream, int threads, const std::string& progress_label,
                                OfConfiguration of) {
  std::vector<decltype(of(JointVector{}))> out(static_cast<std::size_t>(std::max(0, samples)));
  parallel_for(
      out.size(), threads,
      [&](std::size_t i) {
        SplitMix64 rng = sample_rng(seed, stream, i);
        out[i] = of(random_configuration(p, rng));
      },
      progress_label);
  return out;
}

bool inside_polygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& x) noexcept {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > x.y()) != (b.y() > x.y()) &&
        x.x() < (b.x() - a.x()) * (x.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

// Signed distance-like margin of a configuration from the singular set: the smallest
// |factor| (m for the arm factors, dimensionless s5 scaled by a2 to be comparable).
double singular_margin(const KinematicParameters& p, const JointVector& q) noexcept {
  const SingularFactors f = singular_factors(p, q);
  return std::min({std::abs(f.shoulder_m), std::abs(f.elbow_m), std::abs(f.wrist) * p.a2_m});
}

}  // namespace

std::string to_string(const ArmLabel& l) {
  return std::string(l.shoulder == Shoulder::left ? "left" : "right") +
         (l.elbow == Elbow::up ? "/up" : "/down");
}

ArmLabel label_from_factors(double shoulder_factor_m, double elbow_factor_m) noexcept {
  ArmLabel l;
  l.shoulder = shoulder_factor_m > 0 ? Shoulder::left : Shoulder::right;
  const bool opposite = (shoulder_factor_m > 0) != (elbow_factor_m > 0);
  l.elbow = opposite ? Elbow::up : Elbow::down;
  return l;
}

std::optional<IkBranch> ik_branch_of(const KinematicParameters& p, const JointVector& q) {
  const IkResult r = inverse_kinematics(p, forward_kinematics(p, q));
  for (int i = 0; i < r.count; ++i)
    if (same_configuration(r.solutions[i].q_rad, q, 1e-9)) return r.solutions[i].branch;
  return std::nullopt;
}

FaceLocator::FaceLocator(const std::vector<ArrangementFace>& faces) : faces_(faces) {
  for (const ArrangementFace& f : faces) {
    Box b{f.outer[0].x(), f.outer[0].x(), f.outer[0].y(), f.outer[0].y()};
    for (const Eigen::Vector2d& v : f.outer) {
      b.x0 = std::min(b.x0, v.x());
      b.x1 = std::max(b.x1, v.x());
      b.y0 = std::min(b.y0, v.y());
      b.y1 = std::max(b.y1, v.y());
    }
    bounds_.push_back(b);
  }
}

int FaceLocator::locate(const Eigen::Vector2d& x) const noexcept {
  for (std::size_t i = 0; i < faces_.size(); ++i) {
    const Box& b = bounds_[i];
    if (x.x() < b.x0 || x.x() > b.x1 || x.y() < b.y0 || x.y() > b.y1) continue;
    if (!inside_polygon(faces_[i].outer, x)) continue;
    bool in_hole = false;
    for (const auto& h : faces_[i].holes) in_hole = in_hole || inside_polygon(h, x);
    if (!in_hole) return static_cast<int>(i);
  }
  return -1;
}

std::vector<WristInterval> wrist_intervals(const KinematicParameters& p) {
  const double lo = p.lower_limit_rad[4], hi = p.upper_limit_rad[4];
  std::vector<double> cuts = {lo};
  for (double k = std::floor(lo / kPi) + 1; k * kPi < hi; k += 1) cuts.push_back(k * kPi);
  cuts.push_back(hi);
  std::vector<WristInterval> out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (!(cuts[i + 1] > cuts[i])) continue;
    const double mid = 0.5 * (cuts[i] + cuts[i + 1]);
    out.push_back({cuts[i], cuts[i + 1], std::sin(mid) > 0 ? Wrist::no_flip : Wrist::flip});
  }
  return out;
}

int wrist_interval_of(const std::vector<WristInterval>& w, double theta5) noexcept {
  for (std::size_t i = 0; i < w.size(); ++i)
    if (theta5 >= w[i].theta5_min_rad && theta5 <= w[i].theta5_max_rad) return static_cast<int>(i);
  return -1;
}

std::vector<FaceLabel> label_faces(const KinematicParameters& p,
                                   const std::vector<ArrangementFace>& faces) {
  std::vector<FaceLabel> out;
  for (const ArrangementFace& f : faces) {
    const double t2 = f.interior_point.x(), t3 = f.interior_point.y();
    FaceLabel l;
    l.from_factors = label_from_factors(shoulder_factor(p, t2, t3), elbow_factor(p, t3));
    l.pattern = sign_pattern(p, t2, t3);
    // A generic wrist, well inside the limits; the arm label does not depend on it.
    const JointVector q = (JointVector() << 0.1, t2, t3, 0.3, 0.6, -0.4).finished();
    if (const auto b = ik_branch_of(p, q)) {
      l.ik = {b->shoulder, b->elbow};
      l.ik_found = true;
    }
    out.push_back(l);
  }
  return out;
}

LabelConstancy check_label_constancy(const KinematicParameters& p,
                                     const std::vector<ArrangementFace>& faces,
                                     const std::vector<FaceLabel>& labels, int samples,
                                     std::uint64_t seed, int threads) {
  const FaceLocator locator(faces);
  struct One {
    int face = -1;
    int outcome = 0;  // 0 match, 1 mismatch, 2 unlocated, 3 near singular, 4 IK failure
  };
  const std::vector<One> results = over_random_configurations(
      p, samples, seed, Stream::label_constancy, threads, "label constancy",
      [&](const JointVector& q) {
        One r;
        if (singular_margin(p, q) < kNearSingular_m) {
          r.outcome = 3;
          return r;
        }
        r.face = locator.locate({q[1], q[2]});
        if (r.face < 0) {
          r.outcome = 2;
          return r;
        }
        const auto b = ik_branch_of(p, q);
        if (!b) {
          r.outcome = 4;
          return r;
        }
        r.outcome = ArmLabel{b->shoulder, b->elbow} == labels[r.face].ik ? 0 : 1;
        return r;
      });
  LabelConstancy out;
  out.samples.assign(faces.size(), 0);
  out.mismatches.assign(faces.size(), 0);
  for (const One& r : results) {
    if (r.outcome == 2) ++out.unlocated;
    if (r.outcome == 3) ++out.near_singular;
    if (r.outcome == 4) ++out.ik_failures;
    if (r.outcome <= 1) {
      ++out.samples[r.face];
      out.mismatches[r.face] += r.outcome;
    }
  }
  return out;
}

CuspidalityCheck check_non_cuspidality(const KinematicParameters& p,
                                       const std::vector<ArrangementFace>& faces,
                                       const std::vector<FaceLabel>& labels, int samples,
                                       std::uint64_t seed, int threads) {
  const FaceLocator locator(faces);
  const std::vector<WristInterval> wrist = wrist_intervals(p);
  const std::size_t n_aspects = faces.size() * wrist.size();
  struct One {
    bool generic = false;
    int in_limit = 0;
    int max_in_one = 0;
    bool recovered = false;
    int label_mismatches = 0, unlocated = 0, theta6_double = 0;
    std::vector<int> aspects;  // aspects holding a solution
    bool torus_generic = false, torus_eight = false, torus_violation = false;
    JointVector q = JointVector::Zero();
  };
  const std::vector<One> results = over_random_configurations(
      p, samples, seed, Stream::cuspidality, threads, "non-cuspidality", [&](const JointVector& q) {
        const Pose X = forward_kinematics(p, q);
        One r;
        r.q = q;

        // On the torus: every solution, no limits.
        const IkResult all = inverse_kinematics(p, X);
        bool torus_generic = all.status == IkStatus::regular;
        for (int s = 0; s < all.count && torus_generic; ++s)
          torus_generic = singular_margin(p, all.solutions[s].q_rad) >= kGenericMargin;
        if (torus_generic) {
          r.torus_generic = true;
          r.torus_eight = all.count == 8;
          std::array<int, 8> per_pattern{};
          for (int s = 0; s < all.count; ++s) {
            const SingularFactors f = singular_factors(p, all.solutions[s].q_rad);
            ++per_pattern[(f.shoulder_m > 0) | ((f.elbow_m > 0) << 1) | ((f.wrist > 0) << 2)];
          }
          r.torus_violation = *std::max_element(per_pattern.begin(), per_pattern.end()) > 1;
        }

        // Inside the limits: the aspects of the box.
        IkOptions opt;
        opt.apply_joint_limits = true;
        const IkResult in = inverse_kinematics(p, X, opt);
        bool generic = in.status == IkStatus::regular && torus_generic;
        for (int s = 0; s < in.count && generic; ++s)
          generic = singular_margin(p, in.solutions[s].q_rad) >= kGenericMargin;
        if (!generic) return r;
        r.generic = true;
        r.in_limit = in.count;
        std::vector<int> count(n_aspects, 0);
        for (int s = 0; s < in.count; ++s) {
          const IkSolution& sol = in.solutions[s];
          if (same_configuration(sol.q_rad, q, 1e-7)) r.recovered = true;
          const double t6 = sol.q_rad[5];
          if (t6 + 2 * kPi <= p.upper_limit_rad[5] || t6 - 2 * kPi >= p.lower_limit_rad[5])
            ++r.theta6_double;
          const int face = locator.locate({sol.q_rad[1], sol.q_rad[2]});
          const int w = wrist_interval_of(wrist, sol.q_rad[4]);
          if (face < 0 || w < 0) {
            ++r.unlocated;
            continue;
          }
          if (!(ArmLabel{sol.branch.shoulder, sol.branch.elbow} == labels[face].ik) ||
              sol.branch.wrist != wrist[w].wrist)
            ++r.label_mismatches;
          const int a = face * static_cast<int>(wrist.size()) + w;
          if (++count[a] == 1) r.aspects.push_back(a);
          r.max_in_one = std::max(r.max_in_one, count[a]);
        }
        return r;
      });

  CuspidalityCheck out;
  out.poses = static_cast<std::int64_t>(results.size());
  out.aspect_reached.assign(n_aspects, 0);
  for (const One& r : results) {
    out.torus_generic += r.torus_generic;
    out.torus_eight += r.torus_eight;
    out.torus_violations += r.torus_violation;
    if (!r.generic) continue;
    ++out.generic;
    ++out.in_limit_solutions[std::min(r.in_limit, 8)];
    if (r.max_in_one > 1) {
      if (out.violations == 0) out.first_violation_q = r.q;
      ++out.violations;
    }
    out.max_in_one_aspect = std::max(out.max_in_one_aspect, r.max_in_one);
    out.generating_recovered += r.recovered;
    out.label_mismatches += r.label_mismatches;
    out.unlocated += r.unlocated;
    out.theta6_double_cover += r.theta6_double;
    for (int a : r.aspects) ++out.aspect_reached[a];
  }
  return out;
}

}  // namespace puma::singularity_map
