// The parallel hybrid force/position controllers of chapter 3 (§3.3.3, §3.4.3):
//   Gamma = Gamma_p + Gamma_F                                              (3.29)
// with the force loop (3.28) along the compliance normal z_c, the same for both laws:
//   Gamma_F = [(I - S) J_c]^T [F^d + K_f (F^d - F) - K_fv X_dot + K_fi int (F^d - F) dt]
// and one of two position loops through the pseudo-inverse (S J_c)^+ (Fisher-Mujtaba,
// (2.18)-(2.20)):
//  DNL (nonlinear decoupling), (3.18)-(3.20) with the estimate (2.24):
//   q_dd* = (S J_c)^+ (u - J_c_dot q_dot),  u = X_dd^d + K_v e_dot + K_p e   (3.19)
//   Gamma_p = A_hat q_dd* + H_hat + J^T F_e
//  Passive (Slotine-Li), in the dimensionally consistent form of SPEC.md replacing the
//  printed (3.51)-(3.53):
//   v_x = S (X_dot^d + Lambda e),  q_dot_r = (S J_c)^+ v_x,  q_dd_r = d/dt q_dot_r (exact)
//   Gamma_p = A_hat q_dd_r + C_hat(q, q_dot) q_dot_r + g_hat - K_D (q_dot - q_dot_r) + J^T F_e
// with e = X^d - X (3.22) in the control coordinates (task_coordinates.hpp) and C the
// Christoffel-consistent Coriolis matrix. F_e is the measured wrench (1.85) the tool exerts
// on the environment; H_hat contains the friction when the estimate's friction is switched on.
//
// Mode switching is explicit (ContactEntry): the reference's clock (free motion before the
// planned arrival on the surface, contact after) or the sensed touch sets S; the force
// integrator runs only in contact mode while the sensor reports contact (no wind-up in free
// space or before the touch).
// Derivations: proofs/hybrid_control.md.
#pragma once

#include <memory>
#include <variant>
#include <vector>

#include "puma560/control/force_loop.hpp"
#include "puma560/control/free_joints.hpp"
#include "puma560/control/model_based_controller.hpp"
#include "puma560/control/task_coordinates.hpp"
#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/sim/controller.hpp"

namespace puma {

struct DnlGains {
  TaskVector Kp;  // diagonal, per control coordinate [1/s^2]
  TaskVector Kv;  // [1/s]
};

struct PassiveGains {
  TaskVector Lambda;    // diagonal, per control coordinate [1/s]
  Eigen::VectorXd K_D;  // diagonal, per free joint [N m s/rad]
};

using PositionLawGains = std::variant<DnlGains, PassiveGains>;

// Which generalised inverse of S J_c the DNL position loop uses.
enum class PseudoInverse {
  // (S J_c)^+, the Moore-Penrose inverse (Euclidean metric in joint space): the thesis'
  // (3.18), after Fisher and Mujtaba.
  euclidean,
  // A_hat^-1 B^T (B A_hat^-1 B^T)^-1 (the inertia-weighted, dynamically consistent inverse):
  // the position torques then lie in the range of B^T, so the force loop keeps the
  // operational-space mobility 1 / Lambda_nn > 0 along the normal (proofs/hybrid_control.md,
  // section 7). Not in the thesis: the remedy for its 3-D DNL divergence.
  inertia_weighted,
};

// When the law switches from free motion (S = I) to contact mode (S drops z_c, the force loop
// (3.28) on), and how F^d starts. The thesis gives neither a time profile for F^d nor a
// switching rule (SPEC.md); proofs/hybrid_control.md §8 derives the choice.
enum class ContactEntry {
  // On the clock at the planned arrival T1, F^d at its full value at once: the bracket of
  // (3.28) is (1 + K_f) F^d before the touch (the literal reading; large torques, impact).
  clock,
  // On the sensed touch: the law stays in free motion until the sensor reports contact
  // (from touch_window_s before T1 on), then switches; after T1, until the touch, the desired
  // point moves on along z_c at approach_speed_m_s (a guarded move), so the touch comes from
  // outside at that speed. The switch is bumpless: over force_ramp_s the torque moves from
  // the free-motion law to the contact law while F^d rises from 0 (ContactTransition), the
  // force integral starts at 0.
  sensed_touch,
};

struct ContactTransition {
  ContactEntry rule = ContactEntry::clock;
  double approach_speed_m_s = 0.005;  // sensed_touch: guarded-move speed along z_c after T1
  double touch_window_s = 0.5;        // sensed_touch: a touch from T1 - this on switches mode
  // The transition T_r after the switch: with w = smoothstep(tau / T_r) (tau the time since
  // the switch, the quintic 10x^3 - 15x^4 + 6x^5: zero rate and curvature at both ends),
  // Gamma = (1 - w) Gamma_free + w Gamma_contact and F^d(tau) = w F^d. 0: a plain switch
  // with F^d at once.
  double force_ramp_s = 0;
};

// Which joint damping the passive law applies (SPEC.md).
enum class PassiveDamping {
  // -K_D (q_dot - q_dot_r) on every free joint: the consistent Slotine-Li law (V_dot =
  // -r^T K_D r); it also damps the force-controlled normal.
  joint,
  // -K_D [S J_c]^+ (S J_c q_dot - v_x) = -K_D B^+ B r: the thesis' (3.53), damping only the
  // position-controlled directions.
  position_directions,
};

// The quintic smoothstep of ContactTransition::force_ramp_s: 0 for x <= 0, 1 for x >= 1.
double force_ramp(double x) noexcept;

struct HybridControllerOptions {
  PseudoInverse dnl_inverse = PseudoInverse::euclidean;
  ContactTransition contact_entry;
  PassiveDamping passive_damping = PassiveDamping::joint;
  // The + J^T F_e term of (3.18) with the measured wrench (both laws).
  bool compensate_measured_force = true;
  // sigma_min of S J_c below this stops the law with std::domain_error (the simulator
  // reports the run as failed at that time) instead of commanding huge torques.
  double min_singular_value = 1e-6;
  double min_sin_beta = 1e-6;  // spatial: Euler representation singularity guard
};

// Everything one evaluation computes (for traces, tests and the Lyapunov check). Fixed
// capacity (at most six free joints): an evaluation allocates nothing.
struct HybridEvaluation {
  TaskCoordinates coordinates;
  ControlMode mode = ControlMode::free_motion;  // of the law (the reference's, or the touch's)
  double force_desired_N = 0;                   // F^d(t) in contact mode (ramped), else 0
  double time_since_switch_s = 0;               // in contact mode, else 0
  // The weight w of the contact law in Gamma = (1 - w) Gamma_free + w Gamma_contact (0 in free
  // motion, rising from 0 to 1 over force_ramp_s after the switch, 1 after).
  double transition_weight = 0;
  TaskSample desired;                         // the X^d the law follows (the guarded move included)
  bool force_integrating = false;             // contact mode and the sensor in contact
  double force_command_N = 0;                 // the bracket of (3.28) (0 in free mode)
  TaskVector tau_position_N_m;                // Gamma_p, free joints
  TaskVector tau_force_N_m;                   // Gamma_F, free joints
  TaskVector qdd_command_rad_s2;              // DNL: q_dd*
  TaskVector qd_reference_rad_s;              // Passive: q_dot_r
  TaskVector qdd_reference_rad_s2;            // Passive: q_dd_r
  TaskVector r_rad_s;                         // Passive: r = q_dot - q_dot_r (3.42)
  double sigma_min = 0;                       // of S J_c (selected rows)
  JointVector tau_N_m = JointVector::Zero();  // Gamma of (3.29), zero on locked joints
};

class HybridController final : public ModelBasedController<TaskReference> {
 public:
  // Throws std::invalid_argument: gains of the wrong size, non-finite or non-positive;
  // free joints that do not fit the reference's space.
  HybridController(DynamicModel estimate, std::vector<int> free_joints,
                   std::shared_ptr<const TaskReference> reference, PositionLawGains gains,
                   ForceLoopGains force_gains, HybridControllerOptions options = {});

  // [0]: int (F^d - F) dt [N s]; [1] (sensed_touch only): time since the touch [s].
  int state_size() const override {
    return options_.contact_entry.rule == ContactEntry::sensed_touch ? 2 : 1;
  }
  JointVector torque(const ControllerInput& in) const override;
  void state_rate(const ControllerInput& in, std::span<double> rate) const override;
  std::vector<double> breakpoints() const override { return reference_->switching_times(); }

  HybridEvaluation evaluate(const ControllerInput& in) const;

  const TaskReference& reference() const noexcept { return *reference_; }
  const DynamicModel& estimate() const noexcept { return estimate_; }
  const std::vector<int>& free_joints() const noexcept { return free_joints_; }
  bool is_passive() const noexcept { return std::holds_alternative<PassiveGains>(gains_); }
  const HybridControllerOptions& options() const noexcept { return options_; }

 private:
  struct Phase {
    ControlMode mode = ControlMode::free_motion;
    double since_s = 0;  // time since the switch to contact mode
  };
  Phase phase(const ControllerInput& in, const ReferenceSample& ref) const;
  double desired_force_N(const Phase& p) const noexcept;
  double transition_weight(const Phase& p) const noexcept;
  // One law: the free-motion law or the contact law of the phase, without the transition.
  HybridEvaluation evaluate_law(const ControllerInput& in, ReferenceSample ref,
                                const Phase& ph) const;

  PositionLawGains gains_;
  ForceLoopGains force_;
  HybridControllerOptions options_;
};

}  // namespace puma
