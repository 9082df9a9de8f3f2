// puma verify: the kinematics and dynamics verification summary (see verification.hpp).
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "command.hpp"
#include "common_options.hpp"
#include "puma560/output/in_progress_marker.hpp"
#include "puma560/output/printable.hpp"
#include "verification.hpp"

namespace puma::cli {

namespace {

// What `puma --help` and `puma verify --help` say of the command besides its options.
constexpr CommandHelp kHelp{
    .summary = "kinematics and dynamics verification summary",
    .description =
        R"(Verifies the kinematics of the PUMA 560 model: the model data, FK closed form vs
DH product, IK round trips, the Jacobian vs finite differences, det J closed form vs
the determinant of J, and the hand values at qz; and its dynamics: A(q) positive
definite, RNE against A qdd + C qd + g + friction, A_dot against finite differences
and C + C^T, skew-symmetry of A_dot - 2C, the factorised form B/Ccent, the
regressor, forward against inverse dynamics, and energy conservation in free
motion. Prints a one-screen summary.)",
    .notes = {R"(Checks (each with a pass/fail threshold):
  model_data             DH table equals SPEC Table 1.1 (1e-12); qz, qr, qstretch
                         inside the joint limits
  fk_closed_vs_dh        closed form (1.11)-(1.13) vs DH product (1.10) at N random
                         states inside the limits: max |dT| <= 1e-9
  ik_round_trip          IK of FK(q) at N random states: q among the solutions
                         (mod 2 pi, 1e-6 rad) for every pose IK calls regular,
                         every residual <= 1e-9; counts poses by number of
                         solutions and by status
  jacobian_vs_fd         J vs central finite differences of FK, point tool/wrist,
                         frame base/tool: max |J - J_fd| <= 1e-6
  det_closed_vs_numeric  jacobian_determinant vs det(geometric_jacobian):
                         max relative deviation <= 1e-9 where |det J| >= 1e-4 of
                         its bound a2 r (a2 + r), max abs deviation <= 1e-12
  hand_values_qz         wrist centre at qz = (0.4115, 0.1501, 0.4331) within 1e-12
Sample i uses l6 = the model's tool length for even i and that + 0.1 m for odd i,
so the tool terms are exercised.
Dynamics checks, at the first min(N, 2000) states with qd uniform in [-3, 3] rad/s
and qdd in [-10, 10] rad/s^2 (relative deviations are divided by the sum of the
magnitudes of the terms):
  dyn_inertia_spd          A(q) symmetric positive definite with and without the
                           motor inertias: min eigenvalue >= 1e-6 kg m^2
  dyn_rne_decomposition    RNE = A qdd + C qd + g + friction, every combination of
                           the switches: relative deviation <= 1e-10
  dyn_inertia_derivative   A_dot by central differences along qd (h = 1e-6 s) vs
                           C + C^T and inertia_time_derivative: <= 1e-6 kg m^2/s
  dyn_skew_symmetry        |x^T (A_dot - 2C) x| / |x|^2 <= 1e-10 for random x and
                           x = qd (and <= 1e-6 with the finite-difference A_dot)
  dyn_factorised_coriolis  B [qd qd] + Ccent [qd^2] = C qd = RNE(q, qd, 0) without
                           gravity: relative deviation <= 1e-10
  dyn_regressor            Y(q, qd, qdd) chi = RNE, friction off: <= 1e-10
  dyn_forward_inverse      FD(q, qd, RNE(q, qd, qdd)) = qdd, with a tool wrench on
                           odd samples: relative deviation <= 1e-9
  dyn_energy_conservation  free motion under gravity (no friction, no torque), RK4
                           1e-4 s for 0.5 s from a fixed state: max |E(t) - E(0)|
                           / max T(t) <= 1e-8
The same seed gives the same states and the same output (no timestamps).

Exit status: 0 when every check passes, 1 when any check fails, 2 on bad usage or
bad input (including an invalid --model file or an --out that cannot be written).)"},
};

struct VerifyCommandSettings {
  VerifySettings verification;
  std::optional<std::string> model_file;
  bool json = false;
  std::optional<std::string> out;
};

void declare_verify_options(CommandOptions& o, VerifyCommandSettings& s) {
  add_integer_option(o, "--samples", "N",
                     "number of random joint states (and IK poses), 1..10000000;\ndefault 10000", 1,
                     10'000'000, s.verification.samples);
  add_integer_option(o, "--seed", "S",
                     "seed of the random states (unsigned 64-bit integer); default 1", 0,
                     UINT64_MAX, s.verification.seed);
  add_model_option(o, s.model_file);
  o.flag("--json",
         "print the machine-readable summary (the content of summary.json)\ninstead of the table",
         s.json);
  add_out_option(o,
                 "also write DIR/summary.json (every number, 17 significant digits)\n"
                 "and DIR/report.md (generated from it); DIR is created",
                 s.out);
}

int run_verify(const VerifyCommandSettings& given) {
  const VerifySettings& s = given.verification;
  const std::string out_dir = given.out.value_or("");
  const Model model = model_from_file(given.model_file);

  if (!out_dir.empty()) {
    create_out_directory(out_dir);
    begin_output_run(out_dir, "puma verify", {"summary.json", "report.md"});
  }
  const Json summary = run_verification(model, s);
  if (!out_dir.empty()) {
    write_verification_files(summary, out_dir);
    finish_output_run(out_dir);
  }
  if (given.json) {
    std::cout << dump_json(summary);
  } else {
    std::cout << summary_table(summary);
    if (!out_dir.empty())
      std::cout << "wrote " << printable(out_dir) << "/summary.json and " << printable(out_dir)
                << "/report.md\n";
  }
  return all_checks_pass(summary) ? 0 : 1;
}

}  // namespace

Command verify_command() {
  return make_command("verify", kHelp, declare_verify_options, run_verify);
}

}  // namespace puma::cli
