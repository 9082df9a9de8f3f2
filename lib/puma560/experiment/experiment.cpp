#include "puma560/experiment/experiment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "puma560/control/task_coordinates.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/dynamics/model_error.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "puma560/output/number_format.hpp"

namespace puma {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

TaskVector to_task_vector(const std::vector<double>& v) {
  TaskVector t(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) t[static_cast<Eigen::Index>(i)] = v[i];
  return t;
}

DynamicModel estimate_of(const DynamicModel& truth, const Scenario& s) {
  DynamicModel est;
  switch (s.model_error.kind) {
    case ModelErrorKind::none: est = truth; break;
    case ModelErrorKind::scaled: est = scaled_model(truth, s.model_error.percent / 100.0); break;
    case ModelErrorKind::random_box:
      est = perturbed_model(
          truth, random_relative_error(s.model_error.percent / 100.0, s.model_error.seed));
      break;
  }
  est.options.include_friction = s.controller.friction_compensation;
  return est;
}

// The scenario's hybrid controller on the experiment's estimate, reference and free joints.
std::shared_ptr<const HybridController> hybrid_controller_of(const Experiment& e) {
  const Scenario& scenario = e.scenario;
  const ControllerGains& g = scenario.controller.gains;
  PositionLawGains law;
  if (scenario.controller.type == "dnl_pid") {
    law = DnlGains{to_task_vector(g.Kp), to_task_vector(g.Kv)};
  } else if (scenario.controller.type == "passive_pid") {
    PassiveGains pg;
    pg.Lambda = to_task_vector(g.Lambda);
    pg.K_D =
        Eigen::Map<const Eigen::VectorXd>(g.K_D.data(), static_cast<Eigen::Index>(g.K_D.size()));
    law = pg;
  } else {
    throw ScenarioError(
        origin_of(scenario) + ": key 'controller.type': '" + scenario.controller.type +
        "' is not a hybrid controller of this tool (expected dnl_pid or passive_pid)");
  }
  const ForceLoopGains fg{g.K_f, g.K_fv, g.K_fi, g.F_desired_N};
  try {
    HybridControllerOptions co;
    co.dnl_inverse = scenario.controller.pseudo_inverse;
    co.contact_entry = scenario.controller.contact_entry;
    co.passive_damping = scenario.controller.passive_damping;
    return std::make_shared<HybridController>(e.estimate, e.plant.free_joints, e.reference, law, fg,
                                              co);
  } catch (const std::invalid_argument& ex) {
    throw ScenarioError(origin_of(scenario) + ": " + ex.what());
  }
}

}  // namespace

Experiment make_experiment(const Scenario& scenario, const std::string& base_dir) {
  Experiment e;
  e.scenario = scenario;
  e.model = scenario_model(scenario, base_dir);
  e.truth = dynamic_model(e.model);
  e.truth.kinematics = kinematic_parameters(e.model, scenario.tool_length_m);
  e.estimate = estimate_of(e.truth, scenario);

  e.plant.robot = e.truth;
  EnvironmentParameters env = scenario.environment;
  ReachabilityOptions ro;
  if (scenario.task_kind() == TaskKind::planar) {
    PlanarTaskParameters p = std::get<PlanarTaskParameters>(scenario.task);
    p.tool_length_m = scenario.tool_length_m;
    const PlanarTrajectory traj =
        make_planar_trajectory(p, e.truth.kinematics.d2_m + e.truth.kinematics.d3_m);
    const ContactPlane plane = planar_contact_plane(traj);
    // The plane through AB, moved by the standoff along the inward normal.
    env.surface = PlaneSurface{plane.point_0_m - env.standoff_m * plane.normal_0, plane.normal_0};
    e.reference = std::make_shared<PlanarTaskReference>(traj);
    e.plant.free_joints = kPlanarFreeJoints;
    ro.lock_planar_joints = true;
    e.reachability = check_planar_task(e.model, p, ro);
  } else {
    SphereTaskParameters p = std::get<SphereTaskParameters>(scenario.task);
    p.tool_length_m = scenario.tool_length_m;
    const SphereTrajectory traj = make_sphere_trajectory(p);
    if (!(env.standoff_m < p.sphere_radius_m)) {
      throw ScenarioError(origin_of(scenario) +
                          ": key 'environment.standoff_m': expected less than the sphere radius");
    }
    env.surface = SphereSurface{p.sphere_centre_0_m, p.sphere_radius_m - env.standoff_m};
    e.reference = std::make_shared<SphereTaskReference>(traj);
    e.plant.free_joints = kAllJoints;
    e.reachability = check_sphere_task(e.model, p, ro);
  }
  e.plant.environment = env;
  if (!e.reachability.reachable) {
    throw ScenarioError(
        origin_of(scenario) +
        ": the task is not reachable inside the joint limits: " + to_string(e.reachability));
  }
  e.initial_state.q_rad = e.reachability.q_start_rad;
  e.initial_state.qd_rad_s.setZero();

  e.controller = hybrid_controller_of(e);
  return e;
}

Experiment with_model_error(const Experiment& reference, const ModelErrorSpec& model_error) {
  Experiment e = reference;
  e.scenario.model_error = model_error;
  e.estimate = estimate_of(e.truth, e.scenario);
  e.controller = hybrid_controller_of(e);
  return e;
}

namespace {

ControllerInput input_of(const Experiment& e, const TraceSample& s) {
  ControllerInput in;
  in.t_s = s.t_s;
  in.q_rad = s.q_rad;
  in.qd_rad_s = s.qd_rad_s;
  in.in_contact = s.in_contact;
  in.measured_force_N = s.measured_force_N;
  const ContactGeometry g = contact_geometry(e.plant, s.q_rad, s.qd_rad_s);
  in.outward_normal_0 = g.pen.outward_normal_0;
  in.penetration_m = g.pen.delta_m;
  in.penetration_rate_m_s = g.pen.delta_dot_m_s;
  in.measured_wrench_0E.setZero();
  in.measured_wrench_0E.head<3>() = -s.measured_force_N * g.pen.outward_normal_0;
  in.state = s.controller_state;
  return in;
}

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

struct Accumulator {
  PhaseSummary s;
  double sum_pos2 = 0, sum_rot2 = 0, sum_f2 = 0, sum_f2_settled = 0;
  int settled_samples = 0;
};

void accumulate(Accumulator& a, const ExperimentRow& r, const JointVector& lower,
                const JointVector& upper, const JointVector& tau_limit, bool settled) {
  PhaseSummary& s = a.s;
  if (!s.present) {
    s.present = true;
    s.start_s = r.t_s;
    s.min_joint_limit_margin_rad = std::numeric_limits<double>::infinity();
    s.min_sigma_min = std::numeric_limits<double>::infinity();
  }
  s.end_s = r.t_s;
  ++s.samples;
  const double ep = r.e_base_m.norm();
  const double eo = r.e_base_rot_rad.norm() * kRadToDeg;
  s.max_position_error_m = std::max(s.max_position_error_m, ep);
  s.max_orientation_error_deg = std::max(s.max_orientation_error_deg, eo);
  a.sum_pos2 += ep * ep;
  a.sum_rot2 += eo * eo;
  s.max_abs_compliance_error_m = s.max_abs_compliance_error_m.cwiseMax(r.e_compliance_m.cwiseAbs());
  const Eigen::Vector3d eo_c = r.e_orientation_rad.cwiseAbs() * kRadToDeg;
  s.max_abs_orientation_error_deg = s.max_abs_orientation_error_deg.cwiseMax(eo_c);
  if (r.mode == ControlMode::contact) {
    const double ef = std::abs(r.measured_force_N - r.desired_force_N);
    s.max_force_error_N = std::max(s.max_force_error_N, ef);
    a.sum_f2 += ef * ef;
    s.max_force_N = std::max(s.max_force_N, r.contact_force_N);
    if (settled) {
      ++a.settled_samples;
      s.settled_max_abs_compliance_error_m =
          s.settled_max_abs_compliance_error_m.cwiseMax(r.e_compliance_m.cwiseAbs());
      s.settled_max_abs_orientation_error_deg =
          s.settled_max_abs_orientation_error_deg.cwiseMax(eo_c);
      s.settled_max_force_error_N = std::max(s.settled_max_force_error_N, ef);
      a.sum_f2_settled += ef * ef;
    }
  }
  for (int j = 0; j < kDof; ++j) {
    const double t = std::abs(r.tau_N_m(j));
    s.peak_abs_torque_N_m(j) = std::max(s.peak_abs_torque_N_m(j), t);
    s.peak_torque_ratio(j) = std::max(s.peak_torque_ratio(j), t / tau_limit(j));
    const double margin = std::min(r.q_rad(j) - lower(j), upper(j) - r.q_rad(j));
    if (margin < s.min_joint_limit_margin_rad) {
      s.min_joint_limit_margin_rad = margin;
      s.min_joint_limit_margin_joint = j + 1;
    }
  }
  s.min_sigma_min = std::min(s.min_sigma_min, r.sigma_min);
}

void finish(Accumulator& a) {
  PhaseSummary& s = a.s;
  if (!s.present) return;
  s.rms_position_error_m = std::sqrt(a.sum_pos2 / s.samples);
  s.rms_orientation_error_deg = std::sqrt(a.sum_rot2 / s.samples);
  s.rms_force_error_N = std::sqrt(a.sum_f2 / s.samples);
  s.settled_rms_force_error_N =
      a.settled_samples > 0 ? std::sqrt(a.sum_f2_settled / a.settled_samples) : 0;
}

}  // namespace

ExperimentResult run_experiment(const Experiment& e, const ExperimentOptions& options) {
  ExperimentResult out;
  out.simulation = simulate(e.plant, *e.controller, e.initial_state, e.scenario.simulation);
  const SimulationSummary& ss = out.simulation.summary;
  ExperimentSummary& sum = out.summary;
  sum.name = e.scenario.name;
  sum.simulation = ss;
  for (const ContactEvent& ev : ss.contact_events) {
    if (ev.onset && sum.contact_onset_time_s < 0) {
      sum.contact_onset_time_s = ev.t_s;
      sum.contact_onset_normal_speed_m_s = ev.normal_speed_m_s;
    }
    if (!ev.onset) ++sum.contact_releases;
  }
  const JointVector lower = e.model.lower_limits_rad(), upper = e.model.upper_limits_rad();
  const JointVector tau_limit = e.model.torque_limits_N_m();
  const double settled_from =
      (sum.contact_onset_time_s >= 0 ? sum.contact_onset_time_s : 0) + options.settle_window_s;
  Accumulator free_acc, contact_acc;
  out.rows.reserve(out.simulation.trace.size());
  for (const TraceSample& s : out.simulation.trace) {
    ExperimentRow r;
    r.t_s = s.t_s;
    r.in_contact = s.in_contact;
    r.q_rad = s.q_rad;
    r.qd_rad_s = s.qd_rad_s;
    r.tau_N_m = s.tau_N_m;
    r.measured_force_N = s.measured_force_N;
    r.contact_force_N = s.contact_force_N;
    r.penetration_m = s.penetration_m;
    r.force_integral_N_s = s.controller_state.empty() ? 0.0 : s.controller_state[0];
    const ReferenceSample ref = e.reference->sample(s.t_s);
    // The law's mode and F^d(t) (the clock's or the touch's, ramped); the reference's clock
    // where the law cannot be evaluated.
    r.mode = ref.mode;
    r.desired_force_N =
        ref.mode == ControlMode::contact ? e.scenario.controller.gains.F_desired_N : 0.0;
    const Pose X = forward_kinematics(e.truth.kinematics, s.q_rad);
    r.p_m = X.translation();
    r.pd_m = ref.desired.p_0E_m;
    r.e_base_m = r.pd_m - r.p_m;
    r.e_base_rot_rad = rotation_vector(ref.desired.R_0E * X.linear().transpose());
    r.e_compliance_m = ref.R_c0 * r.e_base_m;
    const Eigen::Vector3d f_on_env_0 =
        -s.measured_force_N * contact_geometry(e.plant, s.q_rad, s.qd_rad_s).pen.outward_normal_0;
    r.force_compliance_N = ref.R_c0 * f_on_env_0;
    r.moment_compliance_N_m.setZero();
    const Matrix6 J = geometric_jacobian(e.truth.kinematics, s.q_rad);
    r.normal_velocity_m_s = ref.R_c0.row(2).dot(J.topRows<3>() * s.qd_rad_s);
    r.e_orientation_rad.setZero();
    try {
      const HybridEvaluation ev = e.controller->evaluate(input_of(e, s));
      const TaskCoordinates& c = ev.coordinates;
      if (c.space == ControlSpace::planar) {
        r.e_orientation_rad[0] = c.e_X[2];
      } else {
        r.e_orientation_rad = c.e_X.tail<3>();
      }
      r.sigma_min = ev.sigma_min;
      r.mode = ev.mode;
      r.desired_force_N = ev.force_desired_N;
      if (ev.mode == ControlMode::free_motion) {  // the guarded move is part of the free path
        r.pd_m = ev.desired.p_0E_m;
        r.e_base_m = r.pd_m - r.p_m;
        r.e_compliance_m = ref.R_c0 * r.e_base_m;
      }
      if (e.controller->is_passive()) {
        const Matrix6 A = joint_space_inertia(e.truth, s.q_rad);
        const Eigen::MatrixXd A_ff = A(e.plant.free_joints, e.plant.free_joints);
        r.lyapunov_V_J = 0.5 * ev.r_rad_s.dot(A_ff * ev.r_rad_s);
      }
    } catch (const std::exception&) {
      r.sigma_min = 0;  // the law is not defined here (singular S J_c or Euler angles)
    }
    const bool settled = r.mode == ControlMode::contact && s.t_s >= settled_from;
    accumulate(r.mode == ControlMode::free_motion ? free_acc : contact_acc, r, lower, upper,
               tau_limit, settled);
    out.rows.push_back(r);
  }
  finish(free_acc);
  finish(contact_acc);
  free_acc.s.settled_from_s = 0;
  contact_acc.s.settled_from_s = settled_from;
  sum.free_motion = free_acc.s;
  sum.contact = contact_acc.s;
  for (const PhaseSummary* p : {&sum.free_motion, &sum.contact}) {
    if (!p->present) continue;
    sum.joint_limits_respected = sum.joint_limits_respected && p->min_joint_limit_margin_rad >= 0;
    sum.torque_limits_respected =
        sum.torque_limits_respected && p->peak_torque_ratio.maxCoeff() <= 1.0;
  }
  return out;
}

const std::array<std::string_view, kTraceColumnCount>& trace_column_names() {
  static const std::array<std::string_view, kTraceColumnCount> names = {"t_s",
                                                                        "mode",
                                                                        "in_contact",
                                                                        "q1_rad",
                                                                        "q2_rad",
                                                                        "q3_rad",
                                                                        "q4_rad",
                                                                        "q5_rad",
                                                                        "q6_rad",
                                                                        "qd1_rad_s",
                                                                        "qd2_rad_s",
                                                                        "qd3_rad_s",
                                                                        "qd4_rad_s",
                                                                        "qd5_rad_s",
                                                                        "qd6_rad_s",
                                                                        "tau1_N_m",
                                                                        "tau2_N_m",
                                                                        "tau3_N_m",
                                                                        "tau4_N_m",
                                                                        "tau5_N_m",
                                                                        "tau6_N_m",
                                                                        "x_m",
                                                                        "y_m",
                                                                        "z_m",
                                                                        "xd_m",
                                                                        "yd_m",
                                                                        "zd_m",
                                                                        "e0_x_m",
                                                                        "e0_y_m",
                                                                        "e0_z_m",
                                                                        "e0_rx_deg",
                                                                        "e0_ry_deg",
                                                                        "e0_rz_deg",
                                                                        "ec_x_m",
                                                                        "ec_y_m",
                                                                        "ec_z_m",
                                                                        "eo_1_deg",
                                                                        "eo_2_deg",
                                                                        "eo_3_deg",
                                                                        "F_measured_N",
                                                                        "F_contact_N",
                                                                        "F_desired_N",
                                                                        "fc_x_N",
                                                                        "fc_y_N",
                                                                        "fc_z_N",
                                                                        "mc_x_N_m",
                                                                        "mc_y_N_m",
                                                                        "mc_z_N_m",
                                                                        "normal_velocity_m_s",
                                                                        "penetration_m",
                                                                        "sigma_min",
                                                                        "force_integral_N_s",
                                                                        "lyapunov_V_J"};
  return names;
}

std::array<double, kTraceColumnCount> trace_column_values(const ExperimentRow& r) {
  std::array<double, kTraceColumnCount> v{};
  std::size_t k = 0;
  auto put = [&v, &k](double x) { v[k++] = x; };
  auto vec = [&put](const auto& x, double scale = 1.0) {
    for (Eigen::Index i = 0; i < x.size(); ++i) put(x[i] * scale);
  };
  put(r.t_s);
  put(r.mode == ControlMode::contact ? 1.0 : 0.0);
  put(r.in_contact ? 1.0 : 0.0);
  vec(r.q_rad);
  vec(r.qd_rad_s);
  vec(r.tau_N_m);
  vec(r.p_m);
  vec(r.pd_m);
  vec(r.e_base_m);
  vec(r.e_base_rot_rad, kRadToDeg);
  vec(r.e_compliance_m);
  vec(r.e_orientation_rad, kRadToDeg);
  for (double x : {r.measured_force_N, r.contact_force_N, r.desired_force_N}) put(x);
  vec(r.force_compliance_N);
  vec(r.moment_compliance_N_m);
  for (double x :
       {r.normal_velocity_m_s, r.penetration_m, r.sigma_min, r.force_integral_N_s, r.lyapunov_V_J})
    put(x);
  return v;
}

std::string trace_csv(const std::vector<ExperimentRow>& rows) {
  std::string s;
  for (std::string_view name : trace_column_names()) {
    if (!s.empty()) s += ',';
    s += name;
  }
  s += '\n';
  for (const ExperimentRow& r : rows) {
    const auto values = trace_column_values(r);
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (k) s += ',';
      s += significant(without_negative_zero(values[k]), 9);
    }
    s += '\n';
  }
  return s;
}

namespace {

using ojson = nlohmann::ordered_json;

std::vector<double> to_vec(const auto& v) {
  std::vector<double> out;
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

ojson phase_json(const PhaseSummary& p, bool contact) {
  ojson j;
  j["present"] = p.present;
  if (!p.present) return j;
  j["start_s"] = p.start_s;
  j["end_s"] = p.end_s;
  j["samples"] = p.samples;
  j["max_position_error_m"] = p.max_position_error_m;
  j["rms_position_error_m"] = p.rms_position_error_m;
  j["max_orientation_error_deg"] = p.max_orientation_error_deg;
  j["rms_orientation_error_deg"] = p.rms_orientation_error_deg;
  j["max_abs_compliance_error_m"] = to_vec(p.max_abs_compliance_error_m);
  j["max_abs_orientation_error_deg"] = to_vec(p.max_abs_orientation_error_deg);
  if (contact) {
    j["max_force_error_N"] = p.max_force_error_N;
    j["rms_force_error_N"] = p.rms_force_error_N;
    j["max_force_N"] = p.max_force_N;
    ojson st;
    st["from_s"] = p.settled_from_s;
    st["max_abs_compliance_error_m"] = to_vec(p.settled_max_abs_compliance_error_m);
    st["max_abs_orientation_error_deg"] = to_vec(p.settled_max_abs_orientation_error_deg);
    st["max_force_error_N"] = p.settled_max_force_error_N;
    st["rms_force_error_N"] = p.settled_rms_force_error_N;
    j["settled"] = st;
  }
  j["peak_abs_torque_N_m"] = to_vec(p.peak_abs_torque_N_m);
  j["peak_torque_ratio"] = to_vec(p.peak_torque_ratio);
  j["min_joint_limit_margin_rad"] = p.min_joint_limit_margin_rad;
  j["min_joint_limit_margin_joint"] = p.min_joint_limit_margin_joint;
  j["min_sigma_min"] = p.min_sigma_min;
  return j;
}

}  // namespace

std::string summary_json(const Experiment& e, const ExperimentResult& r) {
  const ExperimentSummary& s = r.summary;
  ojson j;
  j["format"] = "puma560-sim-summary/1";
  j["scenario"] = s.name;
  j["controller"] = e.scenario.controller.type;
  ojson sim;
  sim["status"] = to_string(s.simulation.status);
  sim["end_time_s"] = s.simulation.end_time_s;
  if (s.simulation.status != SimulationStatus::completed) {
    sim["quantity"] = s.simulation.quantity;
    sim["value"] = s.simulation.value;
    sim["message"] = s.simulation.message;
  }
  sim["accepted_steps"] = s.simulation.accepted_steps;
  sim["rejected_steps"] = s.simulation.rejected_steps;
  sim["max_contact_force_N"] = s.simulation.max_contact_force_N;
  sim["max_penetration_m"] = s.simulation.max_penetration_m;
  j["simulation"] = sim;
  ojson c;
  c["onset_time_s"] = s.contact_onset_time_s;
  c["onset_normal_speed_m_s"] = s.contact_onset_normal_speed_m_s;
  c["releases"] = s.contact_releases;
  c["events"] = ojson::array();
  for (const ContactEvent& ev : s.simulation.contact_events) {
    ojson x;
    x["t_s"] = ev.t_s;
    x["kind"] = ev.onset ? "onset" : "release";
    x["normal_speed_m_s"] = ev.normal_speed_m_s;
    c["events"].push_back(x);
  }
  j["contact"] = c;
  ojson ph;
  ph["free_motion"] = phase_json(s.free_motion, false);
  ph["contact"] = phase_json(s.contact, true);
  j["phases"] = ph;
  j["joint_limits_respected"] = s.joint_limits_respected;
  j["torque_limits_respected"] = s.torque_limits_respected;
  j["torque_limits_N_m"] = to_vec(e.model.torque_limits_N_m());
  ojson reach;
  reach["min_sigma_min"] = e.reachability.min_sigma_min();
  reach["min_limit_margin_rad"] = e.reachability.min_limit_margin_rad;
  reach["min_euler_sin_beta"] = e.reachability.min_euler_sin_beta;
  reach["meets_criteria"] = meets(e.reachability);
  j["desired_trajectory"] = reach;
  return j.dump(2) + "\n";
}

}  // namespace puma
