// The plant of the simulator: the PUMA 560 rigid-body dynamics (1.78) with the environment of
// (1.84) (a mass-damper-spring that moves with the tool while in contact, or §1.4's rigid
// surface, f = k_e delta: then M_e = B_e = 0 below and nothing moves), and optional joint
// locking (the planar task: joints 1, 4, 6 held).
//
// Out of contact:  A q_dd + H = Gamma, and the environment relaxes on its own:
//                  M_e x_dd + B_e x_d + k_e x = 0 (x its displacement into the material).
// In contact (x = delta, the penetration of E), with J_d = -n^T J_v (1 x n), delta_d = J_d q_d,
// delta_dd = J_d q_dd + b, b = -n . (J_dot q_dot)_v + curvature term:
//   (A + M_e J_d^T J_d) q_dd = Gamma - H - J_d^T (M_e b + B_e delta_d + k_e delta + f^p)
//   f = M_e delta_dd + B_e delta_d + k_e delta + f^p.
// Contact starts when delta - x crosses 0 from below (a perfectly plastic impact of the tool
// with the environment mass), ends when f would become negative. Derivation:
// proofs/contact_dynamics.md.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/environment/contact_model.hpp"

namespace puma {

struct SimulationModel {
  DynamicModel robot;
  std::optional<EnvironmentParameters> environment;  // none: free space
  // The joints that move (0-based). The others are held at their initial angle with zero
  // rate (a lock: its reaction torque is whatever it takes, the controller's torque on a
  // locked joint is ignored). kAllJoints or kPlanarFreeJoints.
  std::vector<int> free_joints = {0, 1, 2, 3, 4, 5};
};
inline const std::vector<int> kAllJoints = {0, 1, 2, 3, 4, 5};
inline const std::vector<int> kPlanarFreeJoints = {1, 2, 4};  // joints 2, 3, 5 (thesis §3.3)

// Throws std::invalid_argument: free joints not strictly increasing in [0, 6), empty, or an
// invalid environment.
void validate(const SimulationModel& sm);

// The sensing part: geometry of the tool against the surface, from the state only.
struct ContactGeometry {
  bool has_environment = false;
  Eigen::Vector3d p_0E_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_0E_m_s = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 3, kDof> J_v =
      Eigen::Matrix<double, 3, kDof>::Zero();  // linear rows of J_0E
  Penetration pen;  // of the tool point, with a = 0 (delta_ddot = curvature term)
};
ContactGeometry contact_geometry(const SimulationModel& sm, const JointVector& q_rad,
                                 const JointVector& qd_rad_s);

// The force sensor's reading from the state only: k_e(t) delta in contact (0 otherwise; plus
// B_e delta_dot for the (1.85) reading), plus the output disturbance d(t) when the pulse
// enters at the sensor (sensor_disturbance_N). Exact for ForceSensor::penetration, the rigid
// surface and (1.85) without an environment mass; with one (sensor_reads_acceleration) see
// sensed_force_N.
double measured_force_N(const SimulationModel& sm, double t_s, const ContactGeometry& g,
                        bool in_contact) noexcept;

// The force sensor's reading given the plant's contact force f of (1.84) at the same instant:
// (1.85) f_m = M_e x_dd + B_e x_d + k_e x = f - f^p when the sensor reads the interaction
// force of a moving environment, else measured_force_N; plus d(t) in both cases.
double sensed_force_N(const SimulationModel& sm, double t_s, const ContactGeometry& g,
                      bool in_contact, double contact_force_N) noexcept;

struct PlantRates {
  JointVector qdd_rad_s2 = JointVector::Zero();  // zero on locked joints
  double env_xd_m_s = 0;                         // rate of the environment displacement x
  double env_xdd_m_s2 = 0;                       // and of its rate
  double contact_force_N = 0;                    // f of (1.84) (in contact; 0 out of contact)
  double gap_m = 0;  // delta - x: > 0 means the tool is inside the surface's place
};

// The rates of the plant state (q, q_dot, x, x_dot) under the torque Gamma (all six joints).
// Throws std::invalid_argument on non-finite input, std::domain_error when the inertia is
// not positive definite.
PlantRates plant_rates(const SimulationModel& sm, double t_s, const JointVector& q_rad,
                       const JointVector& qd_rad_s, double env_x_m, double env_xd_m_s,
                       bool in_contact, const JointVector& tau_N_m);
// The same with the geometry of (q, q_dot) already computed by contact_geometry.
PlantRates plant_rates(const SimulationModel& sm, double t_s, const JointVector& q_rad,
                       const JointVector& qd_rad_s, const ContactGeometry& geometry, double env_x_m,
                       double env_xd_m_s, bool in_contact, const JointVector& tau_N_m);

// The joint rates just after a perfectly plastic impact of the tool with the environment
// mass moving at env_xd_m_s along the inward normal:
// (A + M_e J_d^T J_d) q_d+ = A q_d- + J_d^T M_e x_d-.
JointVector impact_rates(const SimulationModel& sm, const JointVector& q_rad,
                         const JointVector& qd_rad_s, double env_xd_m_s);

}  // namespace puma
