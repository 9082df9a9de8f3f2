// The residual that model error injects into the closed-loop error dynamics of the two
// position laws of chapter 3, at one state of the arm and one relative parameter error delta
// (the controller's parameters chi_hat_k = chi_k (1 + delta_k), model_error.hpp).
//
// DNL, thesis (3.25) as re-derived in proofs/worst_case.md (the printed J^-1 theta_dd is
// theta_dd, proofs/hybrid_control.md section 3):
//   e_dd + K_v e_d + K_p e = f,   f = P J A_hat^-1 [(A - A_hat) q_dd + H - H_hat]
//                                   = P J A_hat^-1 Y(q, q_d, q_dd) (chi - chi_hat)        [m/s^2,
//                                   rad/s^2]
// Passive (the consistent Slotine-Li law of SPEC.md), analogue of (3.48)-(3.49):
//   A_hat r_d + (C_hat + K_D) r = -Y(q, q_d, q_dd)(chi - chi_hat),  r = q_d - q_d_r,
//   e_d + Lambda e = -P J r  ->  quasi-static (r_d = 0):
//   e_d + Lambda e = f,  f = P J (C_hat(q, q_d) + K_D)^-1 Y(q, q_d, q_dd) (chi - chi_hat)  [m/s,
//   rad/s]
// Friction is in both the plant and the controller's model (the scenarios'
// friction_compensation), so it cancels: chi holds the inertial parameters only.
//
// What the regressor buys: Y (chi - chi_hat) = -Y diag(chi) delta is linear in delta, so the
// joint-space residual is the matrix W = -Y diag(chi) (one regressor call a state) times
// delta. For a FIXED matrix M (A_hat, or C_hat + K_D) f is linear in delta and its maximum
// over the box |delta_k| <= x is exactly x ||(row_i of P J M^-1 W)||_1, at a vertex. M itself
// depends on delta (A_hat and C_hat are linear in chi_hat), so f is rational in delta; the
// search (search.hpp) treats that part. Gradients come from the regressor too:
//   d f_i / d delta_k = chi_k [-u^T Y_k - u^T M_k v],  u = M^-T (PJ)_i^T, v = M^-1 W delta,
// with u^T A_k v = u^T [Y(q, 0, v) - Y(q, 0, 0)]_k and, C(q, a) b being symmetric bilinear in
// (a, b) (Christoffel symbols symmetric in j, k), C(q, q_d) v = 1/4 [c(q_d + v) - c(q_d - v)],
// c(x) = C(q, x) x: u^T C_k v = 1/4 u^T [Y(q, q_d + v, 0) - Y(q, q_d - v, 0)]_k.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "puma560/dynamics/regressor.hpp"

namespace puma::worst_case {

enum class PositionLaw { dnl, passive };

const char* to_string(PositionLaw law) noexcept;

// The state and the control-coordinate Jacobian at which a residual is evaluated.
struct ArmState {
  double t_s = 0;                                // time along a trajectory (0 for box states)
  JointVector q_rad = JointVector::Zero();       // all six (locked joints at their held value)
  JointVector qd_rad_s = JointVector::Zero();    // zero on locked joints
  JointVector qdd_rad_s2 = JointVector::Zero();  // zero on locked joints
  Eigen::MatrixXd PJ;     // m x n: P J, the control-coordinate Jacobian on the free joints
  std::vector<int> rows;  // the directions (rows of PJ) that are position-controlled here
};

// What does not depend on the state.
struct ResidualSetup {
  DynamicModel truth;            // chi (rotor inertia must be on: Y includes Ia)
  std::vector<int> free_joints;  // 0-based
  PositionLaw law = PositionLaw::dnl;
  Eigen::VectorXd K_D;      // passive: diagonal, per free joint [N m s/rad]
  std::vector<int> active;  // parameters that are perturbed (chi_k != 0)
};

// The indices k with chi_k != 0: a relative box on chi_k = 0 is the single point 0.
std::vector<int> nonzero_parameters(const DynamicModel& truth);

// The controller's model for a relative error on the active parameters.
DynamicModel estimate_for(const ResidualSetup& s, const Eigen::VectorXd& delta_active);
// The full 66-vector of delta (zero on inactive parameters).
ParameterVector full_delta(const ResidualSetup& s, const Eigen::VectorXd& delta_active);

// A matrix affine in delta: M(delta) = base + sum_j delta_j slopes[j] (j over the active
// parameters). A_hat and C_hat are linear in chi_hat = chi (1 + delta), so both are of this form.
struct AffineMatrixFamily {
  Eigen::MatrixXd base;
  std::vector<Eigen::MatrixXd> slopes;
  Eigen::MatrixXd at(const Eigen::VectorXd& delta) const;
};

class ResidualAtState {
 public:
  ResidualAtState(const ResidualSetup& setup, const ArmState& state);

  int dimension() const noexcept { return static_cast<int>(setup_->active.size()); }
  int directions() const noexcept { return static_cast<int>(state_.PJ.rows()); }
  const ArmState& state() const noexcept { return state_; }
  const ResidualSetup& setup() const noexcept { return *setup_; }

  // W = -Y_free diag(chi) restricted to the active columns (n x dimension): Y (chi - chi_hat) = W
  // delta.
  const Eigen::MatrixXd& W() const noexcept { return W_; }

  // M(delta): A_hat (DNL) or C_hat(q, q_d) + K_D (passive), free joints.
  Eigen::MatrixXd matrix(const Eigen::VectorXd& delta) const;

  // f(delta), all m directions.
  Eigen::VectorXd residual(const Eigen::VectorXd& delta) const;
  // f_i(delta) and, when grad is not null, its gradient (size dimension()).
  double component(int i, const Eigen::VectorXd& delta, Eigen::VectorXd* grad) const;

  // The linear map delta -> f for M frozen at M(delta_for_matrix): m x dimension.
  Eigen::MatrixXd frozen_gain(const Eigen::VectorXd& delta_for_matrix) const;

  // A_hat(delta) (free joints) as an affine family: column j of the slope of parameter k is
  // chi_k [Y(q, 0, e_j) - Y(q, 0, 0)]_k (n regressor calls).
  AffineMatrixFamily inertia_family() const;
  // M(delta) of matrix(): A_hat (DNL) or C_hat(q, q_d) + K_D (passive; column j of the slope
  // chi_k 1/4 [Y(q, q_d + e_j, 0) - Y(q, q_d - e_j, 0)]_k by polarisation, see above).
  AffineMatrixFamily matrix_family() const;
  // The true inertia A (free joints) and its Cholesky factor L.
  Eigen::MatrixXd true_inertia() const { return L_ * L_.transpose(); }

  // lambda_min of L^-1 A_hat L^-T (A = L L^T the true inertia, free joints): how much of
  // the true inertia the estimate keeps in its weakest direction (1 when exact; <= 0 when
  // A_hat is not positive definite). Gradient optional.
  double inertia_ratio(const Eigen::VectorXd& delta, Eigen::VectorXd* grad) const;

 private:
  const ResidualSetup* setup_;
  ArmState state_;
  ParameterVector chi_;
  Eigen::MatrixXd W_;
  Eigen::MatrixXd L_;    // Cholesky factor of the true A (free joints)
  Regressor Y_gravity_;  // Y(q, 0, 0)
  JointVector pad(const Eigen::VectorXd& v_free) const;
};

}  // namespace puma::worst_case
