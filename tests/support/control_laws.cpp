#include "support/control_laws.hpp"

#include <algorithm>
#include <random>
#include <stdexcept>

#include "puma560/control/active_stiffness_controller.hpp"
#include "puma560/control/adaptive_computed_torque_controller.hpp"
#include "puma560/control/adaptive_slotine_li_controller.hpp"
#include "puma560/control/computed_torque_controller.hpp"
#include "puma560/control/decentralised_pid.hpp"
#include "puma560/control/external_hybrid_controller.hpp"
#include "puma560/control/hybrid_controller.hpp"
#include "puma560/control/impedance_controller.hpp"
#include "puma560/control/raibert_craig_controller.hpp"
#include "puma560/control/task_joint_reference.hpp"
#include "puma560/experiment/experiment.hpp"
#include "puma560/scenario/scenario.hpp"
#include "puma560/sim/plant.hpp"

#ifndef PUMA_SOURCE_DIR
#error "control_laws.cpp needs PUMA_SOURCE_DIR (the scenario files are read from it)"
#endif

namespace puma::testing {

const char* to_string(ProbePhase p) noexcept {
  switch (p) {
    case ProbePhase::free_motion: return "free";
    case ProbePhase::transition: return "transition";
    case ProbePhase::contact: return "contact";
  }
  return "?";
}

namespace {

Scenario scenario(const std::string& relative_path) {
  return load_scenario_file(std::string(PUMA_SOURCE_DIR) + "/scenarios/" + relative_path + ".json");
}

// What the laws of one task share.
struct Task {
  bool spatial = false;
  std::vector<int> free_joints;
  std::shared_ptr<const TaskReference> reference;
  std::shared_ptr<const JointReference> joint_reference;
  DynamicModel estimate;
  double T1_s = 0, end_s = 0;
};

Task make_task(const Experiment& e) {
  Task t;
  t.spatial = e.reference->space() == ControlSpace::spatial;
  t.free_joints = t.spatial ? kAllJoints : kPlanarFreeJoints;
  t.reference = e.reference;
  t.estimate = e.estimate;
  t.T1_s = e.reference->planned_contact_time_s();
  t.end_s = e.scenario.simulation.end_time_s;
  t.joint_reference = std::make_shared<TaskJointReference>(
      e.estimate.kinematics, t.free_joints, e.reference, e.initial_state.q_rad, t.end_s);
  return t;
}

Eigen::VectorXd constant(Eigen::Index n, double v) { return Eigen::VectorXd::Constant(n, v); }

// The chapter-2 structures and the adaptive laws on the task.
void add_chapter2_laws(const Task& t, const std::string& suffix, std::vector<ControlLaw>& out) {
  const auto n = static_cast<Eigen::Index>(t.free_joints.size());
  const Eigen::Index m = t.spatial ? 6 : 3, mp = t.spatial ? 3 : 2;
  const DnlGains dnl{TaskVector::Constant(m, 400.0), TaskVector::Constant(m, 40.0)};
  const ForceLoopGains force{};
  const Eigen::Matrix3d R_c0 = t.reference->sample(t.T1_s).R_c0;
  auto add = [&](const std::string& name, std::shared_ptr<const Controller> c) {
    out.push_back({name + suffix, t.spatial, std::move(c)});
  };
  add("external_hybrid",
      std::make_shared<ExternalHybridController>(t.estimate, t.free_joints, t.reference, dnl,
                                                 ExternalForceLoopGains{}));
  add("active_stiffness",
      std::make_shared<ActiveStiffnessController>(
          t.estimate, t.free_joints, t.spatial ? ControlSpace::spatial : ControlSpace::planar, R_c0,
          t.joint_reference, constant(m, 2000.0), constant(n, 20.0)));
  const JointPdGains pd{constant(n, 500.0), constant(n, 30.0)};
  add("raibert_craig_jinv",
      std::make_shared<RaibertCraigController>(t.estimate, t.free_joints, t.reference, pd, force,
                                               SelectionInverse::jacobian_inverse));
  add("raibert_craig_pinv",
      std::make_shared<RaibertCraigController>(t.estimate, t.free_joints, t.reference, pd, force,
                                               SelectionInverse::pseudo_inverse));
  add("impedance", std::make_shared<ImpedanceController>(t.estimate, t.free_joints, t.reference,
                                                         constant(m, 2000.0), constant(m, 100.0)));
  add("impedance_admittance",
      std::make_shared<AdmittanceImpedanceController>(
          t.estimate, t.free_joints, t.reference,
          ImpedanceParameters{constant(mp, 2.0), constant(mp, 200.0), constant(mp, 2000.0)}, dnl));
  const JointPidGains pid{constant(n, 400.0), constant(n, 40.0), constant(n, 100.0)};
  add("computed_torque_desired",
      std::make_shared<ComputedTorqueController>(t.estimate, t.free_joints, t.joint_reference, pid,
                                                 ModelPoint::desired_state));
  add("computed_torque_actual",
      std::make_shared<ComputedTorqueController>(t.estimate, t.free_joints, t.joint_reference, pid,
                                                 ModelPoint::actual_state));
  add("decentralised_pid",
      std::make_shared<DecentralisedPidController>(t.free_joints, t.joint_reference, pid));
  AdaptiveComputedTorqueGains act;
  act.Kp = constant(n, 400.0);
  act.Kv = constant(n, 40.0);
  act.Psi = constant(n, 5.0);
  add("adaptive_computed_torque", std::make_shared<AdaptiveComputedTorqueController>(
                                      t.estimate, t.free_joints, t.joint_reference, act));
  SlotineLiAdaptiveGains sl{constant(n, 10.0), Eigen::MatrixXd(constant(n, 20.0).asDiagonal())};
  add("adaptive_slotine_li", std::make_shared<SlotineLiAdaptiveController>(
                                 t.estimate, t.free_joints, t.joint_reference, sl));
}

// The task of each space, from the DNL case-1 scenario (built once).
const Task& task_of(bool spatial) {
  static const Task planar = make_task(make_experiment(scenario("planar_dnl_case1")));
  static const Task sphere = make_task(make_experiment(scenario("sphere_dnl_case1")));
  return spatial ? sphere : planar;
}

std::vector<ControlLaw> build_laws() {
  std::vector<ControlLaw> laws;
  // Hybrid laws: one per code path, from the scenario files.
  auto hybrid = [&](const std::string& name, const Scenario& s) {
    const Experiment e = make_experiment(s);
    laws.push_back({name, e.reference->space() == ControlSpace::spatial, e.controller});
  };
  hybrid("hybrid_dnl/planar", scenario("planar_dnl_case1"));
  hybrid("hybrid_passive/planar", scenario("planar_passive_case1"));
  hybrid("hybrid_passive_thesis_damping/planar",
         scenario("variants/planar_passive_case1_thesis_damping"));
  hybrid("hybrid_dnl_clock/planar", scenario("variants/planar_dnl_case1_clock_entry"));
  Scenario clock_ramp = scenario("variants/planar_dnl_case1_clock_entry");
  clock_ramp.controller.contact_entry.force_ramp_s = 0.2;  // the blend on the clock's switch
  hybrid("hybrid_dnl_clock_ramp/planar", clock_ramp);
  hybrid("hybrid_dnl/sphere", scenario("sphere_dnl_case1"));
  hybrid("hybrid_dnl_inertia_weighted/sphere",
         scenario("variants/sphere_dnl_case1_inertia_weighted"));
  hybrid("hybrid_passive/sphere", scenario("sphere_passive_case1"));
  hybrid("hybrid_passive_thesis_damping/sphere",
         scenario("variants/sphere_passive_case1_thesis_damping"));
  hybrid("hybrid_passive_clock/sphere", scenario("variants/sphere_passive_case1_clock_entry"));
  add_chapter2_laws(task_of(false), "/planar", laws);
  add_chapter2_laws(task_of(true), "/sphere", laws);
  return laws;
}

}  // namespace

const std::vector<ControlLaw>& control_laws() {
  static const std::vector<ControlLaw> laws = build_laws();
  return laws;
}

std::vector<ControlProbe> control_probes(const ControlLaw& law, int count, unsigned seed) {
  const Task& t = task_of(law.spatial);
  std::mt19937_64 rng(seed);
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  const auto* hybrid = dynamic_cast<const HybridController*>(law.controller.get());
  const bool sensed =
      hybrid != nullptr && hybrid->options().contact_entry.rule == ContactEntry::sensed_touch;
  std::vector<ControlProbe> probes(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    ControlProbe& p = probes[static_cast<std::size_t>(k)];
    p.phase = static_cast<ProbePhase>(k % 3);
    double t_s = 0;
    switch (p.phase) {
      case ProbePhase::free_motion: t_s = U(0.2, 0.9) * t.T1_s; break;
      case ProbePhase::transition: t_s = t.T1_s + U(0.01, 0.15); break;  // the ramp is 0.2 s
      case ProbePhase::contact: t_s = U(t.T1_s + 0.5, t.end_s - 0.1); break;
    }
    const JointReferenceSample d = t.joint_reference->sample(t_s);
    p.in.t_s = t_s;
    p.in.q_rad = d.q_rad;
    p.in.qd_rad_s = d.qd_rad_s;
    for (int j : t.free_joints) {
      p.in.q_rad[j] += U(-5e-3, 5e-3);
      p.in.qd_rad_s[j] += U(-0.05, 0.05);
    }
    const bool touching = p.phase != ProbePhase::free_motion;
    const Eigen::Vector3d z_c = t.reference->sample(t_s).R_c0.row(2).transpose();
    p.in.in_contact = touching;
    p.in.outward_normal_0 = -z_c;
    if (touching) {
      p.in.measured_force_N = p.phase == ProbePhase::transition ? U(0.5, 5.0) : 10 + U(-2.0, 2.0);
      p.in.measured_wrench_0E.head<3>() = p.in.measured_force_N * z_c;
      p.in.penetration_m = p.in.measured_force_N / 1e4;
    }
    p.controller_state = law.controller->initial_state();
    if (!p.controller_state.empty() && touching && hybrid != nullptr)
      p.controller_state[0] = U(-0.05, 0.05);                      // int (F^d - F) dt
    if (sensed && touching) p.controller_state[1] = t_s - t.T1_s;  // the time since the touch
  }
  return probes;
}

}  // namespace puma::testing
