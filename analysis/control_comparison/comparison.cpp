#include "comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

#include "puma560/control/active_stiffness_controller.hpp"
#include "puma560/control/adaptive_computed_torque_controller.hpp"
#include "puma560/control/adaptive_slotine_li_controller.hpp"
#include "puma560/control/computed_torque_controller.hpp"
#include "puma560/control/decentralised_pid.hpp"
#include "puma560/control/external_hybrid_controller.hpp"
#include "puma560/control/impedance_controller.hpp"
#include "puma560/control/pushed_reference.hpp"
#include "puma560/control/raibert_craig_controller.hpp"
#include "puma560/control/task_joint_reference.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/scenario/scenario.hpp"

namespace puma::analysis {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

double rotation_angle_deg(const Eigen::Matrix3d& R) {
  return Eigen::AngleAxisd(R).angle() * kRadToDeg;
}

}  // namespace

namespace {

// The hybrid law's phase at a logged sample: its mode, F^d(t) and, in free motion, the point
// it follows (lib/puma560/experiment's rows do the same). Where the law cannot be evaluated (a
// singular S J_c) the reference's clock stays.
void law_phase(const HybridController& law, const TraceSample& s, ReferenceSample& ref,
               double& F_desired_N) {
  ControllerInput in;
  in.t_s = s.t_s;
  in.q_rad = s.q_rad;
  in.qd_rad_s = s.qd_rad_s;
  in.in_contact = s.in_contact;
  in.measured_force_N = s.measured_force_N;
  in.state = s.controller_state;
  try {
    const HybridEvaluation ev = law.evaluate(in);
    ref.mode = ev.mode;
    F_desired_N = ev.force_desired_N;
    if (ev.mode == ControlMode::free_motion) ref.desired.p_0E_m = ev.desired.p_0E_m;
  } catch (const std::exception&) {
  }
}

}  // namespace

RunMetrics trace_metrics(const SimulationResult& sim, const TaskReference& reference,
                         const KinematicParameters& kinematics,
                         const JointVector& torque_limits_N_m, double F_desired_N,
                         double settle_window_s, const HybridController* law) {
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
    ReferenceSample ref = reference.sample(s.t_s);
    double F_d = F_desired_N;
    if (law != nullptr) law_phase(*law, s, ref, F_d);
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
    const double ef = std::abs(s.measured_force_N - F_d);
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
  const Experiment& e = t.dnl;
  const TaskJointReference jr(e.truth.kinematics, e.plant.free_joints, e.reference,
                              e.initial_state.q_rad, t.contact_time_s + 0.01);
  const JointVector q_c = jr.sample(t.contact_time_s).q_rad;
  const ControlSpace space = e.reference->space();
  t.pose = tuning_pose(e.estimate, e.plant.free_joints, space, q_c,
                       e.reference->sample(t.contact_time_s).R_c0);
  t.pose_base =
      tuning_pose(e.estimate, e.plant.free_joints, space, q_c, Eigen::Matrix3d::Identity());
  return t;
}

namespace {

Eigen::VectorXd constant(Eigen::Index n, double v) { return Eigen::VectorXd::Constant(n, v); }

// The push of the structures without a force loop (pushed_reference.hpp); K_normal_N_m = 0:
// no programmed stiffness (the integral laws), d0 = F^d / k_e; plus the scenario's standoff
// (the surface lies that far beyond the planned contact point).
std::shared_ptr<const TaskReference> pushed(const TaskSetup& t, double K_normal_N_m) {
  const Experiment& e = t.dnl;
  const double d0 = push_depth_m(e.scenario.controller.gains.F_desired_N, K_normal_N_m,
                                 e.scenario.environment.stiffness.initial_N_m) +
                    e.scenario.environment.standoff_m;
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

// What every builder below needs: the task, the target, the tuning pose.
struct Context {
  const TaskSetup& setup;
  const Experiment& e;  // the DNL case-1 experiment (plant, estimate, reference)
  TuningTarget target;
  Eigen::Index n = 0;  // free joints
  Eigen::Index m = 0;  // compliance coordinates
  ForceLoopGains force;
  // The normal stiffness w^2 m_n that the inertia-shaped PD laws program at q_c (the
  // effective mass m_n along z_c: the normal compliance z_c^T K^-1 z_c of K = w^2 Lambda_c).
  double K_normal_N_m = 0;
};

constexpr const char* kPushText =
    "no force loop: reference pushed d0 = F^d (1/K_n + 1/k_e) into the surface";

void add_gain(StructureRow& row, std::string name, std::string unit, Eigen::MatrixXd value) {
  row.tuned_gains.push_back({std::move(name), std::move(unit), std::move(value)});
}

void add_dnl(StructureRow& row, const DnlGains& g) {
  add_gain(row, "inner K_p", "1/s^2", Eigen::VectorXd(g.Kp));
  add_gain(row, "inner K_v", "1/s", Eigen::VectorXd(g.Kv));
}

std::unique_ptr<Controller> raibert_craig(const Context& c, StructureRow& row, bool jinv) {
  row.label = jinv ? "Raibert-Craig J^-1" : "Raibert-Craig (S J)^+";
  row.equations = jinv ? "Fig. 2.11" : "(2.18)-(2.20)";
  row.force_handling = "PID force loop (3.28) along z_c";
  row.rule = kRuleJointPd;
  const JointPdMatrixGains g = joint_pd_gains(c.target, c.setup.pose.A_kg_m2);
  row.gains = std::string(rule_statement(row.rule)) + "; force loop of the scenario";
  add_gain(row, "K_p", "N m/rad", g.Kp_N_m_rad);
  add_gain(row, "K_v", "N m s/rad", g.Kv_N_m_s_rad);
  return std::make_unique<RaibertCraigController>(
      c.e.estimate, c.e.plant.free_joints, c.e.reference, g, c.force,
      jinv ? SelectionInverse::jacobian_inverse : SelectionInverse::pseudo_inverse);
}

std::unique_ptr<Controller> active_stiffness(const Context& c, StructureRow& row) {
  row.label = "Active stiffness";
  row.equations = "(2.8)-(2.13)";
  row.rule = kRuleCartesian;
  row.force_handling = std::string(kPushText) + ", K_n = w^2 m_n";
  const CartesianPdGains k = cartesian_pd_gains(c.target, c.setup.pose_base.Lambda_c);
  const JointPdMatrixGains d = joint_pd_gains(c.target, c.setup.pose.A_kg_m2);
  row.gains =
      std::string(rule_statement(row.rule)) + " in the base frame (R_c0 = I); K_v = 2 z w A";
  add_gain(row, "K_c", "N/m, N m/rad", k.K);
  add_gain(row, "K_v", "N m s/rad", d.Kv_N_m_s_rad);
  add_gain(row, "K_n", "N/m", Eigen::MatrixXd::Constant(1, 1, c.K_normal_N_m));
  return std::make_unique<ActiveStiffnessController>(
      c.e.estimate, c.e.plant.free_joints, c.e.reference->space(), Eigen::Matrix3d::Identity(),
      joint_reference(c.setup, pushed(c.setup, c.K_normal_N_m)), k.K, d.Kv_N_m_s_rad);
}

std::unique_ptr<Controller> impedance(const Context& c, StructureRow& row) {
  row.label = "Impedance, no force sensor";
  row.equations = "(2.14)-(2.15), Fig. 2.8";
  row.rule = kRuleCartesian;
  row.force_handling = std::string(kPushText) + ", K_n = w^2 m_n";
  const CartesianPdGains k = cartesian_pd_gains(c.target, c.setup.pose.Lambda_c);
  row.gains = std::string(rule_statement(row.rule)) + ", c the compliance frame at contact";
  add_gain(row, "K", "N/m, N m/rad", k.K);
  add_gain(row, "B", "N s/m, N m s/rad", k.B);
  add_gain(row, "K_n", "N/m", Eigen::MatrixXd::Constant(1, 1, c.K_normal_N_m));
  return std::make_unique<ImpedanceController>(c.e.estimate, c.e.plant.free_joints,
                                               pushed(c.setup, c.K_normal_N_m), k.K, k.B);
}

std::unique_ptr<Controller> impedance_force(const Context& c, StructureRow& row) {
  row.label = "Impedance, force sensor";
  row.equations = "(2.16), Fig. 2.9";
  row.rule = kRuleFilter;
  const ImpedanceParameters Z = impedance_filter(c.target, c.setup.pose.axis_mass_kg);
  const DnlGains inner = decoupled_pd_gains(c.target, c.m);
  const double K_n = Z.K_N_m[Z.K_N_m.size() - 1];
  row.force_handling = std::string(kPushText) + ", K_n = filter K; measured force -> 1/Z(s)";
  row.gains =
      std::string(rule_statement(row.rule)) + "; inner loop " + rule_statement(kRuleDecoupled);
  add_gain(row, "Lambda", "kg", Z.Lambda_kg);
  add_gain(row, "B", "N s/m", Z.B_N_s_m);
  add_gain(row, "K", "N/m", Z.K_N_m);
  add_dnl(row, inner);
  return std::make_unique<AdmittanceImpedanceController>(c.e.estimate, c.e.plant.free_joints,
                                                         pushed(c.setup, K_n), Z, inner);
}

std::unique_ptr<Controller> external_hybrid(const Context& c, StructureRow& row) {
  row.label = "External hybrid";
  row.equations = "Fig. 2.15";
  row.force_handling = "PI force -> position increment along z_c";
  row.rule = kRuleExternal;
  const ExternalForceLoopGains f = external_force_gains(
      c.target, c.e.scenario.environment.stiffness.initial_N_m, c.force.F_desired_N);
  const DnlGains inner = decoupled_pd_gains(c.target, c.m);
  row.gains = std::string(rule_statement(row.rule)) + " (nominal k_e); inner loop " +
              rule_statement(kRuleDecoupled);
  add_gain(row, "C_p", "m/N", Eigen::MatrixXd::Constant(1, 1, f.C_p_m_N));
  add_gain(row, "C_i", "m/(N s)", Eigen::MatrixXd::Constant(1, 1, f.C_i_m_N_s));
  add_dnl(row, inner);
  return std::make_unique<ExternalHybridController>(c.e.estimate, c.e.plant.free_joints,
                                                    c.e.reference, inner, f);
}

void add_pid(StructureRow& row, const JointPidMatrixGains& g) {
  add_gain(row, "K_p", "N m/rad", g.Kp);
  add_gain(row, "K_v", "N m s/rad", g.Kv);
  add_gain(row, "K_I", "N m/(rad s)", g.Ki);
}

std::unique_ptr<Controller> computed_torque(const Context& c, StructureRow& row) {
  row.label = "Computed torque (desired state)";
  row.equations = "(2.21)-(2.22)";
  row.force_handling = std::string(kPushText) + " (K_n = inf: integral action); q^d = IK of it";
  row.rule = kRuleJointPid;
  const JointPidMatrixGains g = joint_pid_gains(c.target, c.setup.pose.A_kg_m2);
  row.gains = rule_statement(row.rule);
  add_pid(row, g);
  return std::make_unique<ComputedTorqueController>(c.e.estimate, c.e.plant.free_joints,
                                                    joint_reference(c.setup, pushed(c.setup, 0)), g,
                                                    ModelPoint::desired_state);
}

std::unique_ptr<Controller> decentralised(const Context& c, StructureRow& row) {
  row.label = "Decentralised PID";
  row.equations = "(2.25)-(2.26)";
  row.force_handling = std::string(kPushText) + " (K_n = inf: integral action); q^d = IK of it";
  row.rule = kRuleDecentralised;
  const Eigen::MatrixXd a = c.setup.pose.A_kg_m2.diagonal().asDiagonal();
  const JointPidMatrixGains g = joint_pid_gains(c.target, a);
  row.gains = rule_statement(row.rule);
  add_pid(row, g);
  return std::make_unique<DecentralisedPidController>(
      c.e.plant.free_joints, joint_reference(c.setup, pushed(c.setup, 0)),
      JointPidGains{g.Kp.diagonal(), g.Kv.diagonal(), g.Ki.diagonal()});
}

std::unique_ptr<Controller> slotine_li(const Context& c, StructureRow& row) {
  row.label = "Adaptive Slotine-Li";
  row.equations = "(2.29)-(2.30)";
  row.force_handling = std::string(kPushText) + ", K_n = w^2 m_n; q^d = IK of it";
  row.rule = kRulePassivity;
  const PassivityGains p = passivity_gains(c.target, c.setup.pose.A_kg_m2);
  SlotineLiAdaptiveGains ag;
  ag.Lambda_1_s = p.Lambda_1_s;
  ag.K_D_N_m_s_rad = p.K_D_N_m_s_rad;
  ag.Gamma_inverse = ParameterVector::Constant(20.0);
  row.gains = std::string(rule_statement(row.rule)) + "; Gamma^-1 = 20 I (not part of the rule)";
  add_gain(row, "Lambda", "1/s", p.Lambda_1_s);
  add_gain(row, "K_D", "N m s/rad", p.K_D_N_m_s_rad);
  add_gain(row, "K_n", "N/m", Eigen::MatrixXd::Constant(1, 1, c.K_normal_N_m));
  return std::make_unique<SlotineLiAdaptiveController>(
      c.e.estimate, c.e.plant.free_joints,
      joint_reference(c.setup, pushed(c.setup, c.K_normal_N_m)), ag);
}

std::unique_ptr<Controller> adaptive_computed_torque(const Context& c, StructureRow& row) {
  row.label = "Adaptive computed torque";
  row.equations = "(2.27)-(2.28)";
  row.force_handling = std::string(kPushText) + ", K_n = w^2 m_n; q^d = IK of it";
  row.rule = kRuleDecoupled;
  const DnlGains d = decoupled_pd_gains(c.target, c.n);
  AdaptiveComputedTorqueGains ag;
  ag.Kp = Eigen::VectorXd(d.Kp);
  ag.Kv = Eigen::VectorXd(d.Kv);
  ag.Psi = constant(c.n, 5);
  ag.Gamma_inverse = ParameterVector::Constant(20.0);
  ag.acceleration_filter_s = 0.005;
  row.gains = std::string(rule_statement(row.rule)) +
              "; Psi 5 1/s, Gamma^-1 = 20 I, q_dd from a 5 ms filter of q_dot (not part of the "
              "rule)";
  add_gain(row, "K_p", "1/s^2", ag.Kp);
  add_gain(row, "K_v", "1/s", ag.Kv);
  add_gain(row, "K_n", "N/m", Eigen::MatrixXd::Constant(1, 1, c.K_normal_N_m));
  return std::make_unique<AdaptiveComputedTorqueController>(
      c.e.estimate, c.e.plant.free_joints,
      joint_reference(c.setup, pushed(c.setup, c.K_normal_N_m)), ag);
}

// The structure's controller with the rule's gains (row: label, equations, gains, rule).
std::unique_ptr<Controller> build_structure(const Context& c, const std::string& id,
                                            StructureRow& row) {
  if (id == "raibert_craig_jinv" || id == "raibert_craig_pinv") {
    return raibert_craig(c, row, id == "raibert_craig_jinv");
  }
  if (id == "active_stiffness") return active_stiffness(c, row);
  if (id == "impedance") return impedance(c, row);
  if (id == "impedance_force") return impedance_force(c, row);
  if (id == "external_hybrid") return external_hybrid(c, row);
  if (id == "computed_torque") return computed_torque(c, row);
  if (id == "decentralised_pid") return decentralised(c, row);
  if (id == "adaptive_slotine_li") return slotine_li(c, row);
  if (id == "adaptive_computed_torque") return adaptive_computed_torque(c, row);
  throw std::invalid_argument("unknown structure '" + id + "'");
}

}  // namespace

std::unique_ptr<Controller> make_structure_controller(const TaskSetup& setup, const std::string& id,
                                                      StructureRow& row) {
  const Experiment& e = setup.dnl;
  const ControllerGains& g = e.scenario.controller.gains;
  const TuningTarget target = thesis_dnl_target();
  const Context c{
      .setup = setup,
      .e = e,
      .target = target,
      .n = static_cast<Eigen::Index>(e.plant.free_joints.size()),
      .m = task_dimension(e.reference->space()),
      .force = ForceLoopGains{g.K_f, g.K_fv, g.K_fi, g.F_desired_N},
      .K_normal_N_m = target.omega_n_rad_s * target.omega_n_rad_s * setup.pose.normal_mass_kg()};
  return build_structure(c, id, row);
}

StructureRow run_structure(const TaskSetup& setup, const std::string& id,
                           const ComparisonSettings& s) {
  StructureRow row;
  row.task = setup.task;
  row.id = id;
  const Experiment& e = id == "passive_pid" ? setup.passive : setup.dnl;
  std::unique_ptr<Controller> owned;
  const Controller* c = nullptr;
  if (id == "dnl_pid" || id == "passive_pid") {
    row.label = id == "dnl_pid" ? "DNL/PID (thesis)" : "Passive/PID (thesis)";
    row.equations = id == "dnl_pid" ? "(3.17)-(3.29)" : "(3.38)-(3.53), SPEC form";
    row.force_handling = "PID force loop (3.28) along z_c";
    row.gains = "scenario file " + e.scenario.name;
    row.rule = kRuleThesis;
    c = e.controller.get();
  } else {
    owned = make_structure_controller(setup, id, row);
    c = owned.get();
  }
  const ControllerGains& g = e.scenario.controller.gains;
  const SimulationResult sim = simulate(e.plant, *c, e.initial_state, e.scenario.simulation);
  const bool thesis_law = id == "dnl_pid" || id == "passive_pid";
  row.metrics =
      trace_metrics(sim, *e.reference, e.truth.kinematics, e.model.torque_limits_N_m(),
                    g.F_desired_N, s.settle_window_s, thesis_law ? e.controller.get() : nullptr);
  return row;
}

}  // namespace puma::analysis
