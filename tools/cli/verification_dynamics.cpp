// The dynamics checks of `puma verify`: each algorithm of lib/puma560/dynamics against another one
// or against finite differences, at seeded random states (q inside the joint limits, qd
// and qdd in a box), and a free-motion integration that must conserve energy.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/dynamics/forward_dynamics.hpp"
#include "puma560/dynamics/friction.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/dynamics/regressor.hpp"
#include "puma560/output/number_format.hpp"
#include "verification_support.hpp"

namespace puma::cli {

namespace {

// The states: at most this many (each costs far more than a kinematics sample).
constexpr std::uint64_t kMaxDynamicsStates = 2000;
constexpr double kVelocityBox_rad_s = 3.0;        // qd_j uniform in [-3, 3]
constexpr double kAccelerationBox_rad_s2 = 10.0;  // qdd_j uniform in [-10, 10]
constexpr double kTestVectorBox = 1.0;            // x_j uniform in [-1, 1] (skew-symmetry)
constexpr double kForceBox_N = 50.0;              // tool wrench of the odd samples
constexpr double kMomentBox_N_m = 5.0;
// The velocities, accelerations, test vectors and wrenches come from their own stream, so
// that the configurations stay the first ones of the kinematics checks.
constexpr std::uint64_t kDynamicsStreamSalt = 0x9E3779B97F4A7C15ull;

// Thresholds. The algebraic identities hold to rounding: the relative ones are measured
// against the sum of the magnitudes of their terms, so 1e-10 leaves five orders of
// magnitude above double rounding for any state.
constexpr double kMinEigenvalue_kg_m2 = 1e-6;  // A(q) SPD with a margin far above eps |A|
constexpr double kAsymmetryTolerance = 1e-12;  // max |A - A^T| / max |A|
constexpr double kIdentityTolerance = 1e-10;   // relative, algebraic identities
constexpr double kFdStep_s = 1e-6;             // A(q +- h qd): central differences in time
constexpr double kFdTolerance = 1e-6;          // max |A_dot_fd - (C + C^T)| (kg m^2/s)
constexpr double kSkewTolerance = 1e-10;       // |x^T (A_dot - 2C) x| / |x|^2 (kg m^2/s)
constexpr double kForwardTolerance = 1e-9;     // |FD(ID(qdd)) - qdd| / |qdd|
// Free motion: RK4 with this step for this long from a fixed state.
constexpr double kEnergyStep_s = 1e-4;
constexpr double kEnergyDuration_s = 0.5;
constexpr double kEnergyTolerance = 1e-8;  // max |E(t) - E(0)| / max T(t)
const JointVector kEnergyQ0 = (JointVector() << 0.2, -0.9, 1.0, 0.5, -0.7, 0.3).finished();
const JointVector kEnergyQd0 = (JointVector() << 0.8, -0.6, 0.9, 1.5, -1.2, 2.0).finished();

struct DynamicState {
  JointVector q, qd, qdd, x;
  ToolWrench F_e;  // zero for even samples
};

std::vector<DynamicState> dynamic_states(const Model& model, const VerifySettings& s) {
  const std::uint64_t n = std::min(s.samples, kMaxDynamicsStates);
  const std::vector<JointVector> qs = random_states(model, n, s.seed);
  Uniform u(s.seed ^ kDynamicsStreamSalt);
  std::vector<DynamicState> out(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    DynamicState& d = out[i];
    d.q = qs[i];
    for (int j = 0; j < kDof; ++j) d.qd[j] = u(-kVelocityBox_rad_s, kVelocityBox_rad_s);
    for (int j = 0; j < kDof; ++j) d.qdd[j] = u(-kAccelerationBox_rad_s2, kAccelerationBox_rad_s2);
    for (int j = 0; j < kDof; ++j) d.x[j] = u(-kTestVectorBox, kTestVectorBox);
    for (int j = 0; j < 6; ++j) {
      const double box = j < 3 ? kForceBox_N : kMomentBox_N_m;
      d.F_e[j] = u(-box, box);
    }
    if (i % 2 == 0) d.F_e.setZero();
  }
  return out;
}

// The model with each combination of the two switches; sample i uses variant i % 4.
struct ModelVariants {
  std::array<DynamicModel, 4> dm;
  explicit ModelVariants(const DynamicModel& base) {
    for (int k = 0; k < 4; ++k) {
      dm[k] = base;
      dm[k].options.include_rotor_inertia = k % 2 == 0;
      dm[k].options.include_friction = k < 2;
    }
  }
  const DynamicModel& operator[](std::size_t i) const { return dm[i % 4]; }
};

Json options_cycle() {
  return Json::array({"motor inertia on, friction on", "motor inertia off, friction on",
                      "motor inertia on, friction off", "motor inertia off, friction off"});
}

// The worst value of a metric over the states and where it occurred.
struct Worst {
  double value;
  std::size_t state = 0;
  bool at_least = false;  // worst = smallest
  explicit Worst(bool smallest = false)
      : value(smallest ? std::numeric_limits<double>::infinity() : 0.0), at_least(smallest) {}
  void update(double v, std::size_t i) {
    // NaN always becomes the worst value (and then fails the threshold).
    const bool worse = at_least ? !(v >= value) : !(v <= value);
    if (worse && !std::isnan(value)) {
      value = v;
      state = i;
    }
  }
};

Json state_json(const DynamicState& d, bool with_qdd = true, bool with_wrench = false) {
  Json j;
  j["q"] = json_array(d.q);
  j["qd"] = json_array(d.qd);
  if (with_qdd) j["qdd"] = json_array(d.qdd);
  if (with_wrench) j["wrench"] = json_array(d.F_e);
  return j;
}

double max_abs(const Eigen::Ref<const Eigen::MatrixXd>& M) { return M.cwiseAbs().maxCoeff(); }

Json check_inertia_spd(const DynamicModel& dm, const std::vector<DynamicState>& states) {
  DynamicModel without = dm;
  without.options.include_rotor_inertia = false;
  DynamicModel with = dm;
  with.options.include_rotor_inertia = true;
  Worst lambda_with(true), lambda_without(true), asym;
  double max_eigenvalue = 0, max_condition = 0;
  std::size_t not_cholesky = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    for (const DynamicModel* m : {&with, &without}) {
      const Matrix6 A = joint_space_inertia(*m, states[i].q);
      asym.update(max_abs(A - A.transpose()) / max_abs(A), i);
      const Eigen::SelfAdjointEigenSolver<Matrix6> eig(A, Eigen::EigenvaluesOnly);
      const double lo = eig.eigenvalues().minCoeff(), hi = eig.eigenvalues().maxCoeff();
      (m == &with ? lambda_with : lambda_without).update(lo, i);
      max_eigenvalue = std::max(max_eigenvalue, hi);
      max_condition = std::max(max_condition, hi / lo);
      if (Eigen::LLT<Matrix6>(A).info() != Eigen::Success) ++not_cholesky;
    }
  }
  const double value = std::min(lambda_with.value, lambda_without.value);
  Json d = {{"states", states.size()},
            {"min_eigenvalue_with_motor_inertia", lambda_with.value},
            {"worst_state_with_motor_inertia", json_array(states[lambda_with.state].q)},
            {"min_eigenvalue_without_motor_inertia", lambda_without.value},
            {"worst_state_without_motor_inertia", json_array(states[lambda_without.state].q)},
            {"max_eigenvalue", max_eigenvalue},
            {"max_condition_number", max_condition},
            {"max_relative_asymmetry", asym.value},
            {"asymmetry_threshold", kAsymmetryTolerance},
            {"cholesky_failures", not_cholesky}};
  const bool pass =
      value >= kMinEigenvalue_kg_m2 && asym.value <= kAsymmetryTolerance && not_cholesky == 0;
  return check("dyn_inertia_spd", "A(q) symmetric positive definite, with and without Jm G^2",
               "thesis (1.79); CRBA (Featherstone RBDA ch. 6)",
               "min eigenvalue of A(q) over the states (kg m^2)", value, kMinEigenvalue_kg_m2, pass,
               std::to_string(states.size()) + " states x motor inertia on/off; max cond " +
                   significant(max_condition, 4) + ", max asymmetry " + significant(asym.value, 4),
               d, Comparison::at_least);
}

Json check_rne_decomposition(const ModelVariants& V, const std::vector<DynamicState>& states) {
  Worst rel;
  double worst_abs = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const DynamicModel& dm = V[i];
    const DynamicState& s = states[i];
    const Matrix6 A = joint_space_inertia(dm, s.q);
    const Matrix6 C = coriolis_matrix(dm, s.q, s.qd);
    const JointVector g = gravity_torque(dm, s.q);
    const JointVector f = friction_torque(dm, s.qd);
    const JointVector tau = inverse_dynamics(dm, s.q, s.qd, s.qdd);
    const double dev = max_abs(tau - (A * s.qdd + C * s.qd + g + f));
    const double scale = max_abs(A.cwiseAbs() * s.qdd.cwiseAbs() + C.cwiseAbs() * s.qd.cwiseAbs() +
                                 g.cwiseAbs() + f.cwiseAbs());
    rel.update(dev / scale, i);
    worst_abs = std::max(worst_abs, dev);
  }
  Json d = {{"states", states.size()},
            {"options_of_sample_i", options_cycle()},
            {"options_cycle", "sample i uses options_of_sample_i[i % 4]"},
            {"max_relative_deviation", rel.value},
            {"max_abs_deviation_N_m", worst_abs},
            {"worst_state", state_json(states[rel.state])}};
  return check("dyn_rne_decomposition", "RNE(q, qd, qdd) = A qdd + C qd + g + friction",
               "thesis (1.79)-(1.83)",
               "max |RNE - (A qdd + C qd + g + tau_f)| / max (|A||qdd| + |C||qd| + |g| + |tau_f|)",
               rel.value, kIdentityTolerance, rel.value <= kIdentityTolerance,
               std::to_string(states.size()) + " states, each switch combination; max abs " +
                   significant(worst_abs, 4) + " N m",
               d);
}

Json check_inertia_derivative(const DynamicModel& dm, const std::vector<DynamicState>& states) {
  Worst fd_vs_c, fd_vs_lib, lib_vs_c;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const DynamicState& s = states[i];
    const Matrix6 A_dot_fd = (joint_space_inertia(dm, s.q + kFdStep_s * s.qd) -
                              joint_space_inertia(dm, s.q - kFdStep_s * s.qd)) /
                             (2 * kFdStep_s);
    const Matrix6 C = coriolis_matrix(dm, s.q, s.qd);
    const Matrix6 A_dot = inertia_time_derivative(dm, s.q, s.qd);
    fd_vs_c.update(max_abs(A_dot_fd - (C + C.transpose())), i);
    fd_vs_lib.update(max_abs(A_dot_fd - A_dot), i);
    lib_vs_c.update(max_abs(A_dot - (C + C.transpose())), i);
  }
  const double value = std::max(fd_vs_c.value, fd_vs_lib.value);
  Json d = {{"states", states.size()},
            {"step_s", kFdStep_s},
            {"max_abs_fd_minus_C_plus_Ct", fd_vs_c.value},
            {"max_abs_fd_minus_inertia_time_derivative", fd_vs_lib.value},
            {"max_abs_inertia_time_derivative_minus_C_plus_Ct", lib_vs_c.value},
            {"worst_state", state_json(states[fd_vs_c.state], false)}};
  const bool pass = value <= kFdTolerance && lib_vs_c.value <= kFdTolerance;
  return check("dyn_inertia_derivative",
               "A_dot by central differences along qd vs C + C^T and inertia_time_derivative",
               "proofs/coriolis_matrix.md; A_dot = C + C^T",
               "max |(A(q + h qd) - A(q - h qd)) / 2h - (C + C^T)| (kg m^2/s)", value, kFdTolerance,
               pass,
               std::to_string(states.size()) + " states, h = " + significant(kFdStep_s, 4) +
                   " s; inertia_time_derivative vs C + C^T " + significant(lib_vs_c.value, 4),
               d);
}

Json check_skew_symmetry(const DynamicModel& dm, const std::vector<DynamicState>& states) {
  Worst quad, quad_fd, full;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const DynamicState& s = states[i];
    const Matrix6 C = coriolis_matrix(dm, s.q, s.qd);
    const Matrix6 N = inertia_time_derivative(dm, s.q, s.qd) - 2 * C;
    const Matrix6 A_dot_fd = (joint_space_inertia(dm, s.q + kFdStep_s * s.qd) -
                              joint_space_inertia(dm, s.q - kFdStep_s * s.qd)) /
                             (2 * kFdStep_s);
    const Matrix6 N_fd = A_dot_fd - 2 * C;
    for (const JointVector& x : {s.x, s.qd}) {
      const double x2 = x.squaredNorm();
      quad.update(std::abs(x.dot(N * x)) / x2, i);
      quad_fd.update(std::abs(x.dot(N_fd * x)) / x2, i);
    }
    full.update(max_abs(N + N.transpose()), i);
  }
  Json d = {{"states", states.size()},
            {"vectors", "x uniform in [-1, 1]^6, and x = qd"},
            {"max_quadratic_form_inertia_time_derivative", quad.value},
            {"max_abs_N_plus_Nt", full.value},
            {"max_quadratic_form_finite_difference_A_dot", quad_fd.value},
            {"finite_difference_threshold", kFdTolerance},
            {"worst_state", state_json(states[quad.state], false)}};
  d["worst_state"]["x"] = json_array(states[quad.state].x);
  const bool pass =
      quad.value <= kSkewTolerance && full.value <= kSkewTolerance && quad_fd.value <= kFdTolerance;
  return check("dyn_skew_symmetry", "A_dot - 2C skew-symmetric: x^T (A_dot - 2C) x = 0",
               "SPEC.md passive law; proofs/coriolis_matrix.md",
               "max |x^T (A_dot - 2C) x| / |x|^2, A_dot = inertia_time_derivative (kg m^2/s)",
               quad.value, kSkewTolerance, pass,
               std::to_string(states.size()) + " states x 2 vectors; with A_dot by finite " +
                   "differences " + significant(quad_fd.value, 4) + " (limit " +
                   significant(kFdTolerance, 4) + ")",
               d);
}

Json check_factorised_coriolis(const DynamicModel& dm, const std::vector<DynamicState>& states) {
  Worst factorised, rne;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const DynamicState& s = states[i];
    const Matrix6 C = coriolis_matrix(dm, s.q, s.qd);
    const JointVector Cqd = C * s.qd;
    const FactorisedCoriolis fc = factorised_coriolis(dm, s.q);
    const JointVector bc =
        fc.B * velocity_products(s.qd) + fc.C_centrifugal * velocity_squares(s.qd);
    const double scale = max_abs(C.cwiseAbs() * s.qd.cwiseAbs());
    factorised.update(max_abs(bc - Cqd) / scale, i);
    rne.update(max_abs(coriolis_centrifugal_torque(dm, s.q, s.qd) - Cqd) / scale, i);
  }
  const double value = std::max(factorised.value, rne.value);
  Json d = {{"states", states.size()},
            {"max_relative_deviation_factorised", factorised.value},
            {"max_relative_deviation_newton_euler", rne.value},
            {"worst_state", state_json(states[factorised.state], false)}};
  return check("dyn_factorised_coriolis",
               "B(q)[qd qd] + Ccent(q)[qd^2] = C(q, qd) qd = RNE(q, qd, 0)", "thesis (1.79)",
               "max |B [qd qd] + Ccent [qd^2] - C qd| / max |C||qd| (and RNE without gravity)",
               value, kIdentityTolerance, value <= kIdentityTolerance,
               std::to_string(states.size()) + " states; Newton-Euler C qd vs C times qd " +
                   significant(rne.value, 4),
               d);
}

Json check_regressor(const DynamicModel& base, const std::vector<DynamicState>& states) {
  DynamicModel dm = base;  // Y chi is the inverse dynamics without friction, with Ia
  dm.options.include_friction = false;
  dm.options.include_rotor_inertia = true;
  const ParameterVector chi = parameter_vector(dm);
  Worst rel;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const DynamicState& s = states[i];
    const Regressor Y = regressor(dm, s.q, s.qd, s.qdd);
    const JointVector tau = inverse_dynamics(dm, s.q, s.qd, s.qdd);
    const double scale = max_abs(Y.cwiseAbs() * chi.cwiseAbs());
    rel.update(max_abs(Y * chi - tau) / scale, i);
  }
  Json d = {{"states", states.size()},
            {"parameters", kParameterCount},
            {"options", "friction off, motor inertia on (Ia is a parameter)"},
            {"max_relative_deviation", rel.value},
            {"worst_state", state_json(states[rel.state])}};
  return check(
      "dyn_regressor", "Regressor: Y(q, qd, qdd) chi = RNE (friction off)",
      "linearity in the inertial parameters (lib/puma560/dynamics/regressor.hpp)",
      "max |Y chi - RNE| / max |Y||chi|", rel.value, kIdentityTolerance,
      rel.value <= kIdentityTolerance,
      std::to_string(states.size()) + " states, " + std::to_string(kParameterCount) + " parameters",
      d);
}

Json check_forward_inverse(const ModelVariants& V, const std::vector<DynamicState>& states) {
  Worst rel;
  std::size_t singular = 0;  // states where A(q) is not positive definite: FD undefined
  for (std::size_t i = 0; i < states.size(); ++i) {
    const DynamicModel& dm = V[i];
    const DynamicState& s = states[i];
    const JointVector tau = inverse_dynamics(dm, s.q, s.qd, s.qdd, s.F_e);
    try {
      const JointVector qdd = forward_dynamics(dm, s.q, s.qd, tau, s.F_e);
      rel.update(max_abs(qdd - s.qdd) / max_abs(s.qdd), i);
    } catch (const std::domain_error&) {
      ++singular;
    }
  }
  Json d = {{"states", states.size()},
            {"states_where_A_is_not_positive_definite", singular},
            {"options_of_sample_i", options_cycle()},
            {"options_cycle", "sample i uses options_of_sample_i[i % 4]"}};
  d["tool_wrench"] =
      "zero for even i; odd i: forces uniform in [-50, 50] N, moments in [-5, 5] N m";
  d["max_relative_deviation"] = rel.value;
  d["worst_state"] = state_json(states[rel.state], true, true);
  return check(
      "dyn_forward_inverse", "Forward dynamics inverts inverse dynamics", "thesis (1.78), (1.82)",
      "max |FD(q, qd, RNE(q, qd, qdd)) - qdd| / max |qdd|", rel.value, kForwardTolerance,
      rel.value <= kForwardTolerance && singular == 0,
      std::to_string(states.size()) +
          " states, each switch combination, with and "
          "without a tool wrench" +
          (singular ? "; A(q) not positive definite at " + std::to_string(singular) + " states"
                    : std::string()),
      d);
}

struct Phase {
  JointVector q, qd;
};

Json check_energy_conservation(const DynamicModel& base) {
  DynamicModel dm = base;  // free motion: no friction, no torque
  dm.options.include_friction = false;
  const JointVector zero = JointVector::Zero();
  auto rate = [&](const Phase& x) { return Phase{x.qd, forward_dynamics(dm, x.q, x.qd, zero)}; };
  auto step = [](const Phase& x, const Phase& k, double h) {
    return Phase{x.q + h * k.q, x.qd + h * k.qd};
  };
  const auto steps = static_cast<int>(std::lround(kEnergyDuration_s / kEnergyStep_s));
  Phase x{kEnergyQ0, kEnergyQd0};
  const double h = kEnergyStep_s;
  const MechanicalEnergy e0 = mechanical_energy(dm, x.q, x.qd);
  double max_drift = 0, max_kinetic = e0.kinetic_J, min_kinetic = e0.kinetic_J;
  double time_of_max = 0;
  MechanicalEnergy e = e0;
  int done = 0;
  bool aborted = false;  // A(q) not positive definite: the motion is undefined
  for (int n = 1; n <= steps; ++n) {
    Phase k1, k2, k3, k4;
    try {
      k1 = rate(x);
      k2 = rate(step(x, k1, h / 2));
      k3 = rate(step(x, k2, h / 2));
      k4 = rate(step(x, k3, h));
    } catch (const std::domain_error&) {
      aborted = true;
      break;
    }
    done = n;
    x.q += h / 6 * (k1.q + 2 * k2.q + 2 * k3.q + k4.q);
    x.qd += h / 6 * (k1.qd + 2 * k2.qd + 2 * k3.qd + k4.qd);
    e = mechanical_energy(dm, x.q, x.qd);
    const double drift = std::abs(e.total_J() - e0.total_J());
    if (!(drift <= max_drift)) {
      max_drift = drift;
      time_of_max = n * h;
    }
    max_kinetic = std::max(max_kinetic, e.kinetic_J);
    min_kinetic = std::min(min_kinetic, e.kinetic_J);
  }
  // Relative to the largest kinetic energy of the run: the energy actually exchanged
  // between the two forms, independent of where the potential is zero.
  const double value = max_kinetic > 0 ? max_drift / max_kinetic : 0.0;
  Json d = {{"integrator", "classical Runge-Kutta 4"},
            {"step_s", h},
            {"duration_s", kEnergyDuration_s},
            {"steps", steps},
            {"steps_done", done},
            {"aborted", aborted},
            {"options", std::string("friction off, zero torque, motor inertia ") +
                            (dm.options.include_rotor_inertia ? "on" : "off")},
            {"q0_rad", json_array(kEnergyQ0)},
            {"qd0_rad_s", json_array(kEnergyQd0)},
            {"initial_energy_J", e0.total_J()},
            {"final_energy_J", e.total_J()},
            {"max_abs_energy_drift_J", max_drift},
            {"time_of_max_drift_s", time_of_max},
            {"min_kinetic_energy_J", min_kinetic},
            {"max_kinetic_energy_J", max_kinetic},
            {"final_q_rad", json_array(x.q)},
            {"final_qd_rad_s", json_array(x.qd)}};
  return check(
      "dyn_energy_conservation",
      "Energy conserved in free motion under gravity (RK4, 1e-4 s, 0.5 s)",
      "thesis (1.78); conservation of T + V without friction or torque",
      "max |E(t) - E(0)| / max T(t)", value, kEnergyTolerance,
      value <= kEnergyTolerance && !aborted,
      (aborted ? "ABORTED after " + std::to_string(done) + " steps (A(q) not positive definite); "
               : std::string()) +
          std::to_string(steps) + " steps from a fixed state; kinetic energy " +
          significant(min_kinetic, 4) + " to " + significant(max_kinetic, 4) + " J, max drift " +
          significant(max_drift, 4) + " J",
      d);
}

}  // namespace

Json dynamics_settings(const VerifySettings& s) {
  Json d = {{"states", std::min(s.samples, kMaxDynamicsStates)},
            {"configurations", "the first min(samples, 2000) random states"},
            {"velocity_box_rad_s", kVelocityBox_rad_s},
            {"acceleration_box_rad_s2", kAccelerationBox_rad_s2}};
  d["random_stream"] =
      "qd, qdd, test vectors x and tool wrenches from std::mt19937_64(seed ^ 0x9e3779b97f4a7c15)";
  return d;
}

std::vector<Json> dynamics_checks(const Model& model, const VerifySettings& s) {
  const DynamicModel dm = dynamic_model(model);
  const std::vector<DynamicState> states = dynamic_states(model, s);
  const ModelVariants variants(dm);
  return {check_inertia_spd(dm, states),           check_rne_decomposition(variants, states),
          check_inertia_derivative(dm, states),    check_skew_symmetry(dm, states),
          check_factorised_coriolis(dm, states),   check_regressor(dm, states),
          check_forward_inverse(variants, states), check_energy_conservation(dm)};
}

}  // namespace puma::cli
