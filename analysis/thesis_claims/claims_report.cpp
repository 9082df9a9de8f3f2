#include "claims_report.hpp"

#include <algorithm>
#include <map>

#include <nlohmann/json.hpp>

#include "markdown_table.hpp"
#include "output.hpp"
#include "puma560/output/number_format.hpp"

namespace puma::claims {

namespace {

using ojson = nlohmann::ordered_json;

std::vector<double> to_vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

ojson criteria_json(const Criteria& c) {
  ojson j;
  j["order_factor"] = c.order_factor;
  j["settle_window_s"] = c.settle_window_s;
  j["force_tolerance_fraction_of_F_desired"] = c.force_tolerance_fraction;
  j["recovery_limit_s"] = c.recovery_limit_s;
  j["event_window_s"] = c.event_window_s;
  j["onset_speed_fraction_of_peak_desired_speed"] = c.onset_speed_fraction;
  j["tangential_bound_m"] = c.tangential_bound_m;
  j["orientation_bound_deg"] = c.orientation_bound_deg;
  j["large_model_error_percent"] = c.large_model_error_percent;
  j["marginal_ratio"] = c.marginal_ratio;
  j["resolution_m"] = c.resolution_m;
  j["reading_of_order"] =
      "measured within [v/f, f v] holds (of the thesis' order); below v/f holds as an upper bound "
      "(better than the thesis); above f v does not hold";
  j["not_evaluable"] =
      "a measurement is not evaluable when the run diverged or failed before the end of the "
      "interval it covers "
      "(free-phase numbers of a run that diverged in contact are evaluated)";
  return j;
}

ojson experiment_json(const ExperimentFacts& f) {
  ojson j;
  j["name"] = f.name;
  j["file"] = f.file;
  j["task"] = f.task;
  j["controller"] = f.controller;
  j["model_error"] = {{"kind", f.model_error_kind}, {"percent", f.model_error_percent}};
  j["F_desired_N"] = f.F_desired_N;
  j["contact_mode_start_s"] = f.contact_mode_start_s;
  ojson sim;
  sim["status"] = f.status;
  sim["reached_s"] = f.reached_s;
  sim["planned_end_s"] = f.planned_end_s;
  if (!f.message.empty()) sim["message"] = f.message;
  j["simulation"] = sim;
  ojson fr;
  fr["present"] = f.free_present;
  fr["max_position_error_m"] = f.free_max_position_error_m;
  fr["rms_position_error_m"] = f.free_rms_position_error_m;
  fr["max_rotation_deg"] = f.free_max_rotation_deg;
  fr["rms_rotation_deg"] = f.free_rms_rotation_deg;
  fr["peak_desired_speed_m_s"] = f.free_peak_desired_speed_m_s;
  fr["max_torque_ratio"] = f.free_max_torque_ratio;
  j["free_phase"] = fr;
  ojson c;
  c["present"] = f.contact_present;
  c["onset_time_s"] = f.onset_time_s;
  c["onset_normal_speed_m_s"] = f.onset_normal_speed_m_s;
  c["gap_at_contact_mode_start_m"] = f.gap_at_contact_mode_start_m;
  c["releases"] = f.contact_releases;
  c["settled_from_s"] = f.onset_time_s >= 0 ? ojson(f.settled_from_s) : ojson(nullptr);
  c["settled_samples"] = f.settled_samples;
  c["force_error_N"] = {{"settled_rms", f.settled_rms_force_error_N},
                        {"settled_max", f.settled_max_force_error_N},
                        {"whole_rms", f.whole_rms_force_error_N},
                        {"whole_max", f.whole_max_force_error_N}};
  c["tangential_error_m"] = {{"settled_max", f.settled_max_tangential_error_m},
                             {"whole_max", f.whole_max_tangential_error_m},
                             {"settled_max_outside_event_windows", f.quiet_max_tangential_error_m}};
  c["rotation_error_deg"] = {{"settled_max", f.settled_max_rotation_deg},
                             {"whole_max", f.whole_max_rotation_deg},
                             {"settled_max_outside_event_windows", f.quiet_max_rotation_deg}};
  c["settled_max_abs_control_orientation_error_deg"] =
      to_vec(f.settled_max_abs_orientation_control_deg);
  j["contact_phase"] = c;
  j["torques"] = {{"max_ratio", f.max_torque_ratio},
                  {"max_ratio_joint", f.max_torque_joint},
                  {"max_ratio_time_s", f.max_torque_time_s},
                  {"time_over_limit_s", f.time_over_torque_limit_s},
                  {"last_over_limit_s", f.last_over_torque_limit_s},
                  {"settled_max_ratio", f.settled_max_torque_ratio}};
  j["joint_limits"] = {{"respected", f.joint_limits_respected},
                       {"min_margin_rad", f.min_joint_limit_margin_rad},
                       {"min_margin_joint", f.min_joint_limit_margin_joint}};
  ojson evs = ojson::array();
  for (const EventResponse& e : f.events) {
    ojson x;
    x["kind"] = e.kind;
    x["description"] = e.description;
    x["t_s"] = e.t_s;
    x["before"] = e.before;
    x["after"] = e.after;
    x["window_end_s"] = e.window_end_s;
    x["samples"] = e.samples;
    x["baseline_max_force_error_N"] = e.baseline_max_force_error_N;
    x["peak_force_error_N"] = e.peak_force_error_N;
    x["recovery_s"] = e.recovery_s;
    evs.push_back(x);
  }
  j["environment_events"] = evs;
  return j;
}

ojson evaluations_json(const std::vector<Evaluation>& evaluations) {
  ojson evs = ojson::array();
  for (const Evaluation& e : evaluations) {
    ojson x;
    x["subject"] = e.subject;
    x["runs"] = e.runs;
    x["verdict"] = to_string(e.verdict);
    x["measured"] = e.measured;
    ojson v = ojson::object();
    for (const auto& [k, val] : e.values) v[k] = val;
    x["values"] = v;
    x["note"] = e.note;
    evs.push_back(x);
  }
  return evs;
}

// The two columns of a claim: "reference" (the verdict block of the reference runs) and
// "variants" (each variant whose reference run the claim judges). The variant's measured
// value is always written, also when its verdict is the reference one: an unchanged verdict
// with a changed value is what shows how far a choice moves a claim.
ojson claim_json(const Claim& c) {
  ojson j;
  j["id"] = c.id;
  j["text"] = c.text;
  j["source"] = c.source;
  j["thesis_value"] = c.thesis_value;
  j["measurement"] = c.measurement;
  j["criterion"] = c.criterion;
  ojson ref;
  ref["verdict"] = to_string(c.verdict);
  ref["measured"] = c.measured;
  ref["explanation"] = c.explanation;
  ref["evaluations"] = evaluations_json(c.evaluations);
  j["reference"] = ref;
  ojson vs = ojson::array();
  for (const VariantVerdict& v : c.variants) {
    ojson x;
    x["variant"] = v.variant;
    x["variant_of"] = v.variant_of;
    x["verdict"] = to_string(v.verdict);
    x["reference_verdict"] = to_string(v.reference_verdict);
    x["set_verdict"] = to_string(v.set_verdict);
    x["measured"] = v.measured;
    x["note"] = v.note;
    x["evaluations"] = evaluations_json(v.evaluations);
    vs.push_back(x);
  }
  j["variants"] = vs;
  return j;
}

ojson variant_json(const VariantResult& r) {
  ojson j;
  j["name"] = r.facts.name;
  j["file"] = r.entry.file;
  j["variant_of"] = r.entry.variant_of;
  j["choice"] = r.entry.choice;
  j["finding"] = r.entry.finding;
  ojson expect = ojson::object();
  if (!r.entry.expect.status.empty()) expect["status"] = r.entry.expect.status;
  if (!r.entry.expect.claims.empty()) {
    ojson cs = ojson::object();
    for (const auto& [id, v] : r.entry.expect.claims) cs[id] = to_string(v);
    expect["claims"] = cs;
  }
  j["expect"] = expect;
  ojson checks = ojson::array();
  for (const ExpectationCheck& c : r.checks)
    checks.push_back(
        {{"what", c.what}, {"expected", c.expected}, {"measured", c.measured}, {"met", c.met}});
  j["checks"] = checks;
  j["demonstrates_finding"] = r.demonstrates_finding;
  j["experiment"] = experiment_json(r.facts);
  return j;
}

std::string md_cell(const std::string& s) { return puma::analysis::markdown_table_cell(s); }

std::string verdict_md(Verdict v) {
  switch (v) {
    case Verdict::holds: return "holds";
    case Verdict::does_not_hold: return "**does not hold**";
    default: return std::string("*") + to_string(v) + "*";
  }
}

constexpr Verdict kVerdicts[] = {Verdict::holds, Verdict::does_not_hold, Verdict::not_evaluable,
                                 Verdict::not_measured};

}  // namespace

std::string claims_json(const ClaimsTable& table, const Criteria& criteria,
                        const Provenance& provenance) {
  ojson j;
  j["format"] = std::string(kClaimsFormat);
  j["generator"] = {{"program", "analysis/thesis_claims"},
                    {"version", provenance.version},
                    {"commit", provenance.commit}};
  j["criteria"] = criteria_json(criteria);
  ojson xs = ojson::array();
  for (const ExperimentFacts& f : table.experiments) xs.push_back(experiment_json(f));
  j["experiments"] = xs;
  ojson vs = ojson::array();
  for (const VariantResult& r : table.variants) vs.push_back(variant_json(r));
  j["variants"] = vs;
  ojson cs = ojson::array();
  std::map<std::string, int> counts;
  for (const Verdict v : kVerdicts) counts[to_string(v)] = 0;
  for (const Claim& c : table.claims) {
    cs.push_back(claim_json(c));
    ++counts[to_string(c.verdict)];
  }
  j["claims"] = cs;
  // The headline numbers (puma report): the reference column's counts, then the variants.
  j["claim_count"] = table.claims.size();
  ojson cj;
  for (const Verdict v : kVerdicts) cj[to_string(v)] = counts[to_string(v)];
  j["reference_verdict_counts"] = cj;
  j["variant_count"] = table.variants.size();
  int demonstrating = 0;
  ojson findings = ojson::object();
  for (const VariantResult& r : table.variants) {
    demonstrating += r.demonstrates_finding ? 1 : 0;
    findings[r.facts.name] = r.demonstrates_finding;
  }
  j["variants_demonstrating_finding"] = demonstrating;
  j["variant_findings"] = findings;
  return j.dump(2) + "\n";
}

namespace {

std::string experiments_table(const std::vector<ExperimentFacts>& experiments) {
  const auto value = [](double x) { return significant(without_negative_zero(x), 3); };
  analysis::MarkdownTable table({"scenario", "controller", "task", "model error",
                                 "environment events", "status", "reached (s)", "message"});
  for (const ExperimentFacts& f : experiments) {
    std::string events;
    for (const EventResponse& e : f.events)
      events += (events.empty() ? "" : ", ") + e.description + " at " + value(e.t_s) + " s";
    table.add_row({md_cell(f.name), f.controller, f.task,
                   f.model_error_kind == "none"
                       ? std::string("none")
                       : value(f.model_error_percent) + " % (" + f.model_error_kind + ")",
                   md_cell(events.empty() ? "none" : events), f.status, value(f.reached_s),
                   md_cell(f.message)});
  }
  return table.str();
}

std::string variants_table(const std::vector<VariantResult>& variants) {
  if (variants.empty())
    return "No stress variant was run (`--no-variants`, or no variants folder).\n";
  analysis::MarkdownTable table({"variant", "variant of", "choice it changes", "finding", "status",
                                 "reached (s)", "expected", "demonstrates its finding"});
  for (const VariantResult& r : variants) {
    std::string checks;
    for (const ExpectationCheck& c : r.checks)
      checks += (checks.empty() ? "" : "; ") + c.what + ": " + c.expected + " (measured " +
                c.measured + (c.met ? "" : ", not met") + ")";
    table.add_row({md_cell(r.facts.name), md_cell(r.entry.variant_of), md_cell(r.entry.choice),
                   md_cell(r.entry.finding), r.facts.status,
                   significant(without_negative_zero(r.facts.reached_s), 3), md_cell(checks),
                   r.demonstrates_finding ? "yes" : "**no**"});
  }
  return table.str();
}

std::string stress_variants_cell(const Claim& c) {
  if (c.variants.empty()) return "—";
  std::string s;
  for (const VariantVerdict& v : c.variants)
    s += (s.empty() ? "" : "; ") + v.variant + " → " + verdict_md(v.verdict);
  return s;
}

std::string claim_details(const Claim& c) {
  std::string s;
  s += "\n### " + c.id + ". " + c.text + "\n\n";
  s += "- Thesis: " + c.source + "\n";
  s += "- Measured: " + c.measurement + "\n";
  s += "- Holds when: " + c.criterion + "\n\n";
  if (c.evaluations.empty()) {
    s += "No reference experiment measures it.\n";
  } else {
    s += "Reference configuration:\n\n";
    analysis::MarkdownTable table({"subject", "measured", "verdict", "note"});
    for (const Evaluation& e : c.evaluations)
      table.add_row(
          {md_cell(e.subject), md_cell(e.measured), verdict_md(e.verdict), md_cell(e.note)});
    s += table.str();
  }
  if (c.variants.empty()) return s;
  s += "\nStress variants (each in place of its reference run; *claim over the set*: the claim's "
       "verdict on the reference set with that one substitution):\n\n";
  analysis::MarkdownTable table({"variant", "in place of", "verdict on the reference run",
                                 "verdict under the variant", "claim over the set", "measured",
                                 "note"});
  for (const VariantVerdict& v : c.variants)
    table.add_row({md_cell(v.variant), md_cell(v.variant_of), verdict_md(v.reference_verdict),
                   verdict_md(v.verdict), verdict_md(v.set_verdict), md_cell(v.measured),
                   md_cell(v.note)});
  return s + table.str();
}

}  // namespace

std::string claims_markdown(const ClaimsTable& table, const Criteria& criteria,
                            const Provenance& provenance) {
  std::string s;
  s += "# The thesis' claims (Ch. 3), measured\n\n";
  s += "Generated by `analysis/thesis_claims` (puma560 " + provenance.version + ", commit " +
       provenance.commit + ") from " + std::to_string(table.experiments.size()) +
       " reference scenario files and " + std::to_string(table.variants.size()) +
       " stress variants; numbers in `claims.json`, traces in `<scenario>/trace.csv` and "
       "`variants/<variant>/trace.csv`.\n\n";
  s += "Two columns. The *reference configuration* is the set of reference runs, which make the "
       "choices the thesis leaves open so that its laws and gains have a fair chance; a claim "
       "that does not hold there is a finding, explained in the last column. A *stress variant* "
       "makes one other choice for one reference run; its column gives the claim's verdict on "
       "that run with the variant in its place (a comparison claim pairs it with the reference "
       "partner).\n\n";
  s += "Readings. *Of order v*: within a factor " +
       significant(without_negative_zero(criteria.order_factor), 3) +
       " of v holds; much smaller also holds, read as an upper bound (better than the thesis). "
       "*Settled*: from contact onset + " +
       significant(without_negative_zero(criteria.settle_window_s), 3) +
       " s. *Force tracked*: |F - F^d| within " +
       significant(without_negative_zero(100 * criteria.force_tolerance_fraction), 3) +
       " % of F^d. A claim is *not evaluable* on a run that stopped (diverged or failed) before "
       "the end of what it measures.\n\n";
  s += "## Reference experiments\n\n" + experiments_table(table.experiments);
  s += "\n## Stress variants\n\n" + variants_table(table.variants);
  s += "\n## Claims\n\n";
  analysis::MarkdownTable claims({"claim", "thesis value", "reference configuration",
                                  "stress variants", "explanation (reference)"});
  for (const Claim& c : table.claims)
    claims.add_row({"**" + c.id + "** " + md_cell(c.text), md_cell(c.thesis_value),
                    verdict_md(c.verdict) + ": " + md_cell(c.measured),
                    md_cell(stress_variants_cell(c)), md_cell(c.explanation)});
  s += claims.str();
  s += "\n## Details\n";
  for (const Claim& c : table.claims) s += claim_details(c);
  return s;
}

namespace {

const char* short_verdict(Verdict v) {
  switch (v) {
    case Verdict::holds: return "holds";
    case Verdict::does_not_hold: return "fails";
    case Verdict::not_evaluable: return "n/e";
    case Verdict::not_measured: return "n/m";
  }
  return "?";
}

}  // namespace

std::string claims_terminal_table(const ClaimsTable& table, std::size_t width) {
  auto index_of = [&](const std::string& name) {
    for (std::size_t k = 0; k < table.variants.size(); ++k)
      if (table.variants[k].facts.name == name) return k + 1;
    return std::size_t{0};
  };
  std::vector<std::string> cells;
  std::size_t cell_width = std::string("stress variants").size();
  for (const Claim& c : table.claims) {
    std::string cell;
    for (const VariantVerdict& v : c.variants)
      cell += (cell.empty() ? "" : ", ") + std::string("V") + std::to_string(index_of(v.variant)) +
              " " + short_verdict(v.verdict);
    if (cell.empty()) cell = "-";
    cell_width = std::max(cell_width, cell.size());
    cells.push_back(cell);
  }
  auto fit = [width](std::string line) {
    if (line.size() > width) line = line.substr(0, width - 3) + "...";
    return line + "\n";
  };
  auto pad = [](std::string t, std::size_t n) {
    t.resize(std::max(t.size(), n), ' ');
    return t;
  };
  std::string s = fit(pad("id", 5) + pad("reference", 30) + pad("stress variants", cell_width + 2) +
                      "measured (reference)");
  for (std::size_t k = 0; k < table.claims.size(); ++k) {
    const Claim& c = table.claims[k];
    s += fit(pad(c.id, 5) + pad(to_string(c.verdict), 30) + pad(cells[k], cell_width + 2) +
             c.measured);
  }
  if (table.variants.empty()) return s + "no stress variants run\n";
  s += "variants (fails = does not hold, n/e = not evaluable, run stopped):\n";
  for (std::size_t k = 0; k < table.variants.size(); ++k) {
    const VariantResult& r = table.variants[k];
    s += fit("V" + std::to_string(k + 1) + " " + r.facts.name + " (for " + r.entry.variant_of +
             "): demonstrates its finding: " + (r.demonstrates_finding ? "yes" : "NO") + "; " +
             r.facts.status + "; " + r.entry.choice);
  }
  return s;
}

}  // namespace puma::claims
