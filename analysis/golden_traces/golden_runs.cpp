#include "golden_runs.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/experiment/experiment.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/kinematics/inverse_kinematics.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"
#include "puma560/scenario/scenario.hpp"

namespace puma::golden {

namespace fs = std::filesystem;

namespace {

// Joint state n of a fixed Weyl sequence inside the limits (platform independent).
JointVector weyl_state(const Model& model, int n, double offset) {
  static constexpr double kIrr[kDof] = {0.6180339887498949, 0.4142135623730951, 0.7320508075688772,
                                        0.2360679774997897, 0.6457513110645906, 0.3166247903554};
  JointVector q;
  for (int i = 0; i < kDof; ++i) {
    const double u = std::fmod(offset + n * kIrr[i], 1.0);
    q[i] = model.joints[i].lower_limit_rad +
           (0.05 + 0.9 * u) * (model.joints[i].upper_limit_rad - model.joints[i].lower_limit_rad);
  }
  return q;
}

GoldenSet trace_set(const std::string& name, const std::string& scenario_dir, double step_scale) {
  const std::string file = (fs::path(scenario_dir) / (name + ".json")).string();
  Scenario sc = load_scenario_file(file);
  sc.simulation.step_s *= step_scale;
  // A finer step for a convergence study is asked for on purpose: the step limit grows with it.
  sc.simulation.max_steps =
      static_cast<long>(std::ceil(static_cast<double>(sc.simulation.max_steps) / step_scale));
  const Experiment e = make_experiment(sc, scenario_dir);
  const ExperimentResult r = run_experiment(e);

  GoldenSet s;
  s.name = name;
  s.signals = {"t_s"};
  for (int i = 1; i <= kDof; ++i) s.signals.emplace_back("q" + std::to_string(i) + "_rad");
  for (int i = 1; i <= kDof; ++i) s.signals.emplace_back("qd" + std::to_string(i) + "_rad_s");
  for (int i = 1; i <= kDof; ++i) s.signals.emplace_back("tau" + std::to_string(i) + "_N_m");
  for (const char* c : {"x_m", "y_m", "z_m", "ec_x_m", "ec_y_m", "ec_z_m"})
    s.signals.emplace_back(c);
  for (const char* c : {"F_measured_N", "force_integral_N_s", "lyapunov_V_J"})
    s.signals.emplace_back(c);
  // Rows at multiples of the period (the trace is logged at multiples of log_interval_s).
  int next = 0;
  for (const ExperimentRow& row : r.rows) {
    const double t_golden = next * kTracePeriod_s;
    if (std::abs(row.t_s - t_golden) > 1e-9) continue;
    ++next;
    std::vector<double> v = {t_golden};
    for (int i = 0; i < kDof; ++i) v.push_back(row.q_rad[i]);
    for (int i = 0; i < kDof; ++i) v.push_back(row.qd_rad_s[i]);
    for (int i = 0; i < kDof; ++i) v.push_back(row.tau_N_m[i]);
    for (int i = 0; i < 3; ++i) v.push_back(row.p_m[i]);
    for (int i = 0; i < 3; ++i) v.push_back(row.e_compliance_m[i]);
    v.push_back(row.measured_force_N);
    v.push_back(row.force_integral_N_s);
    v.push_back(row.lyapunov_V_J);
    s.rows.push_back(std::move(v));
  }
  if (s.rows.empty()) throw std::runtime_error(name + ": the trace has no row at t = 0");
  s.status = to_string(r.summary.simulation.status);
  s.end_time_s = r.summary.simulation.end_time_s;
  const SimulationOptions& o = sc.simulation;
  s.provenance = {{"scenario", "scenarios/" + name + ".json"},
                  {"integrator", o.integrator == Integrator::rk4 ? "rk4" : "dopri5"},
                  {"step_s", std::to_string(o.step_s)},
                  {"period_s", std::to_string(kTracePeriod_s)}};
  return s;
}

// FK poses of fixed states and the eight IK solutions (joint limits off), ordered by branch.
GoldenSet ik_set() {
  const Model& model = default_model();
  const KinematicParameters p = kinematic_parameters(model, 0.1);
  GoldenSet s;
  s.name = "ik_reference";
  for (int i = 1; i <= kDof; ++i) s.signals.emplace_back("q" + std::to_string(i) + "_rad");
  for (const char* c :
       {"r11", "r12", "r13", "px_m", "r21", "r22", "r23", "py_m", "r31", "r32", "r33", "pz_m"})
    s.signals.emplace_back(c);
  for (int k = 0; k < 8; ++k)
    for (int i = 1; i <= kDof; ++i)
      s.signals.emplace_back("sol" + std::to_string(k) + "_q" + std::to_string(i) + "_rad");
  IkOptions opt;
  opt.apply_joint_limits = false;
  // Regular poses only (eight distinct solutions): states near a singular surface are
  // skipped, so the set does not depend on how a singular pose is represented.
  for (int n = 0; static_cast<int>(s.rows.size()) < kReferenceStates; ++n) {
    const JointVector q = weyl_state(model, n, 0.5);
    const Pose X = forward_kinematics(p, q);
    const IkResult ik = inverse_kinematics(p, X, opt);
    if (ik.count != 8 || ik.status != IkStatus::regular || std::abs(std::sin(q[4])) < 0.05)
      continue;
    std::array<IkSolution, 8> sols = ik.solutions;
    auto key = [](const IkSolution& a) {
      return static_cast<int>(a.branch.shoulder) * 4 + static_cast<int>(a.branch.elbow) * 2 +
             static_cast<int>(a.branch.wrist);
    };
    std::sort(sols.begin(), sols.end(),
              [&](const IkSolution& a, const IkSolution& b) { return key(a) < key(b); });
    std::vector<double> row(q.data(), q.data() + kDof);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) row.push_back(X.linear()(r, c));
      row.push_back(X.translation()[r]);
    }
    for (const IkSolution& sol : sols)
      for (int i = 0; i < kDof; ++i) row.push_back(sol.q_rad[i]);
    s.rows.push_back(std::move(row));
  }
  s.end_time_s = 0;
  s.provenance = {{"what", "FK (closed form, l6 = 0.1 m) and the eight IK solutions, limits off"}};
  return s;
}

// tau = RNE(q, qd, qdd) without friction (rotor inertia in), g(q), A(q) upper triangle, at
// fixed states: the quantities the KDL oracle can recompute (tests/golden/test_golden_traces).
GoldenSet dynamics_set() {
  const Model& model = default_model();
  DynamicModel dm = dynamic_model(model);
  dm.options.include_friction = false;
  GoldenSet s;
  s.name = "dynamics_reference";
  for (const char* v : {"q", "qd", "qdd", "tau", "g"})
    for (int i = 1; i <= kDof; ++i) s.signals.emplace_back(std::string(v) + std::to_string(i));
  for (int r = 1; r <= kDof; ++r)
    for (int c = r; c <= kDof; ++c)
      s.signals.emplace_back("A" + std::to_string(r) + std::to_string(c));
  for (int n = 0; n < kReferenceStates; ++n) {
    const JointVector q = weyl_state(model, n, 0.25);
    const JointVector qd = (weyl_state(model, n, 0.75) - q) * 0.5;
    const JointVector qdd = (weyl_state(model, n + 1000, 0.1) - q) * 2.0;
    const JointVector tau = inverse_dynamics(dm, q, qd, qdd);
    const JointVector g = gravity_torque(dm, q);
    const Matrix6 A = joint_space_inertia(dm, q);
    std::vector<double> row;
    for (const JointVector* v : {&q, &qd, &qdd, &tau, &g})
      for (int i = 0; i < kDof; ++i) row.push_back((*v)[i]);
    for (int r = 0; r < kDof; ++r)
      for (int c = r; c < kDof; ++c) row.push_back(A(r, c));
    s.rows.push_back(std::move(row));
  }
  s.end_time_s = 0;
  s.provenance = {
      {"what", "RNE without friction, gravity torque, A(q); rotor inertia Jm G^2 included"}};
  return s;
}

}  // namespace

std::vector<std::string> set_names(const std::string& scenario_dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(scenario_dir))
    if (entry.is_regular_file() && entry.path().extension() == ".json")
      names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  if (names.empty()) throw std::invalid_argument("no scenario files in " + scenario_dir);
  names.emplace_back("ik_reference");
  names.emplace_back("dynamics_reference");
  return names;
}

GoldenSet make_set(const std::string& name, const std::string& scenario_dir, double step_scale) {
  if (name == "ik_reference") return ik_set();
  if (name == "dynamics_reference") return dynamics_set();
  if (!fs::exists(fs::path(scenario_dir) / (name + ".json")))
    throw std::invalid_argument("unknown golden set '" + name + "' (no " + scenario_dir + "/" +
                                name + ".json)");
  return trace_set(name, scenario_dir, step_scale);
}

}  // namespace puma::golden
