// Decentralised joint PID, (2.25)-(2.26) (§2.3.1.5):
//   Gamma_j = K_pj (q^d_j - q_j) + K_vj (q_dot^d_j - q_dot_j) + K_Ij int (q^d_j - q_j) dt   (2.25)
// no model in the law; the gains come from the per-joint model
//   u_j = a_j q_dd_j + F_vj q_dot_j + d_j,   a_j = max A_jj over the joint-limit box       (2.26)
// (d_j: coupling and gravity as a disturbance). The thesis does not print the gain rule; we
// use the one of its source [Khalil 99] (Khalil & Dombre, "Modélisation, identification et
// commande des robots", §14.2): a triple real pole at -omega_j of the closed loop
//   a_j s^3 + (F_vj + K_vj) s^2 + K_pj s + K_Ij = a_j (s + omega_j)^3
// i.e. K_pj = 3 a_j omega_j^2, K_vj = 3 a_j omega_j - F_vj, K_Ij = a_j omega_j^3.
// Taking a_j at its maximum keeps every pole real and at most omega_j fast whatever the
// configuration (a smaller A_jj only speeds the loop up).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "puma560/control/computed_torque_controller.hpp"
#include "puma560/control/joint_reference.hpp"
#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/sim/controller.hpp"

namespace puma {

struct InertiaDiagonalMaximum {
  JointVector a_kg_m2 = JointVector::Zero();   // a_j = max A_jj over the box
  std::array<JointVector, kDof> argmax_rad{};  // a configuration where it is reached
};

// max over q in [lower, upper] of A_jj(q), j = 1..6 (the estimate's A, rotor inertia per its
// option): a seeded random sample of the box, then a coordinate search from the best
// sample that also tries every box corner of each coordinate (A_jj is a trigonometric
// polynomial; its maxima sit often on the bounds). Throws std::invalid_argument on a bad box.
InertiaDiagonalMaximum max_inertia_diagonal(const DynamicModel& dm, const JointVector& lower_rad,
                                            const JointVector& upper_rad, int samples = 4000,
                                            std::uint64_t seed = 1);

// The gain rule above for joints `free_joints`: a_j, the link-side viscous friction F_vj of
// `dm`, and omega_j [rad/s] (> 0). Throws std::invalid_argument when 3 a_j omega_j <= F_vj.
JointPidGains decentralised_pid_gains(const DynamicModel& dm, const JointVector& a_kg_m2,
                                      const std::vector<int>& free_joints,
                                      const Eigen::VectorXd& omega_rad_s);

class DecentralisedPidController final : public Controller {
 public:
  DecentralisedPidController(std::vector<int> free_joints,
                             std::shared_ptr<const JointReference> reference, JointPidGains gains);
  int state_size() const override { return static_cast<int>(free_joints_.size()); }
  JointVector torque(const ControllerInput& in) const override;
  void state_rate(const ControllerInput& in, std::span<double> rate) const override;

 private:
  std::vector<int> free_joints_;
  std::shared_ptr<const JointReference> reference_;
  JointPidGains gains_;
};

}  // namespace puma
