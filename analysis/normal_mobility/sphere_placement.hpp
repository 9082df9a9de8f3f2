// The sphere placement of the reference 3-D runs (the thesis gives no centre or radius, §3.4):
// the force-loop mobility mu of the thesis' Euclidean (S J_c)^+ DNL law (proofs/hybrid_control.md
// section 7) along the whole contact path of a sphere task, and a deterministic search for a
// placement that keeps it positive with margin while meeting the reachability criteria of
// `puma sim --check` with margin.
//
// Along the path: the desired trajectory is sampled as trajectory/reachability.hpp does (IK
// inside the joint limits, continued from the previous sample from the initial branch of
// make_experiment), and at every contact-mode sample (t >= T1, the contact point included) mu
// is evaluated at the IK solution with the task's compliance frame (the desired tool frame,
// control/task_reference.hpp) and the true inertia with the rotor inertias.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "puma560/control/force_mobility.hpp"
#include "puma560/model/model.hpp"
#include "puma560/trajectory/reachability.hpp"
#include "puma560/trajectory/sphere_task.hpp"

namespace puma::normal_mobility {

struct SpherePathMobility {
  ReachabilityReport reachability;  // of the whole task (approach and contact path)
  int contact_samples = 0;          // samples with t >= T1 where mu was evaluated
  int failed_samples = 0;           // contact samples where mu is undefined (S J_c singular)
  double min_mu_per_kg = std::numeric_limits<double>::infinity();
  double min_mu_time_s = 0;
  double min_ratio = std::numeric_limits<double>::infinity();  // min of mu / (J_n A^-1 J_n^T)
  double min_ratio_time_s = 0;
  double min_weighted_per_kg = std::numeric_limits<double>::infinity();
  double min_unconstrained_per_kg = std::numeric_limits<double>::infinity();
  double max_unconstrained_per_kg = 0;
  ForceMobility at_contact_point;  // t = T1, the end of the approach
  JointVector q_contact_rad = JointVector::Zero();
};

// sample_period_s: the reachability sampling (0.01 s as `puma sim --check`, or coarser for a
// screening pass). Throws std::invalid_argument on bad parameters (validate) or period.
SpherePathMobility sphere_path_mobility(const Model& model, const SphereTaskParameters& p,
                                        double sample_period_s = 0.01);

// The placement criterion (proofs/hybrid_control.md section 7, "Sphere placement"):
//   reachable, inside the joint limits and meeting the `puma sim --check` thresholds with
//   margin (sigma_min(J_0E) >= 0.04, joint-limit margin >= 10 deg, |sin beta| >= sin 20 deg,
//   twice the check's values); and at every contact sample
//   mu_euclidean >= 0.2 J_n A^-1 J_n^T (a fifth of the mobility without the position loop; the
//   planar reference task has 0.19, and is stable) and mu_euclidean >= 5 x 2.0e-3 /kg (five
//   times the Routh bound of the point-mass force loop with the thesis' gains, section 6).
struct PlacementCriteria {
  ReachabilityCriteria reachability{.min_sigma_min = 0.04,
                                    .min_limit_margin_rad = 0.17453292519943295,
                                    .min_euler_sin_beta = 0.3420201433256687};
  double min_ratio = 0.2;
  double min_mu_per_kg = 1.0e-2;
};
bool meets(const SpherePathMobility& m, const PlacementCriteria& c) noexcept;
// The search's objective: the smaller of the two mobility margins along the path, each as a
// multiple of its threshold, min(min mu / min_mu_per_kg, min ratio / min_ratio) (>= 1 when
// both thresholds are met). Neither alone: the ratio alone favours poses where the tool is
// heavy along the normal (small J_n A^-1 J_n^T, a slow and lightly damped force loop), mu alone
// poses where the position loop takes most of the normal mobility away.
double placement_margin(const SpherePathMobility& m, const PlacementCriteria& c) noexcept;

// The placement's free parameters. Everything else (tool length, durations, the path's
// extent in u and v) is the base task's; the approach is the base task's approach carried
// rigidly with the contact frame: p_start = p_contact + R_contact d_c and
// R_start = R_contact R_rel, with d_c and R_rel the base's start in its contact frame.
struct SpherePlacement {
  Eigen::Vector3d centre_0_m = Eigen::Vector3d::Zero();
  double radius_m = 0.15;
  double u_start_rad = 0, v_start_rad = 0;
};
SphereTaskParameters placed_sphere_task(const SphereTaskParameters& base,
                                        const SpherePlacement& placement);

// The earlier reference placement (scenarios/variants/*_old_placement.json): centre
// (0.45, 0.60, 0.20) m, rho 0.15 m, u 0.8-1.1 rad, v 4.0-4.8 rad, the start (0.31, 0.44,
// 0.41) m with Z-Y-Z angles (1.24, 2.51, 1.15) rad; the other fields the library defaults.
SphereTaskParameters old_sphere_task();

struct PlacementSearchOptions {
  int candidates = 20000;
  std::uint64_t seed = 1;
  int threads = 2;
  double screen_period_s = 0.1;  // first pass; survivors are re-checked at 0.01 s
  int finalists = 40;            // best screened candidates re-checked densely
  PlacementCriteria criteria;
  // Candidate grid: centre on a 1 cm grid in this box [m], radius 0.10-0.20 m by 1 cm, u and v
  // on whole degrees (so the chosen numbers are exact in the scenario files).
  Eigen::Vector3d centre_lower_0_m = Eigen::Vector3d(-0.70, -0.70, -0.30);
  Eigen::Vector3d centre_upper_0_m = Eigen::Vector3d(0.70, 0.70, 0.60);
  // The sphere keeps clear of the robot's pedestal and shoulder: its horizontal distance from
  // the z0 axis is at least radius + this (the base column and link 1 lie within ~0.2 m of it).
  double base_axis_clearance_m = 0.2;
};

struct PlacementCandidate {
  std::uint64_t index = 0;
  SpherePlacement placement;
  SpherePathMobility path;  // dense (0.01 s) for finalists, screening otherwise
  bool meets = false;
};

struct PlacementSearch {
  PlacementSearchOptions options;
  int screened_pass = 0;  // candidates meeting the criteria at the screening period
  int dense_pass = 0;     // finalists meeting them at 0.01 s
  bool found = false;
  PlacementCandidate best;              // the largest placement_margin among dense passes
                                        // (lowest index on ties)
  SphereTaskParameters task;            // placed_sphere_task(base, best.placement)
  std::vector<PlacementCandidate> top;  // the dense finalists, best first
};

// Deterministic: candidate i is a function of (seed, i) alone, so the result is the same for
// any thread count. Throws std::invalid_argument for candidates < 1 or threads < 1.
PlacementSearch place_sphere(const Model& model, const SphereTaskParameters& base,
                             const PlacementSearchOptions& o);

}  // namespace puma::normal_mobility
