// Simulation cross-check of a worst case (cross_check.hpp).
#include "cross_check.hpp"

#include <cmath>

#include "dynamics/model_error.hpp"

namespace puma::worst_case {

double second_order_impulse_l1(double Kp, double Kv) {
  const double sigma = 0.5 * Kv, wd2 = Kp - sigma * sigma;
  if (wd2 <= 0) return 1.0 / Kp;  // h >= 0: its integral, 1 / Kp
  const double q = std::exp(-sigma * M_PI / std::sqrt(wd2));
  return (1 + q) / ((1 - q) * Kp);
}

CrossCheck simulate_worst_case(const Experiment& e, const ResidualSetup& setup, const ParameterVector& delta_full,
                               const std::vector<ArmState>& free_samples, int direction, double end_time_s) {
  CrossCheck out;
  out.direction = direction;
  DynamicModel estimate = perturbed_model(e.truth, delta_full);
  estimate.options.include_friction = e.scenario.controller.friction_compensation;
  const ControllerGains& g = e.scenario.controller.gains;
  const bool passive = setup.law == PositionLaw::passive;
  const auto m = static_cast<Eigen::Index>(e.scenario.task_dimension());
  auto to_task = [](const std::vector<double>& v) {
    return TaskVector(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
  };
  PositionLawGains law;
  if (passive) {
    law = PassiveGains{to_task(g.Lambda), Eigen::Map<const Eigen::VectorXd>(g.K_D.data(), static_cast<Eigen::Index>(g.K_D.size()))};
  } else {
    law = DnlGains{to_task(g.Kp), to_task(g.Kv)};
  }
  HybridControllerOptions co;
  co.dnl_inverse = e.scenario.controller.pseudo_inverse;
  const HybridController ctl(estimate, e.plant.free_joints, e.reference, law,
                             ForceLoopGains{g.K_f, g.K_fv, g.K_fi, g.F_desired_N}, co);
  SimulationOptions so = e.scenario.simulation;
  so.end_time_s = end_time_s;
  so.log_interval_s = 2e-3;
  // Free space: the planar semicircle starts on the plane, and with the bilateral contact of
  // the scenarios a touch of a few micrometres at t = 0 would glue the environment to the tool.
  SimulationModel plant = e.plant;
  plant.environment.reset();
  const SimulationResult r = simulate(plant, ctl, e.initial_state, so);
  out.ran = true;
  out.status = to_string(r.summary.status);
  if (r.summary.status != SimulationStatus::completed) out.status += ": " + r.summary.message;
  out.end_time_s = r.summary.end_time_s;
  out.max_abs_error.assign(static_cast<std::size_t>(m), 0.0);
  for (const TraceSample& s : r.trace) {
    ControllerInput in;
    in.t_s = s.t_s;
    in.q_rad = s.q_rad;
    in.qd_rad_s = s.qd_rad_s;
    in.state = s.controller_state;
    const TaskVector ec = ctl.evaluate(in).coordinates.e_c();
    for (Eigen::Index i = 0; i < m; ++i)
      out.max_abs_error[static_cast<std::size_t>(i)] = std::max(out.max_abs_error[static_cast<std::size_t>(i)], std::abs(ec(i)));
  }
  // The predicted bound from the residual along the samples, with this delta.
  Eigen::VectorXd delta(static_cast<Eigen::Index>(setup.active.size()));
  for (std::size_t j = 0; j < setup.active.size(); ++j) delta(static_cast<Eigen::Index>(j)) = delta_full(setup.active[j]);
  out.sup_residual.assign(static_cast<std::size_t>(m), 0.0);
  for (const ArmState& s : free_samples) {
    if (s.t_s > end_time_s + 1e-12) continue;
    const Eigen::VectorXd f = ResidualAtState(setup, s).residual(delta);
    for (Eigen::Index i = 0; i < m; ++i)
      out.sup_residual[static_cast<std::size_t>(i)] = std::max(out.sup_residual[static_cast<std::size_t>(i)], std::abs(f(i)));
  }
  out.predicted_bound.resize(static_cast<std::size_t>(m));
  out.within_bound = r.summary.status == SimulationStatus::completed;
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double factor = passive ? 1.0 / g.Lambda[k] : second_order_impulse_l1(g.Kp[k], g.Kv[k]);
    out.predicted_bound[k] = factor * out.sup_residual[k];
    if (out.max_abs_error[k] > out.predicted_bound[k]) out.within_bound = false;
  }
  return out;
}

}  // namespace puma::worst_case
