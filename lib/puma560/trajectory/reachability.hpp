// The check behind the scenario claim "the whole task is reachable, inside the joint limits
// and away from singularities" (SPEC.md): sample the desired trajectory, solve the 6-DOF
// inverse kinematics (1.19)-(1.59) with the joint limits at every sample, follow one
// solution branch continuously (each sample takes the in-limit solution nearest the
// previous one), and report the smallest singular value of the Jacobian, the smallest
// margin to a joint limit, the smallest |sin beta| of the Euler angles, and every failure.
// For the planar task (joints 1, 4, 6 locked) the Jacobian that matters is the 3x3 one of
// the reduced model: its only singularity is the elbow (D.19); theta5 = 0, the wrist
// singularity of the 6-DOF J_0E, is not a singularity of the planar arm. Both are reported.
#pragma once

#include <functional>
#include <limits>
#include <string>

#include "puma560/kinematics/inverse_kinematics.hpp"
#include "puma560/model/model.hpp"
#include "puma560/trajectory/planar_task.hpp"
#include "puma560/trajectory/sphere_task.hpp"

namespace puma {

struct ReachabilityOptions {
  double sample_period_s = 0.01;
  // Branch of the solution taken at the first sample (the wrist label is ignored when
  // lock_planar_joints is set: there theta4 = 0 fixes it by the sign of theta5).
  IkBranch initial_branch{Shoulder::left, Elbow::up, Wrist::no_flip};
  // Planar task: accept only solutions with theta1 = theta4 = theta6 = 0 (modulo 2 pi).
  bool lock_planar_joints = false;
  double locked_joint_tolerance_rad = 1e-9;
  // A larger change of any joint between consecutive samples counts as a discontinuity
  // (a branch jump, or a path through a singularity).
  double max_joint_step_rad = 0.1;
  // Called at every solved sample, in time order, with the followed solution: a quantity
  // evaluated along the path the check follows (e.g. the force-loop mobility of
  // control/force_mobility.hpp) sees the configurations the simulation starts from and tracks.
  std::function<void(double t_s, const TaskSample& sample, const JointVector& q_rad)> on_sample;
};

struct ReachabilityReport {
  bool reachable = true;  // every sample solved, continuously, inside the limits
  int sample_count = 0;
  int unreachable_count = 0;    // samples with no admissible solution
  int discontinuity_count = 0;  // steps larger than max_joint_step_rad
  int branch_changes = 0;       // label of the followed solution changed
  double first_failure_time_s = std::numeric_limits<double>::quiet_NaN();
  std::string first_failure;  // why the first failing sample failed

  bool planar = false;  // checked with joints 1, 4, 6 locked
  double min_sigma_min_J0E = std::numeric_limits<double>::infinity();  // 6x6 J_0E (tool, base)
  double min_sigma_min_J0E_time_s = 0;
  // Of the 3x3 planar Jacobian (lib/puma560/planar), when planar; else NaN.
  double min_sigma_min_planar = std::numeric_limits<double>::quiet_NaN();
  double min_sigma_min_planar_time_s = 0;
  // The one of the arm the task runs on: planar when planar, else J_0E.
  double min_sigma_min() const noexcept {
    return planar ? min_sigma_min_planar : min_sigma_min_J0E;
  }
  double min_limit_margin_rad = std::numeric_limits<double>::infinity();
  int min_limit_margin_joint = 0;  // 1..6
  double min_limit_margin_time_s = 0;
  JointVector min_limit_margin_per_joint_rad =
      JointVector::Constant(std::numeric_limits<double>::infinity());
  double min_euler_sin_beta = std::numeric_limits<double>::infinity();
  double max_joint_step_rad = 0;
  double max_ik_residual = 0;  // FK(q) against the sample, max(position m, rotation rad)
  JointVector q_start_rad = JointVector::Zero();  // the followed solution at the first sample
  JointVector q_end_rad = JointVector::Zero();
};

// Thresholds a scenario must meet beyond reachability.
struct ReachabilityCriteria {
  double min_sigma_min = 0.02;
  double min_limit_margin_rad = 0.0872664625997165;  // 5 deg
  double min_euler_sin_beta = 0.1736481776669303;    // sin 10 deg
};
bool meets(const ReachabilityReport& r, const ReachabilityCriteria& c = {}) noexcept;

using TaskSampler = std::function<TaskSample(double t_s)>;

// Samples [t_begin_s, t_end_s] every sample_period_s (both ends included).
// Throws std::invalid_argument when the interval or the sample period is not valid.
ReachabilityReport check_reachability(const KinematicParameters& p, const TaskSampler& sampler,
                                      double t_begin_s, double t_end_s,
                                      const ReachabilityOptions& options = {});

// The planar task with the model's kinematics and the scenario's tool length; joints 1, 4,
// 6 locked. Throws std::invalid_argument on bad
// parameters (validate).
ReachabilityReport check_planar_task(const Model& model, const PlanarTaskParameters& params,
                                     ReachabilityOptions options = {});

// The 3-D task with the model's kinematics and the scenario's tool length.
ReachabilityReport check_sphere_task(const Model& model, const SphereTaskParameters& params,
                                     const ReachabilityOptions& options = {});

// One line per figure, for logs and reports.
std::string to_string(const ReachabilityReport& r);

}  // namespace puma
