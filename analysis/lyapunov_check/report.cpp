#include "report.hpp"

#include <array>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "json_arrays.hpp"
#include "markdown_table.hpp"
#include "puma560/output/number_format.hpp"

namespace puma::lyapunov {

namespace {

using json = nlohmann::ordered_json;
using analysis::json_array;

json quantity_json(const CertifiedQuantity& q) {
  return json{{"name", q.name},
              {"unit", q.unit},
              {"definition", q.definition},
              {"certified_lower", q.certified_lower},
              {"certified_upper", q.certified_upper},
              {"best_sampled", q.best_sampled},
              {"best_q_rad", json_array(q.best_q_rad)},
              {"boxes_evaluated", q.boxes_evaluated},
              {"boxes_open", q.boxes_open},
              {"gap_reached", q.gap_reached},
              {"relative_gap", q.relative_gap},
              {"bounding_box_width_rad", q.smallest_box_width_rad}};
}

json phase_json(const PhaseCheck& p) {
  return json{{"present", p.present},
              {"samples", p.samples},
              {"max_r_rad_s", p.max_r},
              {"max_r_after_0_5_s_rad_s", p.max_r_settled},
              {"max_V_J", p.max_V},
              {"max_w_N_m", p.max_w},
              {"max_w_model_N_m", p.max_w_model},
              {"max_w_model_box_N_m", p.max_w_model_box},
              {"max_force_loop_and_environment_N_m", p.max_w_force_env},
              {"ultimate_bound_actual_rad_s", p.ultimate_bound_actual},
              {"ultimate_bound_box_rad_s", p.ultimate_bound_box},
              {"max_abs_dissipation_W", p.max_abs_dissipation},
              {"max_abs_force_loop_power_W", p.max_abs_force_power},
              {"max_abs_environment_power_W", p.max_abs_env_power},
              {"max_abs_model_error_power_W", p.max_abs_model_power}};
}

json run_json(const RunCheck& r) {
  json v = json::array();
  for (const Violation& x : r.violations)
    v.push_back(json{{"check", x.check},
                     {"t_s", x.t_s},
                     {"phase", x.phase},
                     {"q_rad", json_array(x.q_rad)},
                     {"qd_rad_s", json_array(x.qd_rad_s)},
                     {"measured", x.measured},
                     {"predicted", x.predicted},
                     {"tolerance", x.tolerance}});
  return json{{"name", r.name},
              {"simulation_status", r.status},
              {"end_time_s", r.end_time_s},
              {"model_error_fraction", r.model_error_fraction},
              {"K_D_min", r.k_D_min},
              {"lambda_min_A_ff_along_run", r.lambda_min_A},
              {"lambda_max_A_ff_along_run", r.lambda_max_A},
              {"vdot", json{{"checked", r.vdot_checked},
                            {"excluded_discontinuity", r.vdot_excluded},
                            {"violations", r.vdot_violations},
                            {"worst_relative_mismatch", r.vdot_worst_relative},
                            {"worst_t_s", r.vdot_worst_t_s}}},
              {"envelope", json{{"checked", r.envelope_checked},
                                {"violations", r.envelope_violations},
                                {"worst_ratio", r.envelope_worst_ratio},
                                {"restarts_at_reference_kinks", r.kink_restarts},
                                {"max_rA_jump_at_kink", r.max_rA_jump_at_kink}}},
              {"closed_loop_identity", json{{"samples", r.identity_samples},
                                            {"violations", r.identity_violations},
                                            {"worst_relative", r.identity_worst_relative}}},
              {"max_V_increase_free_exact_model_J", r.max_V_increase_free_exact},
              {"free", phase_json(r.free)},
              {"contact", phase_json(r.contact)},
              {"violations_total", r.violations_total},
              {"violations_listed", v}};
}

// The four certified constants of the proof, in the order of every output, each with its label
// in the Markdown table, its key under "sampled" in the JSON and its extreme sampled value.
struct CertifiedRow {
  const CertifiedQuantity& quantity;
  const char* label;
  const char* sampled_key;
  double sampled;
};

std::array<CertifiedRow, 4> certified_rows(const CertificationResult& b) {
  return {{{b.lambda_min, "λ_min(A)", "lambda_min_A", b.sampled_lambda_min},
           {b.lambda_max, "λ_max(A)", "lambda_max_A", b.sampled_lambda_max},
           {b.coriolis, "k_C = max √(Σ_k ‖Γ_k‖₂²)", "k_C", b.sampled_k_C},
           {b.gravity, "k_g = max ‖g‖₂", "k_g", b.sampled_k_g}}};
}

long total_violations(const Result& r) {
  long n = r.skew.violations + r.bounds.samples_outside;
  for (const RunCheck& x : r.runs) n += x.violations_total;
  return n;
}

}  // namespace

std::string result_json(const Result& r) {
  const Settings& s = r.settings;
  json j;
  j["format"] = "puma560-lyapunov-check/1";
  j["settings"] = json{{"samples", s.samples},
                       {"bound_samples", s.bound_samples},
                       {"seed", s.seed},
                       {"max_rate_rad_s", s.max_rate_rad_s},
                       {"end_time_s", s.end_time_s},
                       {"identity_samples", s.identity_samples},
                       {"certify_divisions", s.certification.initial_divisions},
                       {"certify_max_boxes", s.certification.max_boxes},
                       {"certify_gap", s.certification.relative_gap}};
  const SkewCheckResult& k = r.skew;
  j["skew_symmetry"] =
      json{{"samples", k.samples},
           {"tolerance", k.tolerance},
           {"violations", k.violations},
           {"worst_relative", k.worst_relative},
           {"worst_q_rad", json_array(k.worst_q_rad)},
           {"worst_qd_rad_s", json_array(k.worst_qd_rad_s)},
           {"worst_symmetric_part_relative", k.worst_symmetric_part_relative},
           {"templated_vs_lib", json{{"A", k.templated_vs_lib_A},
                                     {"g", k.templated_vs_lib_g},
                                     {"christoffel", k.templated_vs_lib_christoffel},
                                     {"lib_A_dot", k.lib_adot_vs_templated}}},
           {"A_dependence_on_q1_q6", k.max_dependence_on_q1_q6}};
  json runs = json::array();
  for (const RunCheck& x : r.runs) runs.push_back(run_json(x));
  j["passive_runs"] = runs;
  const CertificationResult& b = r.bounds;
  json sub = json::array();
  for (int d : b.subdivided_joints) sub.push_back(d + 1);
  json quantities = json::array(), sampled = json::object();
  for (const CertifiedRow& row : certified_rows(b)) {
    quantities.push_back(quantity_json(row.quantity));
    sampled[row.sampled_key] = row.sampled;
  }
  sampled["max_C_norm_over_qd_norm"] = b.sampled_coriolis_ratio;
  j["certified_bounds"] = json{{"joint_lower_rad", json_array(b.lower_rad)},
                               {"joint_upper_rad", json_array(b.upper_rad)},
                               {"subdivided_joints", sub},
                               {"q6_fixed", b.q6_fixed},
                               {"q6_reason", b.q6_reason},
                               {"quantities", quantities},
                               {"samples", b.samples},
                               {"samples_outside", b.samples_outside},
                               {"sampled", sampled}};
  j["violations_total"] = total_violations(r);
  return j.dump(2) + "\n";
}

std::string bounds_table_markdown(const Result& r) {
  const CertificationResult& b = r.bounds;
  std::string s;
  analysis::MarkdownTable table({"quantity", "certified lower", "certified upper",
                                 "best sampled (lib/puma560/dynamics)", "boxes", "gap reached"});
  const auto digits9 = [](double x) { return significant(without_negative_zero(x), 9); };
  for (const CertifiedRow& row : certified_rows(b)) {
    const CertifiedQuantity& q = row.quantity;
    table.add_row({std::string(row.label) + " [" + q.unit + "]", digits9(q.certified_lower),
                   digits9(q.certified_upper), digits9(row.sampled),
                   std::to_string(q.boxes_evaluated),
                   std::string(q.gap_reached ? "yes" : "no") + " (" +
                       significant(without_negative_zero(100 * q.relative_gap), 3) + " %)"});
  }
  s += table.str();
  s += "\nSampled max ‖C(q, q̇)‖₂/‖q̇‖₂ over " + std::to_string(b.samples) +
       " random (q, q̇): " + significant(without_negative_zero(b.sampled_coriolis_ratio), 6) +
       " kg m² (≤ k_C). Sampled values outside the certified bounds: " +
       std::to_string(b.samples_outside) + ".\n";
  s += "Subdivided joints:";
  for (int d : b.subdivided_joints) s += " q" + std::to_string(d + 1);
  s += "; q1 does not enter (frame-1 formulation); " + b.q6_reason + ".\n";
  s += "Settings: initial grid " + std::to_string(b.settings.initial_divisions) +
       " per joint, at most " + std::to_string(b.settings.max_boxes) +
       " boxes per quantity, relative gap " +
       significant(without_negative_zero(b.settings.relative_gap), 6) + ", seed " +
       std::to_string(r.settings.seed) + ", " + std::to_string(b.samples) + " samples.\n";
  return s;
}

std::string result_markdown(const Result& r) {
  std::string s = "# lyapunov_check\n\n## Skew-symmetry of Ȧ − 2C\n\n";
  const SkewCheckResult& k = r.skew;
  s += "States: " + std::to_string(k.samples) + "; worst |xᵀ(Ȧ − 2C)x| / (‖x‖²‖Ȧ‖₂) = " +
       significant(without_negative_zero(k.worst_relative), 6) + " (tolerance " +
       significant(without_negative_zero(k.tolerance), 6) + ", violations " +
       std::to_string(k.violations) + "); worst ‖N + Nᵀ‖_F / (2‖Ȧ‖₂) = " +
       significant(without_negative_zero(k.worst_symmetric_part_relative), 6) +
       ". Ȧ from the templated dynamics (dA/dq by forward differentiation), C from "
       "lib/puma560/dynamics.\n\n";
  s += "Templated dynamics (double) against lib/puma560/dynamics, max relative difference: A " +
       significant(without_negative_zero(k.templated_vs_lib_A), 6) + ", g " +
       significant(without_negative_zero(k.templated_vs_lib_g), 6) + ", Christoffel symbols " +
       significant(without_negative_zero(k.templated_vs_lib_christoffel), 6) + ", lib Ȧ " +
       significant(without_negative_zero(k.lib_adot_vs_templated), 6) +
       "; A(q) change when q1, q6 are redrawn: " +
       significant(without_negative_zero(k.max_dependence_on_q1_q6), 6) + ".\n\n";
  s += "## Passive runs\n\n";
  const auto value = [](double x) { return significant(without_negative_zero(x), 6); };
  analysis::MarkdownTable runs({"run", "status", "ε", "V̇ checked / excluded / violations",
                                "worst V̇ mismatch (rel.)", "envelope violations",
                                "identity worst (rel.)", "max V̇ increase, free exact [J]"});
  for (const RunCheck& x : r.runs)
    runs.add_row({x.name, x.status, value(x.model_error_fraction),
                  std::to_string(x.vdot_checked) + " / " + std::to_string(x.vdot_excluded) + " / " +
                      std::to_string(x.vdot_violations),
                  value(x.vdot_worst_relative), std::to_string(x.envelope_violations),
                  value(x.identity_worst_relative), value(x.max_V_increase_free_exact)});
  s += runs.str();
  analysis::MarkdownTable phases({"run", "phase", "max ‖r‖ [rad/s]", "after 0.5 s", "max ‖w_model‖",
                                  "box bound", "‖Γ_F + w_env‖", "ultimate bound (actual w)",
                                  "ultimate bound (box)"});
  for (const RunCheck& x : r.runs)
    for (const auto& [name, p] :
         {std::pair<const char*, const PhaseCheck*>{"free", &x.free}, {"contact", &x.contact}}) {
      if (!p->present) continue;
      phases.add_row({x.name, name, value(p->max_r), value(p->max_r_settled), value(p->max_w_model),
                      value(p->max_w_model_box), value(p->max_w_force_env),
                      value(p->ultimate_bound_actual), value(p->ultimate_bound_box)});
    }
  s += "\n" + phases.str();
  s +=
      "\nUltimate bound: √(λ_max/λ_min of A_ff along the run) · sup‖w‖ / λ_min(K_D) per phase.\n\n";
  s += "### Violations\n\n";
  bool any = false;
  for (const RunCheck& x : r.runs)
    for (const Violation& v : x.violations) {
      any = true;
      s += "- " + x.name + " " + v.check + " t = " + fixed(without_negative_zero(v.t_s), 4) +
           " s (" + v.phase + "): measured " + significant(without_negative_zero(v.measured), 6) +
           ", predicted " + significant(without_negative_zero(v.predicted), 6) + ", tolerance " +
           significant(without_negative_zero(v.tolerance), 6) + "\n";
    }
  if (!any) s += "None.\n";
  s += "\n## Certified bounds over the joint-limit box\n\n" + bounds_table_markdown(r);
  return s;
}

std::string summary_text(const Result& r) {
  std::string s = "lyapunov_check\n";
  const SkewCheckResult& k = r.skew;
  s += "  skew-symmetry of A_dot - 2C: " + std::to_string(k.samples) + " states, worst relative " +
       scientific(without_negative_zero(k.worst_relative), 2) + ", violations " +
       std::to_string(k.violations) + "\n";
  s += "  templated dynamics vs lib: A " +
       scientific(without_negative_zero(k.templated_vs_lib_A), 1) + ", g " +
       scientific(without_negative_zero(k.templated_vs_lib_g), 1) + ", Gamma " +
       scientific(without_negative_zero(k.templated_vs_lib_christoffel), 1) + "\n";
  s += "  passive runs (V_dot checked/violations, envelope violations, identity worst, max |r| "
       "free/contact, ultimate bound free/contact):\n";
  for (const RunCheck& x : r.runs) {
    s += fmt::format("    {:<22} {:<9} {:>6}/{:<4} {:>4}  {:.1e}  {:.2e}/{:.2e}  {:.2e}/{:.2e}\n",
                     x.name, x.status, x.vdot_checked, x.vdot_violations, x.envelope_violations,
                     x.identity_worst_relative, x.free.max_r, x.contact.max_r,
                     x.free.ultimate_bound_actual, x.contact.ultimate_bound_actual);
  }
  const CertificationResult& b = r.bounds;
  s += "  certified over the joint-limit box (interval arithmetic):\n";
  for (const CertifiedRow& row : certified_rows(b)) {
    const CertifiedQuantity& q = row.quantity;
    s += fmt::format("    {:<13} [{:.9g}, {:.9g}] {}  sampled {:.9g}  ({} boxes, gap {:.2g} %)\n",
                     q.name, q.certified_lower, q.certified_upper, q.unit, row.sampled,
                     q.boxes_evaluated, 100 * q.relative_gap);
  }
  s += "    sampled values outside the certified bounds: " + std::to_string(b.samples_outside) +
       "\n";
  s += "  violations total: " + std::to_string(total_violations(r)) + "\n";
  return s;
}

std::string replace_generated_section(const std::string& doc, const std::string& table) {
  const std::string begin = "<!-- BEGIN GENERATED -->", end = "<!-- END GENERATED -->";
  const std::size_t a = doc.find(begin), b = doc.find(end);
  if (a == std::string::npos || b == std::string::npos || b < a)
    throw std::invalid_argument("the proofs file has no " + begin + " ... " + end + " section");
  return doc.substr(0, a + begin.size()) + "\n" + table + doc.substr(b);
}

}  // namespace puma::lyapunov
