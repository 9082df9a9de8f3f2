// puma dyn: the dynamic model (1.77)-(1.83) at one state (q, qd, qdd): A(q), g(q), the
// Christoffel-consistent C(q, qd), C qd, the friction torque, the factorised Coriolis and
// centrifugal matrices B(q) and Ccent(q) of (1.79), the RNE joint torques Gamma (with an
// optional tool wrench, + J^T F_e of (1.82)) and the mechanical energy.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "common_options.hpp"
#include "json_output.hpp"
#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/dynamics/forward_dynamics.hpp"
#include "puma560/dynamics/friction.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "text_output.hpp"

namespace puma::cli {

namespace {

// What `puma --help` and `puma dyn --help` say of the command besides its options.
constexpr CommandHelp kHelp{
    .summary = "dynamics at (q, qd, qdd): A, g, C, friction, B, Ccent, RNE torques, energy",
    .description = R"(The dynamic model of the PUMA 560, (1.77)-(1.83), at one state:
  Gamma = A(q) qdd + C(q, qd) qd + g(q) + tau_f(qd) [+ J_0E^T F_e]
with A the joint-space inertia (composite rigid bodies; the reflected motor
inertias Jm G^2 on its diagonal unless --no-motor-inertia), C the
Christoffel-consistent Coriolis matrix (A_dot - 2C skew-symmetric), g the
gravity torques (|g| of the model, along -z0), tau_f the link-side friction
(1.80) with a smooth sign (zero with --no-friction), and Gamma by recursive
Newton-Euler.)",
    .notes = {R"(JSON output (SI units): {"options": {"motor_inertia": bool, "friction": bool},
"tool_length_m", "q", "qd", "qdd" (converted to rad, rad/s, rad/s^2),
"wrench" (zeros without --wrench), "M": A(q) as 6 rows, "g": g(q),
"C": C(q, qd) as 6 rows, "Cqd": C(q, qd) qd computed by Newton-Euler (it
equals C times qd), "friction": tau_f(qd), "wrench_torque": J_0E^T F_e from the
Jacobian (zeros without --wrench), "tau": the RNE torques Gamma, "B": 6 rows of
15, the Coriolis matrix acting on [qd qd] = (qd1 qd2, qd1 qd3, ..., qd5 qd6),
"Ccent": 6 rows of 6, the centrifugal matrix acting on
[qd^2] = (qd1^2, ..., qd6^2), so that B [qd qd] + Ccent [qd^2] = C qd,
"energy": {"kinetic": 1/2 qd^T A qd, "potential": sum m g z_COM (zero at
z = 0), "total"} in J}. tau = M qdd + Cqd + g + friction + wrench_torque.)",
              kVectorSyntaxNote, kExitCodeNote},
};

struct DynSettings {
  std::vector<double> q, qd, qdd;  // as given: rad, rad/s, rad/s^2, or degrees with --deg
  bool deg = false;
  bool no_motor_inertia = false;
  bool no_friction = false;
  std::vector<double> wrench;  // fx fy fz (N) mx my mz (N m); empty without --wrench
  std::optional<double> tool_length_m;
  std::optional<std::string> model_file;
  bool json = false;
};

void declare_dyn_options(CommandOptions& o, DynSettings& s) {
  add_numbers_option(o, "--q", "Q",
                     "joint configuration: 6 angles q1..q6, radians (degrees\nwith --deg)", kDof,
                     s.q)
      ->required();
  add_numbers_option(o, "--qd", "QD", "joint velocities: 6 numbers, rad/s (deg/s with --deg)", kDof,
                     s.qd)
      ->required();
  add_numbers_option(o, "--qdd", "QDD",
                     "joint accelerations: 6 numbers, rad/s^2 (deg/s^2 with\n--deg)", kDof, s.qdd)
      ->required();
  o.flag("--deg",
         "Q is in degrees, QD in deg/s, QDD in deg/s^2; the output\n"
         "stays in SI units (radians)",
         s.deg);
  o.flag("--no-motor-inertia", "leave the reflected motor inertias Jm G^2 out of A and\nof tau",
         s.no_motor_inertia);
  o.flag("--no-friction", "leave the joint friction (1.80) out: friction = 0, and\ntau without it",
         s.no_friction);
  add_numbers_option(o, "--wrench", "F",
                     "wrench the tool exerts on the environment, at the origin\n"
                     "of frame E, in frame 0: fx fy fz (N) mx my mz (N m); tau\n"
                     "then includes J_0E^T F (1.82). Not affected by --deg",
                     6, s.wrench);
  add_tool_option(o, s.tool_length_m);
  add_model_option(o, s.model_file);
  add_json_option(o, s.json);
}

// The dynamic model of --model with --tool and the two switches. (The model loader has
// already checked masses >= 0 and positive semi-definite inertias, naming the key.)
DynamicModel dynamic_model_from_settings(const Model& model, const DynSettings& s) {
  DynamicModel dm = dynamic_model(model);
  dm.kinematics = kinematics_with_tool(model, s.tool_length_m);
  dm.options.include_rotor_inertia = !s.no_motor_inertia;
  dm.options.include_friction = !s.no_friction;
  return dm;
}

const char* on_off(bool b) { return b ? "on" : "off"; }

int run_dyn(const DynSettings& s) {
  const JointVector q = joint_vector(s.q, s.deg);
  const JointVector qd = joint_vector(s.qd, s.deg);
  const JointVector qdd = joint_vector(s.qdd, s.deg);
  const bool has_wrench = !s.wrench.empty();
  const ToolWrench F_e = has_wrench ? ToolWrench(s.wrench.data()) : ToolWrench::Zero();
  const Model model = model_from_file(s.model_file);
  const DynamicModel dm = dynamic_model_from_settings(model, s);

  const Matrix6 A = joint_space_inertia(dm, q);
  const JointVector g = gravity_torque(dm, q);
  const Matrix6 C = coriolis_matrix(dm, q, qd);
  // C qd by the Newton-Euler recursion, not as the product with C: the two algorithms are
  // independent, so the output itself shows that they agree.
  const JointVector Cqd = coriolis_centrifugal_torque(dm, q, qd);
  const JointVector tau_f = friction_torque(dm, qd);
  const JointVector tau =
      has_wrench ? inverse_dynamics(dm, q, qd, qdd, F_e) : inverse_dynamics(dm, q, qd, qdd);
  // J_0E^T F_e of (1.82) from the kinematics library, for the breakdown of tau.
  const JointVector tau_e =
      geometric_jacobian(dm.kinematics, q, JacobianPoint::tool, JacobianFrame::base).transpose() *
      F_e;
  const FactorisedCoriolis bc = factorised_coriolis(dm, q);
  const MechanicalEnergy e = mechanical_energy(dm, q, qd);
  // Finite inputs can overflow (q_dot = 1e200 squares to inf): an error, never NaN printed.
  require_finite_result(A, "M(q)");
  require_finite_result(g, "g(q)");
  require_finite_result(C, "C(q, q_dot)");
  require_finite_result(Cqd, "C q_dot");
  require_finite_result(tau_f, "friction torque");
  require_finite_result(tau_e, "J^T F_e");
  require_finite_result(tau, "tau");
  require_finite_result(bc.B, "B(q)");
  require_finite_result(bc.C_centrifugal, "C_cent(q)");
  require_finite_result(Eigen::Vector3d(e.kinetic_J, e.potential_J, e.total_J()), "energy");

  if (s.json) {
    Json out;
    Json options;
    options["motor_inertia"] = dm.options.include_rotor_inertia;
    options["friction"] = dm.options.include_friction;
    out["options"] = options;
    out["tool_length_m"] = dm.kinematics.tool_length_m;
    out["q"] = json_array(q);
    out["qd"] = json_array(qd);
    out["qdd"] = json_array(qdd);
    out["wrench"] = json_array(F_e);
    out["M"] = json_rows(A);
    out["g"] = json_array(g);
    out["C"] = json_rows(C);
    out["Cqd"] = json_array(Cqd);
    out["friction"] = json_array(tau_f);
    out["wrench_torque"] = json_array(tau_e);
    out["tau"] = json_array(tau);
    out["B"] = json_rows(bc.B);
    out["Ccent"] = json_rows(bc.C_centrifugal);
    Json energy;
    energy["kinetic"] = e.kinetic_J;
    energy["potential"] = e.potential_J;
    energy["total"] = e.total_J();
    out["energy"] = energy;
    std::cout << dump_json(out);
    return 0;
  }
  std::cout << "dynamics (1.77)-(1.83): motor inertia " << on_off(dm.options.include_rotor_inertia)
            << ", friction " << on_off(dm.options.include_friction)
            << ", l6 = " << format_double(dm.kinematics.tool_length_m) << " m\n"
            << "q (rad):              " << number_row(q) << "\n"
            << "qd (rad/s):           " << number_row(qd) << "\n"
            << "qdd (rad/s^2):        " << number_row(qdd) << "\n";
  if (has_wrench)
    std::cout << "wrench F_e (N, N m):  " << number_row(F_e) << "   (fx fy fz mx my mz, frame 0)\n";
  std::cout << "tau (N m), RNE:       " << number_row(tau) << "\n"
            << "  = A qdd             " << number_row(A * qdd) << "\n"
            << "  + C qd              " << number_row(Cqd) << "\n"
            << "  + g                 " << number_row(g) << "\n"
            << "  + friction          " << number_row(tau_f) << "\n";
  if (has_wrench) std::cout << "  + J_0E^T F_e        " << number_row(tau_e) << "\n";
  std::cout << "A(q) (kg m^2):\n";
  for (int r = 0; r < kDof; ++r) std::cout << "  " << number_row(A.row(r).transpose()) << "\n";
  std::cout << "C(q, qd) (kg m^2/s):\n";
  for (int r = 0; r < kDof; ++r) std::cout << "  " << number_row(C.row(r).transpose()) << "\n";
  std::cout << "energy (J):           kinetic " << number(e.kinetic_J) << "  potential "
            << number(e.potential_J) << "  total " << number(e.total_J()) << "\n"
            << "(B 6x15 and Ccent 6x6 of (1.79): use --json)\n";
  return 0;
}

}  // namespace

Command dyn_command() { return make_command("dyn", kHelp, declare_dyn_options, run_dyn); }

}  // namespace puma::cli
