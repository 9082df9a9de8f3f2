#include "robot_linearisation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "puma560/control/force_mobility.hpp"
#include "puma560/control/task_coordinates.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/trajectory/reachability.hpp"

namespace puma::gain_margins {

namespace {

// Central-difference steps: joint angles [rad], rates [rad/s], the integral [N s], torque [N m].
constexpr double kStepQ = 1e-6;
constexpr double kStepQd = 1e-6;
constexpr double kStepZ = 1e-6;

JointVector with_free(const JointVector& base, const std::vector<int>& free,
                      const Eigen::VectorXd& v) {
  JointVector q = base;
  for (std::size_t r = 0; r < free.size(); ++r) q(free[r]) = v(static_cast<Eigen::Index>(r));
  return q;
}

Eigen::VectorXd free_part(const JointVector& v, const std::vector<int>& free) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(free.size()));
  for (std::size_t r = 0; r < free.size(); ++r) out(static_cast<Eigen::Index>(r)) = v(free[r]);
  return out;
}

// The plant's (q_dot, q_dd) on the free joints at (q, q_dot, tau), in contact.
Eigen::VectorXd plant_rate(const OperatingSetup& s, const JointVector& q, const JointVector& qd,
                           const JointVector& tau) {
  const ContactGeometry geo = contact_geometry(s.plant, q, qd);
  const bool contact = s.plant.environment.has_value();
  const PlantRates pr = plant_rates(s.plant, s.t0_s, q, qd, geo, geo.pen.delta_m,
                                    geo.pen.delta_dot_m_s, contact, tau);
  const auto& free = s.plant.free_joints;
  const Eigen::Index n = static_cast<Eigen::Index>(free.size());
  Eigen::VectorXd out(2 * n);
  out << free_part(qd, free), free_part(pr.qdd_rad_s2, free);
  return out;
}

// What the sensor reads at (q, q_dot) under the torque tau (lib/puma560/sim's sensed_force_N: k_e
// delta, or the (1.85) interaction force of a moving environment mass at the acceleration tau
// gives).
double sensor_reading(const OperatingSetup& s, const JointVector& q, const JointVector& qd,
                      const JointVector& tau) {
  const ContactGeometry geo = contact_geometry(s.plant, q, qd);
  const bool contact = s.plant.environment.has_value();
  const PlantRates pr = plant_rates(s.plant, s.t0_s, q, qd, geo, geo.pen.delta_m,
                                    geo.pen.delta_dot_m_s, contact, tau);
  return sensed_force_N(s.plant, s.t0_s, geo, contact, pr.contact_force_N);
}

// The controller's input with the force reading F (scalar and wrench, as lib/puma560/sim sets
// them).
void with_reading(ControllerInput& in, double F) {
  in.measured_force_N = F;
  in.measured_wrench_0E.setZero();
  in.measured_wrench_0E.head<3>() = -F * in.outward_normal_0;
}

double stiffness(const OperatingSetup& s) {
  return s.plant.environment ? s.plant.environment->stiffness.initial_N_m : 0.0;
}

}  // namespace

FrozenReference::FrozenReference(std::shared_ptr<const TaskReference> base, double t0_s)
    : space_(base->space()), sample_(base->sample(t0_s)) {
  TaskSample& d = sample_.desired;
  d.v_0E_m_s.setZero();
  d.a_0E_m_s2.setZero();
  d.w_0E_rad_s.setZero();
  d.wd_0E_rad_s2.setZero();
  d.euler_rate_rad_s.setZero();
  d.euler_acceleration_rad_s2.setZero();
  sample_.R_c0_dot.setZero();
}

ReferenceSample FrozenReference::sample(double t_s) const {
  ReferenceSample s = sample_;
  s.desired.t_s = t_s;
  return s;
}

namespace {

// The position-loop gains of the experiment's scenario, for its law: Passive (Lambda, K_D) or
// DNL (K_p, K_v), over the task's dimension.
PositionLawGains scenario_position_gains(const Experiment& e) {
  const ControllerGains& g = e.scenario.controller.gains;
  const Eigen::Index m = static_cast<Eigen::Index>(e.scenario.task_dimension());
  if (e.controller->is_passive()) {
    PassiveGains pg;
    pg.Lambda = Eigen::Map<const Eigen::VectorXd>(g.Lambda.data(), m);
    pg.K_D =
        Eigen::Map<const Eigen::VectorXd>(g.K_D.data(), static_cast<Eigen::Index>(g.K_D.size()));
    return pg;
  }
  return DnlGains{Eigen::Map<const Eigen::VectorXd>(g.Kp.data(), m),
                  Eigen::Map<const Eigen::VectorXd>(g.Kv.data(), m)};
}

}  // namespace

OperatingSetup make_operating_setup(const Experiment& e, double t0_s, double k_e_N_m,
                                    const ForceLoopGains& force, const DynamicModel& estimate,
                                    const std::optional<PositionLawGains>& position_gains) {
  OperatingSetup s;
  s.t0_s = t0_s;
  s.force = force;
  s.plant = e.plant;
  // Joint friction off in the plant and the controller's model (proofs/gain_margins.md section 3):
  // the scenarios compensate it exactly, and at q_dot = 0 its smooth sign has a slope of
  // Tc / (1 mrad/s), a stiff artificial damper that a held (ZOH) compensation cannot cancel.
  s.plant.robot.options.include_friction = false;
  if (!s.plant.environment)
    throw std::invalid_argument("operating setup: the experiment has no environment");
  EnvironmentParameters& env = *s.plant.environment;
  env.contact = ContactLaw::bilateral;
  env.stiffness = StiffnessSchedule{k_e_N_m, {}};
  env.disturbance = SquarePulse{};
  auto frozen = std::make_shared<FrozenReference>(e.reference, t0_s);
  if (frozen->sample(t0_s).mode != ControlMode::contact) {
    throw std::invalid_argument("operating setup: t0 = " + std::to_string(t0_s) +
                                " s is not in the contact phase");
  }
  const PositionLawGains law = position_gains ? *position_gains : scenario_position_gains(e);
  // The scenario's law options, except the contact entry: the frozen reference holds contact
  // mode with F^d at its full value (the settled contact the analysis is about).
  HybridControllerOptions co;
  co.dnl_inverse = e.scenario.controller.pseudo_inverse;
  co.passive_damping = e.scenario.controller.passive_damping;
  DynamicModel est = estimate;
  est.options.include_friction = false;
  s.controller =
      std::make_shared<HybridController>(est, e.plant.free_joints, frozen, law, force, co);

  ReachabilityOptions ro;
  ro.lock_planar_joints = e.scenario.task_kind() == TaskKind::planar;
  const auto ref = e.reference;
  const ReachabilityReport rr = check_reachability(
      e.truth.kinematics, [ref](double t) { return ref->sample(t).desired; }, 0.0, t0_s, ro);
  if (!rr.reachable)
    throw std::invalid_argument("operating setup: X^d(t0) is not reachable: " + rr.first_failure);
  s.q_guess_rad = rr.q_end_rad;
  return s;
}

ControllerInput sensed_input(const OperatingSetup& s, const JointVector& q, const JointVector& qd,
                             const double& z) {
  const ContactGeometry geo = contact_geometry(s.plant, q, qd);
  ControllerInput in;
  in.t_s = s.t0_s;
  in.q_rad = q;
  in.qd_rad_s = qd;
  const bool contact = s.plant.environment.has_value();
  in.in_contact = contact;
  in.measured_force_N = measured_force_N(s.plant, s.t0_s, geo, contact);
  in.outward_normal_0 = geo.pen.outward_normal_0;
  in.measured_wrench_0E.head<3>() = -in.measured_force_N * geo.pen.outward_normal_0;
  in.penetration_m = geo.pen.delta_m;
  in.penetration_rate_m_s = geo.pen.delta_dot_m_s;
  in.state = std::span<const double>(&z, 1);
  return in;
}

Equilibrium find_equilibrium(const OperatingSetup& s) {
  const auto& free = s.plant.free_joints;
  const Eigen::Index n = static_cast<Eigen::Index>(free.size());
  const double k_e = stiffness(s);
  const double Fd = s.force.F_desired_N;
  // Residual in acceleration units: q_dd (n) and (k_e delta - F^d) / 10 kg.
  auto residual = [&](const Eigen::VectorXd& v) {
    const JointVector q = with_free(s.q_guess_rad, free, v.head(n));
    const JointVector qd = JointVector::Zero();
    const double z = v(n);
    const ControllerInput in = sensed_input(s, q, qd, z);
    const JointVector tau = s.controller->torque(in);
    Eigen::VectorXd r(n + 1);
    r.head(n) = plant_rate(s, q, qd, tau).tail(n);
    r(n) = (in.measured_force_N - Fd) / 10.0;
    return r;
  };
  Eigen::VectorXd v(n + 1);
  v.head(n) = free_part(s.q_guess_rad, free);
  // Start from the kinematic equilibrium: the position-controlled coordinates at X^d and the
  // tool F^d / k_e inside the surface (Newton on J_c), then z = -F^d / K_fi (exact with an exact
  // model: the bracket (3.28) vanishes). Starting near it keeps Newton on the b = 0 branch
  // (proofs/hybrid_control.md section 6: the other branch has N^T A^-1 J_n^T = 0).
  const double z_zero_N_s = 0.0;  // named: the input's state points at it
  for (int it = 0; it < 30; ++it) {
    const JointVector q = with_free(s.q_guess_rad, free, v.head(n));
    const ControllerInput in = sensed_input(s, q, JointVector::Zero(), z_zero_N_s);
    const HybridEvaluation ev = s.controller->evaluate(in);
    const TaskCoordinates& c = ev.coordinates;
    Eigen::VectorXd err = c.P * c.e_X;
    err(c.normal_row) = Fd / k_e - in.penetration_m;
    const Eigen::MatrixXd Jc = c.P * c.J;
    const Eigen::VectorXd dq = Jc.fullPivLu().solve(err);
    v.head(n) += dq;
    if (dq.lpNorm<Eigen::Infinity>() < 1e-14) break;
  }
  v(n) = s.force.K_fi > 0 ? -Fd / s.force.K_fi : 0.0;
  Equilibrium eq;
  Eigen::VectorXd r = residual(v);
  for (int it = 0; it < 60; ++it) {
    eq.iterations = it;
    Eigen::MatrixXd Jac(n + 1, n + 1);
    for (Eigen::Index j = 0; j <= n; ++j) {
      const double h = j < n ? kStepQ : kStepZ * std::max(1.0, std::abs(v(j)));
      Eigen::VectorXd vp = v, vm = v;
      vp(j) += h;
      vm(j) -= h;
      Jac.col(j) = (residual(vp) - residual(vm)) / (2 * h);
    }
    const Eigen::VectorXd dv = Jac.fullPivLu().solve(-r);
    double step = 1;
    Eigen::VectorXd v_new, r_new;
    for (int ls = 0; ls < 30; ++ls) {
      v_new = v + step * dv;
      r_new = residual(v_new);
      if (r_new.norm() < r.norm() || r_new.norm() < 1e-12) break;
      step *= 0.5;
    }
    v = v_new;
    r = r_new;
    if (dv.head(n).lpNorm<Eigen::Infinity>() * step < 1e-13 || r.norm() < 1e-11) {
      eq.converged = r.norm() < 1e-7;
      break;
    }
  }
  eq.q_rad = with_free(s.q_guess_rad, free, v.head(n));
  eq.z_N_s = v(n);
  const ControllerInput in = sensed_input(s, eq.q_rad, JointVector::Zero(), eq.z_N_s);
  eq.force_N = in.measured_force_N;
  eq.bracket_N = s.controller->evaluate(in).force_command_N;
  eq.residual = std::max(r.head(n).lpNorm<Eigen::Infinity>(), std::abs(eq.force_N - Fd) / Fd);
  if (!eq.converged) eq.converged = eq.residual < 1e-7;
  return eq;
}

RobotLinearisation linearise(const OperatingSetup& s) {
  RobotLinearisation L;
  L.equilibrium = find_equilibrium(s);
  if (!L.equilibrium.converged) {
    throw std::runtime_error("linearise: no contact equilibrium found (residual " +
                             std::to_string(L.equilibrium.residual) + ")");
  }
  const auto& free = s.plant.free_joints;
  const Eigen::Index n = static_cast<Eigen::Index>(free.size());
  L.n = static_cast<int>(n);
  const JointVector q0 = L.equilibrium.q_rad;
  const double z0 = L.equilibrium.z_N_s;
  const ControllerInput in0 = sensed_input(s, q0, JointVector::Zero(), z0);
  const HybridEvaluation ev0 = s.controller->evaluate(in0);
  const JointVector tau0 = ev0.tau_N_m;
  L.J_n = ev0.coordinates.P.row(ev0.coordinates.normal_row) * ev0.coordinates.J;

  // State x = (q_free, q_dot_free): plant rates, controller torque, bracket, measured force.
  auto unpack = [&](const Eigen::VectorXd& x, JointVector& q, JointVector& qd) {
    q = with_free(q0, free, x.head(n));
    qd = with_free(JointVector::Zero(), free, x.tail(n));
  };
  Eigen::VectorXd x0(2 * n);
  x0 << free_part(q0, free), Eigen::VectorXd::Zero(n);
  // The pieces of assemble_force_loop: the plant and the sensor's reading as functions of the
  // state and the torque, the controller's torque and bracket as functions of the state and of
  // the reading (an input of the law: with the (1.85) reading of a moving mass it depends on the
  // torque, and lib/puma560/sim solves that loop; for a reading of the state D_F is 0).
  const double F0 = L.equilibrium.force_N;
  auto law_at = [&](const JointVector& q, const JointVector& qd, double F) {
    ControllerInput in = sensed_input(s, q, qd, z0);
    with_reading(in, F);
    return s.controller->evaluate(in);
  };
  ForceLoopPieces pc;
  pc.A_p.resize(2 * n, 2 * n);
  pc.B_p.resize(2 * n, n);
  pc.C_F.resize(2 * n);
  pc.D_F.resize(n);
  Eigen::MatrixXd K_x(n, 2 * n);
  pc.C_b.resize(2 * n);
  for (Eigen::Index j = 0; j < 2 * n; ++j) {
    const double h = j < n ? kStepQ : kStepQd;
    Eigen::VectorXd xp = x0, xm = x0;
    xp(j) += h;
    xm(j) -= h;
    JointVector qp, qdp, qm, qdm;
    unpack(xp, qp, qdp);
    unpack(xm, qm, qdm);
    pc.A_p.col(j) = (plant_rate(s, qp, qdp, tau0) - plant_rate(s, qm, qdm, tau0)) / (2 * h);
    pc.C_F(j) = (sensor_reading(s, qp, qdp, tau0) - sensor_reading(s, qm, qdm, tau0)) / (2 * h);
    const HybridEvaluation ep = law_at(qp, qdp, F0), em = law_at(qm, qdm, F0);
    K_x.col(j) = (free_part(ep.tau_N_m, free) - free_part(em.tau_N_m, free)) / (2 * h);
    pc.C_b(j) = (ep.force_command_N - em.force_command_N) / (2 * h);
  }
  // The plant and the reading are affine in tau, the law in the reading: unit steps (exact up
  // to rounding).
  for (Eigen::Index j = 0; j < n; ++j) {
    JointVector tp = tau0, tm = tau0;
    tp(free[static_cast<std::size_t>(j)]) += 1;
    tm(free[static_cast<std::size_t>(j)]) -= 1;
    pc.B_p.col(j) =
        (plant_rate(s, q0, JointVector::Zero(), tp) - plant_rate(s, q0, JointVector::Zero(), tm)) /
        2;
    pc.D_F(j) = (sensor_reading(s, q0, JointVector::Zero(), tp) -
                 sensor_reading(s, q0, JointVector::Zero(), tm)) /
                2;
  }
  const HybridEvaluation fp = law_at(q0, JointVector::Zero(), F0 + 1),
                         fm = law_at(q0, JointVector::Zero(), F0 - 1);
  const Eigen::VectorXd K_F = (free_part(fp.tau_N_m, free) - free_part(fm.tau_N_m, free)) / 2;
  pc.d_bF = (fp.force_command_N - fm.force_command_N) / 2;
  {
    const double h = kStepZ * std::max(1.0, std::abs(z0));
    const double zp = z0 + h, zm = z0 - h;
    const ControllerInput ip = sensed_input(s, q0, JointVector::Zero(), zp),
                          im = sensed_input(s, q0, JointVector::Zero(), zm);
    pc.k_z =
        (s.controller->evaluate(ip).force_command_N - s.controller->evaluate(im).force_command_N) /
        (2 * h);
  }
  pc.b_dir = L.J_n.transpose();
  // tau = tau_position + J_n^T u: what is not the bracket's is the position loop's (and the
  // J^T F_e compensation's, c_F).
  pc.K_pos_x = K_x - pc.b_dir * pc.C_b;
  pc.c_F = K_F - pc.b_dir * pc.d_bF;
  L.reading = reading_of(*s.plant.environment);
  L.reading_per_torque = pc.D_F;
  L.loop = assemble_force_loop(pc);

  L.A_free = joint_space_inertia(s.plant.robot, q0)(free, free);
  // proofs/hybrid_control.md section 7, with the true inertia (rotor inertias included).
  const ForceMobility mob =
      force_mobility(L.A_free, ev0.coordinates.P * ev0.coordinates.J, ev0.coordinates.normal_row);
  L.Lambda_nn_kg = 1.0 / mob.unconstrained_per_kg;
  L.mobility_per_kg = mob.euclidean_per_kg;
  L.mobility_weighted_per_kg = mob.inertia_weighted_per_kg;
  return L;
}

Eigen::MatrixXd PositionLoopLinearisation::closed_loop(double sample_period_s) const {
  if (sample_period_s <= 0) return A_p + B_p * K;
  Eigen::MatrixXd Phi, Gamma;
  zero_order_hold(A_p, B_p, sample_period_s, Phi, Gamma);
  return Phi + Gamma * K;
}

PositionLoopLinearisation linearise_position_loop(const Experiment& e, double t0_s,
                                                  const DynamicModel& estimate,
                                                  const JointVector& q_rad) {
  // Free space, free-motion mode at the pose X^d(t0).
  OperatingSetup s;
  s.t0_s = t0_s;
  s.plant = e.plant;
  s.plant.environment.reset();
  s.plant.robot.options.include_friction = false;  // as in make_operating_setup
  class FreeMode final : public TaskReference {
   public:
    FreeMode(std::shared_ptr<const TaskReference> b, double t0) : f_(std::move(b), t0) {}
    ControlSpace space() const noexcept override { return f_.space(); }
    ReferenceSample sample(double t) const override {
      ReferenceSample r = f_.sample(t);
      r.mode = ControlMode::free_motion;
      r.desired.phase = TaskPhase::free_motion;
      return r;
    }

   private:
    FrozenReference f_;
  };
  const auto ref = std::make_shared<FreeMode>(e.reference, t0_s);
  const PositionLawGains law = scenario_position_gains(e);
  HybridControllerOptions co;
  co.dnl_inverse = e.scenario.controller.pseudo_inverse;
  DynamicModel est = estimate;
  est.options.include_friction = false;
  const HybridController ctl(est, e.plant.free_joints, ref, law, ForceLoopGains{}, co);
  const auto& free = s.plant.free_joints;
  const Eigen::Index n = static_cast<Eigen::Index>(free.size());
  PositionLoopLinearisation P;
  P.A_p.resize(2 * n, 2 * n);
  P.B_p.resize(2 * n, n);
  P.K.resize(n, 2 * n);
  const double z0 = 0;
  auto input = [&](const JointVector& q, const JointVector& qd) {
    ControllerInput in;
    in.t_s = t0_s;
    in.q_rad = q;
    in.qd_rad_s = qd;
    in.state = std::span<const double>(&z0, 1);
    return in;
  };
  const JointVector tau0 = ctl.torque(input(q_rad, JointVector::Zero()));
  for (Eigen::Index j = 0; j < 2 * n; ++j) {
    const double h = j < n ? kStepQ : kStepQd;
    JointVector qp = q_rad, qm = q_rad, qdp = JointVector::Zero(), qdm = JointVector::Zero();
    const int joint = free[static_cast<std::size_t>(j % n)];
    if (j < n) {
      qp(joint) += h;
      qm(joint) -= h;
    } else {
      qdp(joint) += h;
      qdm(joint) -= h;
    }
    P.A_p.col(j) = (plant_rate(s, qp, qdp, tau0) - plant_rate(s, qm, qdm, tau0)) / (2 * h);
    P.K.col(j) = (free_part(ctl.torque(input(qp, qdp)), free) -
                  free_part(ctl.torque(input(qm, qdm)), free)) /
                 (2 * h);
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    JointVector tp = tau0, tm = tau0;
    tp(free[static_cast<std::size_t>(j)]) += 1;
    tm(free[static_cast<std::size_t>(j)]) -= 1;
    P.B_p.col(j) = (plant_rate(s, q_rad, JointVector::Zero(), tp) -
                    plant_rate(s, q_rad, JointVector::Zero(), tm)) /
                   2;
  }
  P.A_free = joint_space_inertia(s.plant.robot, q_rad)(free, free);
  return P;
}

}  // namespace puma::gain_margins
