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

struct VerifyCommandSettings {
  VerifySettings verification;
  std::optional<std::string> model_file;
  bool json = false;
  std::optional<std::string> out;
};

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

std::string verify_notes() {
  return "Checks (each with a pass/fail threshold):\n"
         "  model_data             DH table equals SPEC Table 1.1 (1e-12); qz, qr, qstretch\n"
         "                         inside the joint limits\n"
         "  fk_closed_vs_dh        closed form (1.11)-(1.13) vs DH product (1.10) at N random\n"
         "                         states inside the limits: max |dT| <= 1e-9\n"
         "  ik_round_trip          IK of FK(q) at N random states: q among the solutions\n"
         "                         (mod 2 pi, 1e-6 rad) for every pose IK calls regular,\n"
         "                         every residual <= 1e-9; counts poses by number of\n"
         "                         solutions and by status\n"
         "  jacobian_vs_fd         J vs central finite differences of FK, point tool/wrist,\n"
         "                         frame base/tool: max |J - J_fd| <= 1e-6\n"
         "  det_closed_vs_numeric  jacobian_determinant vs det(geometric_jacobian):\n"
         "                         max relative deviation <= 1e-9 where |det J| >= 1e-4 of\n"
         "                         its bound a2 r (a2 + r), max abs deviation <= 1e-12\n"
         "  hand_values_qz         wrist centre at qz = (0.4115, 0.1501, 0.4331) within 1e-12\n"
         "Sample i uses l6 = the model's tool length for even i and that + 0.1 m for odd i,\n"
         "so the tool terms are exercised.\n"
         "Dynamics checks, at the first min(N, 2000) states with qd uniform in [-3, 3] rad/s\n"
         "and qdd in [-10, 10] rad/s^2 (relative deviations are divided by the sum of the\n"
         "magnitudes of the terms):\n"
         "  dyn_inertia_spd          A(q) symmetric positive definite with and without the\n"
         "                           motor inertias: min eigenvalue >= 1e-6 kg m^2\n"
         "  dyn_rne_decomposition    RNE = A qdd + C qd + g + friction, every combination of\n"
         "                           the switches: relative deviation <= 1e-10\n"
         "  dyn_inertia_derivative   A_dot by central differences along qd (h = 1e-6 s) vs\n"
         "                           C + C^T and inertia_time_derivative: <= 1e-6 kg m^2/s\n"
         "  dyn_skew_symmetry        |x^T (A_dot - 2C) x| / |x|^2 <= 1e-10 for random x and\n"
         "                           x = qd (and <= 1e-6 with the finite-difference A_dot)\n"
         "  dyn_factorised_coriolis  B [qd qd] + Ccent [qd^2] = C qd = RNE(q, qd, 0) without\n"
         "                           gravity: relative deviation <= 1e-10\n"
         "  dyn_regressor            Y(q, qd, qdd) chi = RNE, friction off: <= 1e-10\n"
         "  dyn_forward_inverse      FD(q, qd, RNE(q, qd, qdd)) = qdd, with a tool wrench on\n"
         "                           odd samples: relative deviation <= 1e-9\n"
         "  dyn_energy_conservation  free motion under gravity (no friction, no torque), RK4\n"
         "                           1e-4 s for 0.5 s from a fixed state: max |E(t) - E(0)|\n"
         "                           / max T(t) <= 1e-8\n"
         "The same seed gives the same states and the same output (no timestamps).\n\n"
         "Exit status: 0 when every check passes, 1 when any check fails, 2 on bad usage or\n"
         "bad input (including an invalid --model file or an --out that cannot be written).";
}

}  // namespace

Command verify_command() {
  return {
      .name = "verify",
      .summary = "kinematics and dynamics verification summary",
      .description =
          "Verifies the kinematics of the PUMA 560 model: the model data, FK closed form vs\n"
          "DH product, IK round trips, the Jacobian vs finite differences, det J closed form "
          "vs\n"
          "the determinant of J, and the hand values at qz; and its dynamics: A(q) positive\n"
          "definite, RNE against A qdd + C qd + g + friction, A_dot against finite differences\n"
          "and C + C^T, skew-symmetry of A_dot - 2C, the factorised form B/Ccent, the\n"
          "regressor, forward against inverse dynamics, and energy conservation in free\n"
          "motion. Prints a one-screen summary.",
      .notes = verify_notes(),
      .declare = [](CommandOptions& o) -> CommandBody {
        auto s = std::make_shared<VerifyCommandSettings>();
        add_integer_option(o, "--samples", "N",
                           "number of random joint states (and IK poses), 1..10000000;\ndefault "
                           "10000",
                           1, 10'000'000, s->verification.samples);
        add_integer_option(o, "--seed", "S",
                           "seed of the random states (unsigned 64-bit integer); default 1", 0,
                           UINT64_MAX, s->verification.seed);
        add_model_option(o, s->model_file);
        o.flag("--json",
               "print the machine-readable summary (the content of summary.json)\ninstead of "
               "the table",
               s->json);
        add_out_option(o,
                       "also write DIR/summary.json (every number, 17 significant digits)\n"
                       "and DIR/report.md (generated from it); DIR is created",
                       s->out);
        return [s] { return run_verify(*s); };
      }};
}

}  // namespace puma::cli
