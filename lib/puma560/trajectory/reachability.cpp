#include "puma560/trajectory/reachability.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "puma560/kinematics/differential_inverse.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "puma560/model/angles.hpp"
#include "puma560/planar/planar_jacobian.hpp"

namespace puma {

namespace {

bool locked_at_zero(const JointVector& q, double tol) {
  for (int j : kLockedJointIndex)
    if (std::abs(remainder_2pi(q[j])) > tol) return false;
  return true;
}

bool same_branch(const IkBranch& a, const IkBranch& b, bool ignore_wrist) {
  return a.shoulder == b.shoulder && a.elbow == b.elbow && (ignore_wrist || a.wrist == b.wrist);
}

void fail(ReachabilityReport& r, double t, const std::string& why) {
  r.reachable = false;
  if (std::isnan(r.first_failure_time_s)) {
    r.first_failure_time_s = t;
    r.first_failure = why;
  }
}

}  // namespace

bool meets(const ReachabilityReport& r, const ReachabilityCriteria& c) noexcept {
  return r.reachable && r.min_sigma_min() >= c.min_sigma_min &&
         r.min_limit_margin_rad >= c.min_limit_margin_rad &&
         r.min_euler_sin_beta >= c.min_euler_sin_beta;
}

ReachabilityReport check_reachability(const KinematicParameters& p, const TaskSampler& sampler,
                                      double t_begin_s, double t_end_s,
                                      const ReachabilityOptions& options) {
  if (!std::isfinite(t_begin_s) || !std::isfinite(t_end_s) || t_end_s < t_begin_s)
    throw std::invalid_argument("reachability: need finite t_begin_s <= t_end_s (got " +
                                std::to_string(t_begin_s) + ", " + std::to_string(t_end_s) + ")");
  if (!(options.sample_period_s > 0) || !std::isfinite(options.sample_period_s))
    throw std::invalid_argument("reachability: sample_period_s must be finite and > 0 (got " +
                                std::to_string(options.sample_period_s) + ")");
  ReachabilityReport r;
  r.planar = options.lock_planar_joints;
  if (r.planar) r.min_sigma_min_planar = std::numeric_limits<double>::infinity();
  const PlanarParameters pp = planar_parameters(p);
  const int steps =
      static_cast<int>(std::ceil((t_end_s - t_begin_s) / options.sample_period_s - 1e-9));
  std::optional<JointVector> previous;
  IkBranch previous_branch{};
  for (int k = 0; k <= steps; ++k) {
    const double t = std::min(t_end_s, t_begin_s + k * options.sample_period_s);
    const TaskSample s = sampler(t);
    ++r.sample_count;
    // |sin beta| of the canonical Euler angles: sqrt(r31^2 + r32^2).
    r.min_euler_sin_beta = std::min(r.min_euler_sin_beta, std::hypot(s.R_0E(2, 0), s.R_0E(2, 1)));

    IkOptions ik;
    ik.apply_joint_limits = true;
    if (previous) ik.seed_rad = previous;
    const IkResult res = inverse_kinematics(p, s.X_0E(), ik);
    const IkSolution* chosen = nullptr;
    for (int i = 0; i < res.count && !chosen; ++i) {
      const IkSolution& cand = res.solutions[i];
      if (options.lock_planar_joints &&
          !locked_at_zero(cand.q_rad, options.locked_joint_tolerance_rad))
        continue;
      if (!previous &&
          !same_branch(cand.branch, options.initial_branch, options.lock_planar_joints))
        continue;
      chosen = &cand;
    }
    if (!chosen) {
      ++r.unreachable_count;
      std::string why = "t = " + std::to_string(t) + " s: IK status " + to_string(res.status) +
                        ", " + std::to_string(res.count) + " solution(s) within limits";
      if (!previous) why += ", none on branch " + to_string(options.initial_branch);
      if (options.lock_planar_joints) why += " with theta1 = theta4 = theta6 = 0";
      fail(r, t, why);
      continue;
    }
    const JointVector q = chosen->q_rad;
    r.max_ik_residual = std::max(r.max_ik_residual, chosen->residual());
    if (previous) {
      const double step = (q - *previous).cwiseAbs().maxCoeff();
      r.max_joint_step_rad = std::max(r.max_joint_step_rad, step);
      if (step > options.max_joint_step_rad) {
        ++r.discontinuity_count;
        fail(r, t,
             "t = " + std::to_string(t) + " s: joint step " + std::to_string(step) +
                 " rad exceeds max_joint_step_rad");
      }
      if (!same_branch(chosen->branch, previous_branch, options.lock_planar_joints))
        ++r.branch_changes;
    } else {
      r.q_start_rad = q;
    }
    r.q_end_rad = q;
    previous = q;
    previous_branch = chosen->branch;
    if (options.on_sample) options.on_sample(t, s, q);

    const double sigma = singular_value_measures(geometric_jacobian(p, q)).sigma_min;
    if (sigma < r.min_sigma_min_J0E) {
      r.min_sigma_min_J0E = sigma;
      r.min_sigma_min_J0E_time_s = t;
    }
    if (options.lock_planar_joints) {
      const double planar_sigma =
          singular_value_measures(planar_jacobian(pp, planar_joints_of(q))).sigma_min;
      if (planar_sigma < r.min_sigma_min_planar) {
        r.min_sigma_min_planar = planar_sigma;
        r.min_sigma_min_planar_time_s = t;
      }
    }
    for (int j = 0; j < kDof; ++j) {
      const double margin = std::min(q[j] - p.lower_limit_rad[j], p.upper_limit_rad[j] - q[j]);
      r.min_limit_margin_per_joint_rad[j] = std::min(r.min_limit_margin_per_joint_rad[j], margin);
      if (margin < r.min_limit_margin_rad) {
        r.min_limit_margin_rad = margin;
        r.min_limit_margin_joint = j + 1;
        r.min_limit_margin_time_s = t;
      }
    }
  }
  return r;
}

ReachabilityReport check_planar_task(const Model& model, const PlanarTaskParameters& params,
                                     ReachabilityOptions options) {
  const KinematicParameters p = kinematic_parameters(model, params.tool_length_m);
  const PlanarTrajectory traj = make_planar_trajectory(params, p.shoulder_offset_m());
  options.lock_planar_joints = true;
  return check_reachability(
      p, [&](double t) { return planar_task_sample(traj, t).cartesian; }, 0.0, traj.end_time_s,
      options);
}

ReachabilityReport check_sphere_task(const Model& model, const SphereTaskParameters& params,
                                     const ReachabilityOptions& options) {
  const KinematicParameters p = kinematic_parameters(model, params.tool_length_m);
  const SphereTrajectory traj = make_sphere_trajectory(params);
  return check_reachability(
      p, [&](double t) { return sphere_task_sample(traj, t); }, 0.0, traj.end_time_s, options);
}

std::string to_string(const ReachabilityReport& r) {
  std::ostringstream o;
  o << "reachable: " << (r.reachable ? "yes" : "no") << " (" << r.sample_count << " samples, "
    << r.unreachable_count << " unreachable, " << r.discontinuity_count << " discontinuities, "
    << r.branch_changes << " branch changes)\n";
  if (!r.reachable) o << "first failure: " << r.first_failure << "\n";
  if (r.planar)
    o << "min sigma_min(planar J): " << r.min_sigma_min_planar
      << " at t = " << r.min_sigma_min_planar_time_s << " s\n";
  o << "min sigma_min(J_0E): " << r.min_sigma_min_J0E << " at t = " << r.min_sigma_min_J0E_time_s
    << " s" << (r.planar ? " (6-DOF, for information: joints 4 and 6 are locked)" : "") << "\n";
  o << "min joint-limit margin: " << r.min_limit_margin_rad << " rad (joint "
    << r.min_limit_margin_joint << ", t = " << r.min_limit_margin_time_s << " s); per joint:";
  for (int j = 0; j < kDof; ++j) o << " " << r.min_limit_margin_per_joint_rad[j];
  o << "\nmin |sin beta| (Euler Z-Y-Z): " << r.min_euler_sin_beta << "\n";
  o << "max joint step: " << r.max_joint_step_rad << " rad; max IK residual: " << r.max_ik_residual
    << "\n";
  return o.str();
}

}  // namespace puma
