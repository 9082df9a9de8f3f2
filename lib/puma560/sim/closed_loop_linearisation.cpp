#include "puma560/sim/closed_loop_linearisation.hpp"

#include <Eigen/Eigenvalues>

namespace puma {

Eigen::VectorXd closed_loop_rates(const SimulationModel& sm, const Controller& controller,
                                  double t_s, const JointVector& q, const JointVector& qd,
                                  const std::vector<double>& state, bool in_contact) {
  const ContactGeometry geo = contact_geometry(sm, q, qd);
  ControllerInput in;
  in.t_s = t_s;
  in.q_rad = q;
  in.qd_rad_s = qd;
  in.in_contact = in_contact;
  in.measured_force_N = measured_force_N(sm, t_s, geo, in_contact);
  in.measured_wrench_0E.setZero();
  in.measured_wrench_0E.head<3>() = -in.measured_force_N * geo.pen.outward_normal_0;
  in.outward_normal_0 = geo.pen.outward_normal_0;
  in.penetration_m = geo.pen.delta_m;
  in.penetration_rate_m_s = geo.pen.delta_dot_m_s;
  in.state = state;
  const JointVector tau = controller.torque(in);
  const PlantRates pr =
      plant_rates(sm, t_s, q, qd, geo, geo.pen.delta_m, geo.pen.delta_dot_m_s, in_contact, tau);
  const auto n = static_cast<Eigen::Index>(sm.free_joints.size());
  const auto ns = static_cast<Eigen::Index>(state.size());
  Eigen::VectorXd z_dot(2 * n + ns);
  z_dot.head(n) = qd(sm.free_joints);
  z_dot.segment(n, n) = pr.qdd_rad_s2(sm.free_joints);
  std::vector<double> rate(state.size(), 0.0);
  controller.state_rate(in, rate);
  for (Eigen::Index k = 0; k < ns; ++k) z_dot[2 * n + k] = rate[static_cast<std::size_t>(k)];
  return z_dot;
}

ClosedLoopLinearisation linearise_closed_loop(const SimulationModel& sm,
                                              const Controller& controller, double t_s,
                                              const JointVector& q, const JointVector& qd,
                                              const std::vector<double>& state, bool in_contact,
                                              double step) {
  const auto n = static_cast<Eigen::Index>(sm.free_joints.size());
  const auto ns = static_cast<Eigen::Index>(state.size());
  const Eigen::Index dim = 2 * n + ns;
  ClosedLoopLinearisation out;
  out.rates = closed_loop_rates(sm, controller, t_s, q, qd, state, in_contact);
  out.A.resize(dim, dim);
  for (Eigen::Index k = 0; k < dim; ++k) {
    JointVector qp = q, qm = q, qdp = qd, qdm = qd;
    std::vector<double> sp = state, sm_ = state;
    double h = 0;
    if (k < n) {
      const int j = sm.free_joints[static_cast<std::size_t>(k)];
      h = step * std::max(1.0, std::abs(q[j]));
      qp[j] += h;
      qm[j] -= h;
    } else if (k < 2 * n) {
      const int j = sm.free_joints[static_cast<std::size_t>(k - n)];
      h = step * std::max(1.0, std::abs(qd[j]));
      qdp[j] += h;
      qdm[j] -= h;
    } else {
      const auto i = static_cast<std::size_t>(k - 2 * n);
      h = step * std::max(1.0, std::abs(state[i]));
      sp[i] += h;
      sm_[i] -= h;
    }
    out.A.col(k) = (closed_loop_rates(sm, controller, t_s, qp, qdp, sp, in_contact) -
                    closed_loop_rates(sm, controller, t_s, qm, qdm, sm_, in_contact)) /
                   (2 * h);
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> es(out.A);
  out.eigenvalues = es.eigenvalues();
  out.max_real_part = out.eigenvalues.real().maxCoeff();
  return out;
}

}  // namespace puma
