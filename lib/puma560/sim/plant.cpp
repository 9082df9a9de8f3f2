#include "puma560/sim/plant.hpp"

#include <cmath>
#include <stdexcept>

#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/kinematics/jacobian.hpp"

namespace puma {
namespace {

// The free-joint blocks: at most six rows, on the stack (a plant evaluation allocates nothing).
using MatrixX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kDof, kDof>;
using VectorX = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kDof, 1>;

MatrixX rows_cols(const Matrix6& M, const std::vector<int>& idx) {
  const int n = static_cast<int>(idx.size());
  MatrixX out(n, n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) out(r, c) = M(idx[r], idx[c]);
  return out;
}

VectorX rows(const JointVector& v, const std::vector<int>& idx) {
  VectorX out(static_cast<int>(idx.size()));
  for (int r = 0; r < out.size(); ++r) out(r) = v(idx[r]);
  return out;
}

// J_d = -n^T J_v restricted to the free joints (1 x n, as a column vector).
VectorX penetration_jacobian(const SimulationModel& sm, const ContactGeometry& g) {
  const JointVector Jd = -(g.J_v.transpose() * g.pen.outward_normal_0);
  return rows(Jd, sm.free_joints);
}

}  // namespace

void validate(const SimulationModel& sm) {
  if (sm.free_joints.empty()) throw std::invalid_argument("simulation model: no free joint");
  int last = -1;
  for (int j : sm.free_joints) {
    if (j <= last || j >= kDof)
      throw std::invalid_argument(
          "simulation model: free_joints must be strictly increasing in [0, 6)");
    last = j;
  }
  if (sm.environment) validate(*sm.environment);
}

ContactGeometry contact_geometry(const SimulationModel& sm, const JointVector& q,
                                 const JointVector& qd) {
  ContactGeometry g;
  const Matrix6 J =
      geometric_jacobian(sm.robot.kinematics, q, JacobianPoint::tool, JacobianFrame::base);
  g.p_0E_m = forward_kinematics(sm.robot.kinematics, q).translation();
  g.J_v = J.topRows<3>();
  g.v_0E_m_s = g.J_v * qd;
  if (sm.environment) {
    g.has_environment = true;
    g.pen = penetration(sm.environment->surface, g.p_0E_m, g.v_0E_m_s, Eigen::Vector3d::Zero());
  } else {
    g.pen.delta_m = -INFINITY;
  }
  return g;
}

double measured_force_N(const SimulationModel& sm, double t, const ContactGeometry& g,
                        bool in_contact) noexcept {
  if (!sm.environment) return 0;
  const EnvironmentParameters& env = *sm.environment;
  double reading = in_contact ? env.stiffness.at(t) * g.pen.delta_m : 0.0;  // §1.4
  // (1.85)'s state part B_e x_d + k_e x: exact without an environment mass, the first guess
  // of the loop solved by the simulator with one.
  if (in_contact && env.dynamics == EnvironmentDynamics::mass_damper_spring &&
      env.sensor == ForceSensor::interaction_force)
    reading += env.damping_N_s_m * g.pen.delta_dot_m_s;
  return reading + sensor_disturbance_N(env, t);
}

double sensed_force_N(const SimulationModel& sm, double t, const ContactGeometry& g,
                      bool in_contact, double contact_force_N) noexcept {
  if (!sm.environment || !sensor_reads_acceleration(*sm.environment))
    return measured_force_N(sm, t, g, in_contact);
  const EnvironmentParameters& env = *sm.environment;
  const double reading = in_contact ? contact_force_N - environment_disturbance_N(env, t) : 0.0;
  return reading + sensor_disturbance_N(env, t);  // (1.85)
}

PlantRates plant_rates(const SimulationModel& sm, double t, const JointVector& q,
                       const JointVector& qd, double env_x, double env_xd, bool in_contact,
                       const JointVector& tau) {
  require_finite(q, "q");
  require_finite(qd, "q_dot");
  return plant_rates(sm, t, q, qd, contact_geometry(sm, q, qd), env_x, env_xd, in_contact, tau);
}

PlantRates plant_rates(const SimulationModel& sm, double t, const JointVector& q,
                       const JointVector& qd, const ContactGeometry& geo, double env_x,
                       double env_xd, bool in_contact, const JointVector& tau) {
  require_finite(q, "q");
  require_finite(qd, "q_dot");
  require_finite(tau, "Gamma");
  const DynamicModel& dm = sm.robot;
  const std::vector<int>& idx = sm.free_joints;
  const MatrixX A = rows_cols(joint_space_inertia(dm, q), idx);
  // H(q, q_dot) of (1.83): Coriolis, centrifugal, gravity and friction.
  const VectorX H = rows(inverse_dynamics(dm, q, qd, JointVector::Zero()), idx);
  const VectorX G = rows(tau, idx);

  PlantRates out;
  VectorX qdd;
  if (sm.environment) out.gap_m = geo.pen.delta_m - env_x;
  if (in_contact && sm.environment) {
    const EnvironmentParameters& env = *sm.environment;
    const Eigen::Vector3d& n = geo.pen.outward_normal_0;
    const VectorX Jd = penetration_jacobian(sm, geo);
    // b: delta_dd at zero joint acceleration.
    const double b =
        -n.dot(jdot_qdot(dm.kinematics, q, qd).head<3>()) + geo.pen.curvature_term_m_s2;
    const double k = env.stiffness.at(t);
    const bool rigid = env.dynamics == EnvironmentDynamics::rigid_surface;
    const double M_e = rigid ? 0.0 : env.mass_kg;
    const double B_e = rigid ? 0.0 : env.damping_N_s_m;
    const double f_rest = M_e * b + B_e * geo.pen.delta_dot_m_s + k * geo.pen.delta_m +
                          environment_disturbance_N(env, t);
    const MatrixX A_c = A + M_e * Jd * Jd.transpose();
    const Eigen::LLT<MatrixX> llt(A_c);
    if (llt.info() != Eigen::Success)
      throw std::domain_error("plant: inertia not positive definite");
    qdd = llt.solve(G - H - Jd * f_rest);
    const double delta_dd = Jd.dot(qdd) + b;
    out.contact_force_N = M_e * delta_dd + f_rest - M_e * b;  // (1.84)
    if (!rigid) {  // the environment moves with the tool; a rigid surface stays put
      out.env_xd_m_s = geo.pen.delta_dot_m_s;
      out.env_xdd_m_s2 = delta_dd;
    }
  } else {
    const Eigen::LLT<MatrixX> llt(A);
    if (llt.info() != Eigen::Success)
      throw std::domain_error("plant: inertia not positive definite");
    qdd = llt.solve(G - H);
    if (sm.environment && sm.environment->dynamics == EnvironmentDynamics::mass_damper_spring) {
      const EnvironmentParameters& env = *sm.environment;
      const double k = env.stiffness.at(t);
      if (env.mass_kg > 0) {
        out.env_xd_m_s = env_xd;
        out.env_xdd_m_s2 = -(env.damping_N_s_m * env_xd + k * env_x) / env.mass_kg;
      } else if (env.damping_N_s_m > 0) {
        out.env_xd_m_s = -k * env_x / env.damping_N_s_m;  // first-order relaxation
      }
    }
  }
  for (int r = 0; r < static_cast<int>(idx.size()); ++r) out.qdd_rad_s2(idx[r]) = qdd(r);
  return out;
}

JointVector impact_rates(const SimulationModel& sm, const JointVector& q, const JointVector& qd,
                         double env_xd) {
  if (!sm.environment || sm.environment->mass_kg == 0 ||
      sm.environment->dynamics == EnvironmentDynamics::rigid_surface)
    return qd;  // nothing to collide with: the rigid surface's force starts at 0 with delta
  const double M_e = sm.environment->mass_kg;
  const std::vector<int>& idx = sm.free_joints;
  const MatrixX A = rows_cols(joint_space_inertia(sm.robot, q), idx);
  const ContactGeometry geo = contact_geometry(sm, q, qd);
  const VectorX Jd = penetration_jacobian(sm, geo);
  const MatrixX A_c = A + M_e * Jd * Jd.transpose();
  const VectorX qd_plus = A_c.llt().solve(A * rows(qd, idx) + Jd * (M_e * env_xd));
  JointVector out = qd;
  for (int r = 0; r < static_cast<int>(idx.size()); ++r) out(idx[r]) = qd_plus(r);
  return out;
}

}  // namespace puma
