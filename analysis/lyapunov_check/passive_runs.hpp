// The Lyapunov function of the passive law along simulated runs (proofs/lyapunov_bounds.md).
// With r = qd - qd_r (free joints) and V = 1/2 r^T A_ff r (true A), the closed loop of the
// plant and the Passive/PID law (lib/puma560/control/hybrid_controller.hpp) is
//   A r_dot + C r + K_D r = w,   w = w_model + Gamma_F + w_env,
//   w_model = Y(q, qd, qd_r, qdd_r) (chi_hat - chi) + (friction_hat - friction)   (slotine_li.hpp)
//   w_env   = J_0E^T F_e(measured) + J_v^T n f   (f the true contact force of (1.84): the part of
//             the environment's force the measured J^T F_e term does not cancel)
// so, A_dot - 2C being skew, V_dot = -r^T K_D r + r^T w exactly. Checked here:
//  1. the identity itself at states of the run with perturbed rates (plant + controller
//     against the right-hand side: relative mismatch),
//  2. the numerical derivative of V (central differences at h and 2h, Richardson) against the
//     predicted V_dot = -r^T K_D r + r^T w_model + r^T Gamma_F + r^T w_env at every trace sample
//     (stencils across a contact event or a mode switch excluded: r jumps there),
//  3. the envelope of |r|_A = sqrt(2V): since d|r|_A/dt < 0 whenever |r| > |w| / k
//     (k = lambda_min(K_D)), |r(t)|_A <= max(|r(t0)|_A, sqrt(L) sup_[t0,t] |w| / k), L the largest
//     lambda_max(A_ff) along the run, restarted at contact events and mode switches,
//  4. the ultimate bound |r| <= sqrt(L / l) W / k (l = smallest lambda_min(A_ff) along the run)
//     with W the sup of |w| per phase, from the actual residual and from the worst case over the
//     relative parameter box |delta_k| <= epsilon (per component exact: sum_k |Y_ik chi_k|
//     epsilon).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "puma560/experiment/experiment.hpp"

namespace puma::lyapunov {

// Added to the law's torque in the simulation (tests inject a defect: e.g. +2 K_D r flips
// the damping's sign). Returns all six joints.
using TorquePerturbation =
    std::function<JointVector(const ControllerInput&, const HybridEvaluation&)>;

struct RunCheckSettings {
  double end_time_s = -1;                  // < 0: the scenario's
  double vdot_relative_tolerance = 1e-3;   // of the scale sum |terms| of V_dot
  double vdot_absolute_tolerance = 1e-12;  // W
  double envelope_relative_tolerance = 1e-6;
  // |r|_A growth below this is the integrator's (RK4 with 1e-4 s steps: ~1e-9 over the runs'
  // first milliseconds with r = 0 in continuous time) [sqrt(kg m^2) rad/s]
  double envelope_absolute_tolerance = 1e-8;
  int identity_samples = 200;  // states for the closed-loop identity
  std::uint64_t seed = 1;
  TorquePerturbation perturbation;  // none by default
  std::size_t max_violations_listed = 50;
};

struct Violation {
  std::string check;  // "vdot", "envelope", "identity"
  double t_s = 0;
  std::string phase;  // "free", "contact"
  JointVector q_rad = JointVector::Zero(), qd_rad_s = JointVector::Zero();
  double measured = 0, predicted = 0, tolerance = 0;
};

struct PhaseCheck {
  bool present = false;
  long samples = 0;
  double max_r = 0;          // |r|_2 [rad/s]
  double max_r_settled = 0;  // after the first 0.5 s of the phase
  double max_V = 0;
  double max_w_model = 0;            // |w_model| actual [N m]
  double max_w_model_box = 0;        // worst case over the parameter box
  double max_w_force_env = 0;        // |Gamma_F + w_env|
  double max_w = 0;                  // |w| actual
  double ultimate_bound_actual = 0;  // sqrt(L/l) max_w / k
  double ultimate_bound_box = 0;     // sqrt(L/l) (max_w_model_box + max_w_force_env) / k
  double max_abs_dissipation = 0;    // |r^T K_D r| [W]
  double max_abs_force_power = 0, max_abs_env_power = 0, max_abs_model_power = 0;
};

struct RunCheck {
  std::string name;
  std::string status;  // simulation status
  double end_time_s = 0;
  double model_error_fraction = 0;  // epsilon of the parameter box
  double k_D_min = 0;
  double lambda_min_A = 0, lambda_max_A = 0;  // of A_ff along the run
  PhaseCheck free, contact;
  long vdot_checked = 0, vdot_excluded = 0, vdot_violations = 0;
  double vdot_worst_relative = 0;  // max |D - Vdot_pred| / (scale + abs tol)
  double vdot_worst_t_s = 0;
  long envelope_checked = 0, envelope_violations = 0;
  long kink_restarts = 0;           // envelope restarts after a q_dd_r jump (bang-bang switch)
  double max_rA_jump_at_kink = 0;   // largest |r|_A increase across one (integration error)
  double envelope_worst_ratio = 0;  // max |r|_A / envelope
  long identity_samples = 0;
  double identity_worst_relative = 0;
  long identity_violations = 0;
  double max_V_increase_free_exact =
      0;  // free phase, exact model: max of V(t_k+1) - V(t_k) (>0 breaks V_dot <= 0)
  std::vector<Violation> violations;
  long violations_total = 0;
};

// Simulates the experiment (the passive law; throws std::invalid_argument for a DNL one) and checks
// it.
RunCheck check_passive_run(const Experiment& e, const RunCheckSettings& settings);

}  // namespace puma::lyapunov
