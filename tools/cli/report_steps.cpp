#include "report_steps.hpp"

#include <algorithm>

namespace puma::cli {

namespace {

using Args = std::vector<std::string>;

// The Monte Carlo robustness study (it reads the worst_case step's bounds, so runs after it).
ReportStep monte_carlo_step(const ReportSettings& s) {
  // A small N per experiment and x (2: 40 runs of 10 s, about a minute of the two cores at
  // today's 1.4-3.4 s a run; --quick: 2 draws of one shortened run) keeps the main job near
  // its budget; the page prints the standalone command of the full study (N = 1000).
  const bool q = s.quick;
  const std::string threads = std::to_string(s.threads);
  const std::string scenarios = s.source_dir + "/scenarios";
  const std::string worst_case_json = s.out_dir + "/worst_case/worst_case.json";
  return {
      .name = "monte_carlo",
      .title = q ? "Monte Carlo robustness study (quick: N = 2, one shortened run)"
                 : "Monte Carlo robustness study (N = 2 per experiment and model error here)",
      .kind = StepKind::check,
      .program = "monte_carlo",
      .args = q ? Args{"--samples", "2", "--experiments", "planar_dnl_case1", "--end-time", "5",
                       "--scenarios", scenarios, "--worst-case", worst_case_json, "--threads",
                       threads, "--quiet"}
                : Args{"--samples", "2", "--scenarios", scenarios, "--worst-case", worst_case_json,
                       "--threads", threads, "--quiet"},
      .json = "monte_carlo.json",
      .markdown = {"monte_carlo.md"},
      .figures = q ? std::vector<std::string>{"histograms/planar_dnl_case1_x100.svg"}
                   : std::vector<std::string>{"histograms/planar_dnl_case2_x100.svg",
                                              "histograms/sphere_dnl_case2_x100.svg",
                                              "histograms/planar_dnl_case1_x100.svg"},
      .headlines = {{.label = "runs", .pointer = "/runs"},
                    {.label = "diverged or failed", .pointer = "/runs_diverged_or_failed"},
                    {.label = "residual checks within worst_case's local maxima",
                     .pointer = "/residual_checks_within"},
                    {.label = "above worst_case's KKT-verified local maximum",
                     .pointer = "/cross_check/violations"},
                    {.label = "the full study (standalone)", .pointer = "/full_study_command"}}};
}

}  // namespace

void check_only_this_reports_inputs(std::vector<ReportStep>& steps) {
  bool worst_case_before = false;
  for (ReportStep& step : steps) {
    if (step.name == "worst_case") worst_case_before = true;
    if (step.name != "monte_carlo" || worst_case_before) continue;
    auto it = std::find(step.args.begin(), step.args.end(), "--worst-case");
    if (it == step.args.end() || it + 1 == step.args.end()) continue;
    *it = "--no-worst-case";
    step.args.erase(it + 1);
  }
}

namespace {

// What the steps' arguments share: the quick mode, the thread count and the source tree's
// scenario and golden-trace folders.
struct StepArguments {
  bool quick;
  std::string threads, scenarios, golden_dir;
};

StepArguments step_arguments(const ReportSettings& s) {
  return {.quick = s.quick,
          .threads = std::to_string(s.threads),
          .scenarios = s.source_dir + "/scenarios",
          .golden_dir = s.source_dir + "/tests/golden/traces"};
}

// The model's checks, the kinematic studies, the thesis' claims and their figures.
void add_model_and_thesis_steps(const ReportSettings& s, std::vector<ReportStep>& steps) {
  const auto [q, threads, scenarios, golden_dir] = step_arguments(s);

  steps.push_back({.name = "verify",
                   .title = "Kinematics and dynamics verification",
                   .kind = StepKind::check,
                   .runner = StepRunner::builtin_verify,
                   .args = {q ? "200" : "10000"},
                   .json = "summary.json",
                   .markdown = {"report.md"},
                   .headlines = {{.label = "checks passed", .pointer = "/passed"},
                                 {.label = "checks failed", .pointer = "/failed"}}});
  steps.push_back({.name = "check_dh",
                   .title = "DH table and model data against the published values (puma check-dh)",
                   .kind = StepKind::check,
                   .runner = StepRunner::builtin_check_dh,
                   .json = "check_dh.json",
                   .markdown = {"check_dh.md"},
                   .headlines = {{.label = "all groups pass", .pointer = "/pass"}}});
  steps.push_back(
      {.name = "ik_verify",
       .title = "Inverse kinematics verification",
       .program = "ik_verify",
       .args =
           q ? Args{"--samples", "2000", "--numeric-samples", "10", "--threads", threads, "--quiet"}
             : Args{"--threads", threads, "--quiet"},
       .json = "ik_verify.json",
       .headlines = {{.label = "poses", .pointer = "/analytic/poses"},
                     {.label = "solutions", .pointer = "/analytic/solutions"},
                     {.label = "poses with 8 solutions", .pointer = "/analytic/solution_counts/8"},
                     {.label = "wrong solutions away from singularities",
                      .pointer = "/analytic/wrong_solutions/generic"},
                     {.label = "worst residual away from singularities",
                      .pointer = "/analytic/worst_residual/generic_pose",
                      .unit = "m"}}});
  steps.push_back(
      {.name = "singularity_map",
       .title = "Singularity map and aspects",
       .program = "singularity_map",
       .args = q ? Args{"--samples", "2000", "--grid", "200", "--threads", threads}
                 : Args{"--threads", threads},
       .json = "singularity_map.json",
       .figures = {"aspect_map.svg", "cartesian_section.svg"},
       .headlines = {
           {.label = "det J comparisons", .pointer = "/determinant/comparisons"},
           {.label = "worst det J mismatch / Hadamard bound",
            .pointer = "/determinant/worst_mismatch_over_hadamard_bound"},
           {.label = "aspects (faces of the arrangement)", .pointer = "/arrangement/faces"}}});
  steps.push_back(
      {.name = "workspace",
       .title = "Workspace",
       .program = "workspace",
       .args = q ? Args{"--samples", "2000", "--levels", "1", "--dexterity-positions", "40",
                        "--orientations", "8", "--no-meshes", "--threads", threads}
                 : Args{"--threads", threads},
       .json = "workspace.json",
       .headlines = {{.label = "dexterous fraction (l6 = 0, exact test)",
                      .pointer = "/dexterity/exact_wrist_test/dexterous_fraction_l6_0"}}});
  // The claims table's two columns: the reference runs (scenarios/) and the stress variants
  // (scenarios/variants/, found by thesis_claims itself; --quick runs none).
  steps.push_back(
      {.name = "thesis_claims",
       .title = "The ten thesis experiments, their stress variants and the claims of Ch. 3",
       .program = "thesis_claims",
       .args = q ? Args{"--scenarios", s.out_dir + "/quick_scenarios", "--no-variants", "--threads",
                        threads}
                 : Args{"--scenarios", scenarios, "--threads", threads},
       .json = "claims.json",
       .markdown = {"claims.md"},
       .headlines = {
           {.label = "claims", .pointer = "/claim_count"},
           {.label = "holding in the reference runs", .pointer = "/reference_verdict_counts/holds"},
           {.label = "not holding in the reference runs",
            .pointer = "/reference_verdict_counts/does not hold"},
           {.label = "stress variants", .pointer = "/variant_count"},
           {.label = "variants demonstrating their finding",
            .pointer = "/variants_demonstrating_finding"},
           {.label = "finding demonstrated, per variant", .pointer = "/variant_findings"}}});
  steps.push_back({.name = "figures",
                   .title = "Figures of the experiments (Fig. 3.13.x-3.25.x)",
                   .runner = StepRunner::script,
                   .program = s.source_dir + "/tools/plot-experiment"});
}

// The robustness and stability studies, the chapter-2 comparison and the golden comparisons.
void add_study_steps(const ReportSettings& s, std::vector<ReportStep>& steps) {
  const auto [q, threads, scenarios, golden_dir] = step_arguments(s);
  steps.push_back({.name = "worst_case",
                   .title = "Worst-case model error (NLopt, Ipopt)",
                   .program = "worst_case",
                   .args = q ? Args{"--quick", "--threads", threads, "--quiet"}
                             : Args{"--threads", threads, "--quiet"},
                   .json = "worst_case.json",
                   .markdown = {"worst_case.md"},
                   .headlines = {{.label = "verdicts", .pointer = "/verdicts"}}});
  steps.push_back(monte_carlo_step(s));
  steps.push_back({.name = "lyapunov_check",
                   .title = "Lyapunov check of the passive law",
                   .program = "lyapunov_check",
                   .args = q ? Args{"--samples", "300", "--bound-samples", "200", "--end-time",
                                    "0.05", "--identity-samples", "5", "--certify-divisions", "2",
                                    "--certify-max-boxes", "20", "--threads", threads, "--quiet"}
                             : Args{"--threads", threads, "--quiet"},
                   .json = "lyapunov_check.json",
                   .markdown = {"lyapunov_check.md", "lyapunov_bounds_table.md"},
                   .headlines = {{.label = "worst relative skew-symmetry defect",
                                  .pointer = "/skew_symmetry/worst_relative"},
                                 {.label = "violations (all runs)", .pointer = "/violations_total"},
                                 {.label = "samples outside the certified bounds",
                                  .pointer = "/certified_bounds/samples_outside"}}});
  steps.push_back(
      {.name = "gain_margins",
       .title = "Gain margins of the force and position loops",
       .program = "gain_margins",
       .args = q ? Args{"--quick", "--no-sim", "--threads", threads} : Args{"--threads", threads},
       .json = "gain_margins.json",
       .markdown = {"gain_margins.md"},
       .headlines = {{.label = "DNL position loop ZOH limit (closed form)",
                      .pointer = "/dnl_position_loop_zoh_limit_closed_form_s",
                      .unit = "s"}}});
  steps.push_back({.name = "normal_mobility",
                   .title = "Normal mobility of the 3-D DNL force loop (Euclidean (S J_c)^+)",
                   .program = "normal_mobility",
                   .args = q ? Args{"--samples", "2000", "--grid", "40", "--threads", threads}
                             : Args{"--threads", threads},
                   .json = "normal_mobility.json",
                   .markdown = {"normal_mobility.md"},
                   .figures = {"mobility_map.svg"},
                   .headlines = {{.label = "fraction of random in-limit poses with mu <= 0",
                                  .pointer = "/random_poses/mu_nonpositive/fraction"}}});
  steps.push_back(
      {.name = "equation_audit",
       .title = "Equation audit of chapters 1 and 3 and Annex D",
       .program = "equation_audit",
       .args = {"--samples", q ? "20" : "2000", "--threads", threads, "--quiet", "--errata",
                s.out_dir + "/equation_audit/errata.md"},
       .json = "equation_audit.json",
       .markdown = {"equation_audit.md", "errata.md"},
       .headlines = {{.label = "holds", .pointer = "/counts/holds"},
                     {.label = "holds up to notation", .pointer = "/counts/holds up to notation"},
                     {.label = "typographical errors", .pointer = "/counts/typographical error"},
                     {.label = "substantive errors", .pointer = "/counts/substantive error"},
                     {.label = "unresolved", .pointer = "/counts/unresolved"}}});
  steps.push_back({.name = "control_comparison",
                   .title = "The control structures of chapter 2 on the same tasks",
                   .program = "control_comparison",
                   .args = q ? Args{"--quick", "--tasks", "planar", "--scenarios", scenarios,
                                    "--threads", threads}
                             : Args{"--scenarios", scenarios, "--threads", threads},
                   .json = "control_comparison.json",
                   .markdown = {"control_comparison.md"}});
  steps.push_back(
      {.name = "golden",
       .title = "Golden comparisons",
       .kind = StepKind::check,
       .program = "golden_traces",
       .args = q ? Args{"compare", "--only", "dynamics_reference", "--golden", golden_dir,
                        "--scenarios", scenarios, "--threads", threads, "--quiet"}
                 : Args{"compare", "--golden", golden_dir, "--scenarios", scenarios, "--threads",
                        threads, "--quiet"},
       .json = "golden_traces.json",
       .markdown = {"golden_traces.md"},
       .headlines = {{.label = "every set within tolerance", .pointer = "/pass"}}});
}

}  // namespace

std::vector<ReportStep> report_steps(const ReportSettings& s) {
  std::vector<ReportStep> steps;
  add_model_and_thesis_steps(s, steps);
  add_study_steps(s, steps);
  return steps;
}

}  // namespace puma::cli
