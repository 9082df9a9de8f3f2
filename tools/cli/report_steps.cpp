#include "report_steps.hpp"

namespace puma::cli {

std::vector<ReportStep> report_steps(const ReportSettings& s) {
  const bool q = s.quick;
  const std::string threads = std::to_string(s.threads);
  const std::string scenarios = s.source_dir + "/scenarios";
  const std::string golden_dir = s.source_dir + "/tests/golden/traces";
  std::vector<ReportStep> steps;

  steps.push_back({"verify",
                   "Kinematics and dynamics verification",
                   StepKind::check,
                   StepRunner::builtin_verify,
                   "",
                   {q ? "200" : "10000"},
                   "summary.json",
                   {"report.md"},
                   {},
                   {{"checks passed", "/passed", ""}, {"checks failed", "/failed", ""}}});
  steps.push_back({"check_dh",
                   "DH table and model data against the published values (puma check-dh)",
                   StepKind::check,
                   StepRunner::builtin_check_dh,
                   "",
                   {},
                   "check_dh.json",
                   {"check_dh.md"},
                   {},
                   {{"all groups pass", "/pass", ""}}});
  steps.push_back(
      {"ik_verify",
       "Inverse kinematics verification",
       StepKind::analysis,
       StepRunner::program,
       "ik_verify",
       q ? std::vector<std::string>{"--samples", "2000", "--numeric-samples", "10", "--threads",
                                    threads, "--quiet"}
         : std::vector<std::string>{"--threads", threads, "--quiet"},
       "ik_verify.json",
       {},
       {},
       {{"poses", "/analytic/poses", ""},
        {"solutions", "/analytic/solutions", ""},
        {"poses with 8 solutions", "/analytic/solution_counts/8", ""},
        {"wrong solutions away from singularities", "/analytic/wrong_solutions/generic", ""},
        {"worst residual away from singularities", "/analytic/worst_residual/generic_pose", "m"}}});
  steps.push_back(
      {"singularity_map",
       "Singularity map and aspects",
       StepKind::analysis,
       StepRunner::program,
       "singularity_map",
       q ? std::vector<std::string>{"--samples", "2000", "--grid", "200", "--threads", threads}
         : std::vector<std::string>{"--threads", threads},
       "singularity_map.json",
       {},
       {"aspect_map.svg", "cartesian_section.svg"},
       {{"det J comparisons", "/determinant/comparisons", ""},
        {"worst det J mismatch / Hadamard bound", "/determinant/worst_mismatch_over_hadamard_bound",
         ""},
        {"aspects (faces of the arrangement)", "/arrangement/faces", ""}}});
  steps.push_back({"workspace",
                   "Workspace",
                   StepKind::analysis,
                   StepRunner::program,
                   "workspace",
                   q ? std::vector<std::string>{"--samples", "2000", "--levels", "1",
                                                "--dexterity-positions", "40", "--orientations",
                                                "8", "--no-meshes", "--threads", threads}
                     : std::vector<std::string>{"--threads", threads},
                   "workspace.json",
                   {},
                   {},
                   {{"dexterous fraction (l6 = 0, exact test)",
                     "/dexterity/exact_wrist_test/dexterous_fraction_l6_0", ""}}});
  // The claims table's two columns: the reference runs (scenarios/) and the stress variants
  // (scenarios/variants/, found by thesis_claims itself; --quick runs none).
  steps.push_back(
      {"thesis_claims",
       "The ten thesis experiments, their stress variants and the claims of Ch. 3",
       StepKind::analysis,
       StepRunner::program,
       "thesis_claims",
       q ? std::vector<std::string>{"--scenarios", s.out_dir + "/quick_scenarios", "--no-variants",
                                    "--threads", threads}
         : std::vector<std::string>{"--scenarios", scenarios, "--threads", threads},
       "claims.json",
       {"claims.md"},
       {},
       {{"claims", "/claim_count", ""},
        {"holding in the reference runs", "/reference_verdict_counts/holds", ""},
        {"not holding in the reference runs", "/reference_verdict_counts/does not hold", ""},
        {"stress variants", "/variant_count", ""},
        {"variants demonstrating their finding", "/variants_demonstrating_finding", ""},
        {"finding demonstrated, per variant", "/variant_findings", ""}}});
  steps.push_back({"figures",
                   "Figures of the experiments (Fig. 3.13.x-3.25.x)",
                   StepKind::analysis,
                   StepRunner::script,
                   s.source_dir + "/tools/plot-experiment",
                   {},
                   "",
                   {},
                   {},
                   {}});
  steps.push_back({"worst_case",
                   "Worst-case model error (NLopt, Ipopt)",
                   StepKind::analysis,
                   StepRunner::program,
                   "worst_case",
                   q ? std::vector<std::string>{"--quick", "--threads", threads, "--quiet"}
                     : std::vector<std::string>{"--threads", threads, "--quiet"},
                   "worst_case.json",
                   {"worst_case.md"},
                   {},
                   {{"verdicts", "/verdicts", ""}}});
  steps.push_back(
      {"lyapunov_check",
       "Lyapunov check of the passive law",
       StepKind::analysis,
       StepRunner::program,
       "lyapunov_check",
       q ? std::vector<std::string>{"--samples", "300", "--bound-samples", "200", "--end-time",
                                    "0.05", "--identity-samples", "5", "--certify-divisions", "2",
                                    "--certify-max-boxes", "20", "--threads", threads, "--quiet"}
         : std::vector<std::string>{"--threads", threads, "--quiet"},
       "lyapunov_check.json",
       {"lyapunov_check.md", "lyapunov_bounds_table.md"},
       {},
       {{"worst relative skew-symmetry defect", "/skew_symmetry/worst_relative", ""},
        {"violations (all runs)", "/violations_total", ""},
        {"samples outside the certified bounds", "/certified_bounds/samples_outside", ""}}});
  steps.push_back({"gain_margins",
                   "Gain margins of the force and position loops",
                   StepKind::analysis,
                   StepRunner::program,
                   "gain_margins",
                   q ? std::vector<std::string>{"--quick", "--no-sim", "--threads", threads}
                     : std::vector<std::string>{"--threads", threads},
                   "gain_margins.json",
                   {"gain_margins.md"},
                   {},
                   {{"DNL position loop ZOH limit (closed form)",
                     "/dnl_position_loop_zoh_limit_closed_form_s", "s"}}});
  steps.push_back(
      {"normal_mobility",
       "Normal mobility of the 3-D DNL force loop (Euclidean (S J_c)^+)",
       StepKind::analysis,
       StepRunner::program,
       "normal_mobility",
       q ? std::vector<std::string>{"--samples", "2000", "--grid", "40", "--threads", threads}
         : std::vector<std::string>{"--threads", threads},
       "normal_mobility.json",
       {"normal_mobility.md"},
       {"mobility_map.svg"},
       {{"fraction of random in-limit poses with mu <= 0", "/random_poses/mu_nonpositive/fraction",
         ""}}});
  steps.push_back({"equation_audit",
                   "Equation audit of chapters 1 and 3 and Annex D",
                   StepKind::analysis,
                   StepRunner::program,
                   "equation_audit",
                   {"--samples", q ? "20" : "2000", "--threads", threads, "--quiet", "--errata",
                    s.out_dir + "/equation_audit/errata.md"},
                   "equation_audit.json",
                   {"equation_audit.md", "errata.md"},
                   {},
                   {{"holds", "/counts/holds", ""},
                    {"holds up to notation", "/counts/holds up to notation", ""},
                    {"typographical errors", "/counts/typographical error", ""},
                    {"substantive errors", "/counts/substantive error", ""},
                    {"unresolved", "/counts/unresolved", ""}}});
  steps.push_back({"control_comparison",
                   "The control structures of chapter 2 on the same tasks",
                   StepKind::analysis,
                   StepRunner::program,
                   "control_comparison",
                   q ? std::vector<std::string>{"--quick", "--tasks", "planar", "--scenarios",
                                                scenarios, "--threads", threads}
                     : std::vector<std::string>{"--scenarios", scenarios, "--threads", threads},
                   "control_comparison.json",
                   {"control_comparison.md"},
                   {},
                   {}});
  steps.push_back({"golden",
                   "Golden comparisons",
                   StepKind::check,
                   StepRunner::program,
                   "golden_traces",
                   q ? std::vector<std::string>{"compare", "--only", "dynamics_reference",
                                                "--golden", golden_dir, "--scenarios", scenarios,
                                                "--threads", threads, "--quiet"}
                     : std::vector<std::string>{"compare", "--golden", golden_dir, "--scenarios",
                                                scenarios, "--threads", threads, "--quiet"},
                   "golden_traces.json",
                   {"golden_traces.md"},
                   {},
                   {{"every set within tolerance", "/pass", ""}}});
  return steps;
}

}  // namespace puma::cli
