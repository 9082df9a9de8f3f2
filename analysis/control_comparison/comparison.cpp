#include "comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

#include "control/active_stiffness_controller.hpp"
#include "control/adaptive_computed_torque_controller.hpp"
#include "control/adaptive_slotine_li_controller.hpp"
#include "control/computed_torque_controller.hpp"
#include "control/decentralised_pid.hpp"
#include "control/external_hybrid_controller.hpp"
#include "control/impedance_controller.hpp"
#include "control/pushed_reference.hpp"
#include "control/raibert_craig_controller.hpp"
#include "control/task_joint_reference.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "scenario/scenario.hpp"

namespace puma::analysis {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

double rotation_angle_deg(const Eigen::Matrix3d& R) {
  return Eigen::AngleAxisd(R).angle() * kRadToDeg;
}

}  // namespace

RunMetrics trace_metrics(const SimulationResult& sim, const TaskReference& reference,
                         const KinematicParameters& kinematics,
                         const JointVector& torque_limits_N_m, double F_desired_N,
                         double settle_window_s) {
  RunMetrics m;
  m.status = to_string(sim.summary.status);
  m.end_time_s = sim.summary.end_time_s;
  if (sim.summary.status != SimulationStatus::completed) m.message = sim.summary.message;
  for (const ContactEvent& ev : sim.summary.contact_events) {
    if (ev.onset && m.onset_time_s < 0) {
      m.onset_time_s = ev.t_s;
      m.onset_normal_speed_m_s = ev.normal_speed_m_s;
    }
    if (!ev.onset) ++m.contact_releases;
  }
  const double settled_from = std::max(m.onset_time_s, 0.0) + settle_window_s;
  double sum_f2 = 0;
  int settled_n = 0;
  for (const TraceSample& s : sim.trace) {
    const ReferenceSample ref = reference.sample(s.t_s);
    const Pose X = forward_kinematics(kinematics, s.q_rad);
    const Eigen::Vector3d e0 = ref.desired.p_0E_m - X.translation();
    const double eo = rotation_angle_deg(ref.desired.R_0E * X.linear().transpose());
    for (int j = 0; j < kDof; ++j) {
      const double r = std::abs(s.tau_N_m(j)) / torque_limits_N_m(j);
      if (r > m.peak_torque_ratio) {
        m.peak_torque_ratio = r;
        m.peak_torque_joint = j + 1;
      }
    }
    if (ref.mode == ControlMode::free_motion) {
      m.free_present = true;
      m.free_max_position_error_m = std::max(m.free_max_position_error_m, e0.norm());
      m.free_max_orientation_error_deg = std::max(m.free_max_orientation_error_deg, eo);
      continue;
    }
    m.contact_present = true;
    const Eigen::Vector3d ec = ref.R_c0 * e0;
    const double et = std::max(std::abs(ec.x()), std::abs(ec.y()));
    const double ef = std::abs(s.measured_force_N - F_desired_N);
    m.hybrid_max_tangential_error_m = std::max(m.hybrid_max_tangential_error_m, et);
    m.hybrid_max_orientation_error_deg = std::max(m.hybrid_max_orientation_error_deg, eo);
    m.max_force_error_N = std::max(m.max_force_error_N, ef);
    m.peak_measured_force_N = std::max(m.peak_measured_force_N, s.measured_force_N);
    if (s.t_s >= settled_from) {
      m.settled_present = true;
      ++settled_n;
      m.hybrid_settled_max_tangential_error_m =
          std::max(m.hybrid_settled_max_tangential_error_m, et);
      m.hybrid_settled_max_orientation_error_deg =
          std::max(m.hybrid_settled_max_orientation_error_deg, eo);
      m.settled_max_force_error_N = std::max(m.settled_max_force_error_N, ef);
      sum_f2 += ef * ef;
    }
  }
  m.settled_rms_force_error_N = settled_n > 0 ? std::sqrt(sum_f2 / settled_n) : 0.0;
  m.force_overshoot_N = std::max(0.0, m.peak_measured_force_N - F_desired_N);
  m.torque_limits_respected = m.peak_torque_ratio <= 1.0;
  return m;
}

const std::vector<std::string>& structure_ids() {
  static const std::vector<std::string> ids = {
      "dnl_pid",          "passive_pid",       "raibert_craig_jinv",  "raibert_craig_pinv",
      "active_stiffness", "impedance",         "impedance_force",     "external_hybrid",
      "computed_torque",  "decentralised_pid", "adaptive_slotine_li", "adaptive_computed_torque"};
  return ids;
}

TaskSetup make_task_setup(const ComparisonSettings& s, const std::string& task) {
  namespace fs = std::filesystem;
  const fs::path dir = s.scenarios_dir;
  auto load = [&](const std::string& law) {
    Scenario sc = load_scenario_file((dir / (task + "_" + law + "_case1.json")).string());
    return sc;
  };
  Scenario dnl = load("dnl"), passive = load("passive");
  TaskSetup t;
  t.task = task;
  t.dnl = make_experiment(dnl);
  t.contact_time_s =
      t.dnl.reference->space() == ControlSpace::planar
          ? dynamic_cast<const PlanarTaskReference&>(*t.dnl.reference).trajectory().contact_time_s
          : dynamic_cast<const SphereTaskReference&>(*t.dnl.reference).trajectory().contact_time_s;
  if (s.quick) {
    dnl.simulation.end_time_s = std::min(dnl.simulation.end_time_s, t.contact_time_s + 0.6);
    dnl.simulation.step_s = 2e-4;
    passive.simulation.step_s = 2e-4;
    passive.simulation.end_time_s = dnl.simulation.end_time_s;
    t.dnl = make_experiment(dnl);
  }
  t.passive = make_experiment(passive);
  return t;
}

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

Eigen::VectorXd constant(Eigen::Index n, double v) { return Eigen::VectorXd::Constant(n, v); }

// The push of the structures without a force loop (pushed_reference.hpp).
std::shared_ptr<const TaskReference> pushed(const TaskSetup& t, double K_normal_N_m) {
  const Experiment& e = t.dnl;
  const double d0 = push_depth_m(e.scenario.controller.gains.F_desired_N, K_normal_N_m,
                                 e.scenario.environment.stiffness.initial_N_m);
  std::optional<SphereCentre> sphere;
  if (e.scenario.task_kind() == TaskKind::sphere) {
    const auto& p = std::get<SphereTaskParameters>(e.scenario.task);
    sphere = SphereCentre{p.sphere_centre_0_m, p.sphere_radius_m};
  }
  return std::make_shared<PushedTaskReference>(e.reference, t.contact_time_s, d0, 0.5, sphere);
}

std::shared_ptr<const JointReference> joint_reference(const TaskSetup& t,
                                                      std::shared_ptr<const TaskReference> ref) {
  const Experiment& e = t.dnl;
  return std::make_shared<TaskJointReference>(e.truth.kinematics, e.plant.free_joints,
                                              std::move(ref), e.initial_state.q_rad,
                                              e.scenario.simulation.end_time_s + 0.01);
}

}  // namespace

StructureRow run_structure(const TaskSetup& setup, const std::string& id,
                           const ComparisonSettings& s) {
  StructureRow row;
  row.task = setup.task;
  row.id = id;
  const Experiment& e = id == "passive_pid" ? setup.passive : setup.dnl;
  const bool planar = e.reference->space() == ControlSpace::planar;
  const auto n = static_cast<Eigen::Index>(e.plant.free_joints.size());
  const Eigen::Index m = planar ? 3 : 6;
  const ControllerGains& g = e.scenario.controller.gains;
  const ForceLoopGains force{g.K_f, g.K_fv, g.K_fi, g.F_desired_N};
  const DnlGains thesis_dnl{constant(m, 25000), constant(m, 158)};
  std::unique_ptr<Controller> owned;
  const Controller* c = nullptr;
  const std::string push_text =
      "no force loop: reference pushed d0 = F^d (1/K_n + 1/k_e) into the surface";
  if (id == "dnl_pid" || id == "passive_pid") {
    row.label = id == "dnl_pid" ? "DNL/PID (thesis)" : "Passive/PID (thesis)";
    row.equations = id == "dnl_pid" ? "(3.17)-(3.29)" : "(3.38)-(3.53), SPEC form";
    row.force_handling = "PID force loop (3.28) along z_c";
    row.gains = "scenario file " + e.scenario.name;
    c = e.controller.get();
  } else if (id == "raibert_craig_jinv" || id == "raibert_craig_pinv") {
    const bool jinv = id == "raibert_craig_jinv";
    row.label = jinv ? "Raibert-Craig J^-1" : "Raibert-Craig (S J)^+";
    row.equations = jinv ? "Fig. 2.11" : "(2.18)-(2.20)";
    row.force_handling = "PID force loop (3.28) along z_c";
    row.gains = "joint PD K_p 1000 N m/rad, K_v 50 N m s/rad; force loop of the scenario";
    owned = std::make_unique<RaibertCraigController>(
        e.estimate, e.plant.free_joints, e.reference,
        JointPdGains{constant(n, 1000), constant(n, 50)}, force,
        jinv ? SelectionInverse::jacobian_inverse : SelectionInverse::pseudo_inverse);
  } else if (id == "active_stiffness") {
    row.label = "Active stiffness";
    row.equations = "(2.8)-(2.13)";
    const double K = 20000, Kr = 200;
    row.force_handling = push_text + fmt(", K_n = %g N/m", K);
    row.gains = fmt("K_c = %g N/m, %g N m/rad (isotropic, so R_c0 = I), K_v 50 N m s/rad", K, Kr);
    Eigen::VectorXd K_c(m);
    if (planar) {
      K_c << K, K, Kr;
    } else {
      K_c << K, K, K, Kr, Kr, Kr;
    }
    owned = std::make_unique<ActiveStiffnessController>(
        e.estimate, e.plant.free_joints, e.reference->space(), Eigen::Matrix3d::Identity(),
        joint_reference(setup, pushed(setup, K)), K_c, constant(n, 50));
  } else if (id == "impedance") {
    row.label = "Impedance, no force sensor";
    row.equations = "(2.14)-(2.15), Fig. 2.8";
    const double K = 20000, B = 600, Kr = 200, Br = 10;
    row.force_handling = push_text + fmt(", K_n = %g N/m", K);
    row.gains =
        fmt("K = %g N/m, B = %g N s/m; rotation %g N m/rad", K, B, Kr) + fmt(", %g N m s/rad", Br);
    Eigen::VectorXd K_c(m), B_c(m);
    if (planar) {
      K_c << K, K, Kr;
      B_c << B, B, Br;
    } else {
      K_c << K, K, K, Kr, Kr, Kr;
      B_c << B, B, B, Br, Br, Br;
    }
    owned = std::make_unique<ImpedanceController>(e.estimate, e.plant.free_joints, pushed(setup, K),
                                                  K_c, B_c);
  } else if (id == "impedance_force") {
    row.label = "Impedance, force sensor";
    row.equations = "(2.16), Fig. 2.9";
    const double L = 2, B = 60, K = 1000;
    row.force_handling = push_text + fmt(", K_n = %g N/m; measured force -> 1/Z(s)", K);
    row.gains = fmt("Lambda %g kg, B %g N s/m, K %g N/m; inner DNL K_p 25000, K_v 158", L, B, K);
    const Eigen::Index np = planar ? 2 : 3;
    owned = std::make_unique<AdmittanceImpedanceController>(
        e.estimate, e.plant.free_joints, pushed(setup, K),
        ImpedanceParameters{constant(np, L), constant(np, B), constant(np, K)}, thesis_dnl);
  } else if (id == "external_hybrid") {
    row.label = "External hybrid";
    row.equations = "Fig. 2.15";
    row.force_handling = "PI force -> position increment along z_c";
    row.gains = "C_p 0, C_i 2e-4 m/(N s); inner DNL K_p 25000, K_v 158";
    owned = std::make_unique<ExternalHybridController>(
        e.estimate, e.plant.free_joints, e.reference, thesis_dnl,
        ExternalForceLoopGains{0.0, 2e-4, g.F_desired_N});
  } else if (id == "computed_torque") {
    row.label = "Computed torque (desired state)";
    row.equations = "(2.21)-(2.22)";
    row.force_handling = push_text + " (K_n = inf); q^d = IK of it";
    row.gains = "PID 400 N m/rad, 40 N m s/rad, 200 N m/(rad s)";
    owned = std::make_unique<ComputedTorqueController>(
        e.estimate, e.plant.free_joints, joint_reference(setup, pushed(setup, 0)),
        JointPidGains{constant(n, 400), constant(n, 40), constant(n, 200)},
        ModelPoint::desired_state);
  } else if (id == "decentralised_pid") {
    row.label = "Decentralised PID";
    row.equations = "(2.25)-(2.26)";
    row.force_handling = push_text + " (K_n = inf); q^d = IK of it";
    row.gains = "triple pole at -15 rad/s on a_j = max A_jj";
    const InertiaDiagonalMaximum a = max_inertia_diagonal(e.estimate, e.model.lower_limits_rad(),
                                                          e.model.upper_limits_rad(), 2000);
    owned = std::make_unique<DecentralisedPidController>(
        e.plant.free_joints, joint_reference(setup, pushed(setup, 0)),
        decentralised_pid_gains(e.estimate, a.a_kg_m2, e.plant.free_joints, constant(n, 15)));
  } else if (id == "adaptive_slotine_li") {
    row.label = "Adaptive Slotine-Li";
    row.equations = "(2.29)-(2.30)";
    row.force_handling = push_text + " (K_n = inf); q^d = IK of it";
    row.gains = "Lambda 5 1/s, K_D 30 N m s/rad, Gamma^-1 = 20 I";
    SlotineLiAdaptiveGains ag;
    ag.Lambda_1_s = constant(n, 5);
    ag.K_D_N_m_s_rad = constant(n, 30);
    ag.Gamma_inverse = ParameterVector::Constant(20.0);
    owned = std::make_unique<SlotineLiAdaptiveController>(
        e.estimate, e.plant.free_joints, joint_reference(setup, pushed(setup, 0)), ag);
  } else if (id == "adaptive_computed_torque") {
    row.label = "Adaptive computed torque";
    row.equations = "(2.27)-(2.28)";
    row.force_handling = push_text + " (K_n = inf); q^d = IK of it";
    AdaptiveComputedTorqueGains ag;
    ag.Kp = constant(n, 400);
    ag.Kv = constant(n, 40);
    ag.Psi = constant(n, 5);
    ag.Gamma_inverse = ParameterVector::Constant(20.0);
    ag.acceleration_filter_s = 0.005;
    row.gains =
        "K_p 400 1/s^2, K_v 40 1/s, Psi 5 1/s, Gamma^-1 = 20 I; q_dd from a 5 ms filter of q_dot";
    owned = std::make_unique<AdaptiveComputedTorqueController>(
        e.estimate, e.plant.free_joints, joint_reference(setup, pushed(setup, 0)), ag);
  } else {
    throw std::invalid_argument("unknown structure '" + id + "'");
  }
  if (!c) c = owned.get();
  const SimulationResult sim = simulate(e.plant, *c, e.initial_state, e.scenario.simulation);
  row.metrics = trace_metrics(sim, *e.reference, e.truth.kinematics, e.model.torque_limits_N_m(),
                              g.F_desired_N, s.settle_window_s);
  return row;
}

}  // namespace puma::analysis
