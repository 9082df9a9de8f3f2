#include "claims_report.hpp"

#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

#include "output.hpp"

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

ojson claim_json(const Claim& c) {
  ojson j;
  j["id"] = c.id;
  j["text"] = c.text;
  j["source"] = c.source;
  j["thesis_value"] = c.thesis_value;
  j["measurement"] = c.measurement;
  j["criterion"] = c.criterion;
  j["verdict"] = to_string(c.verdict);
  j["measured"] = c.measured;
  j["explanation"] = c.explanation;
  ojson evs = ojson::array();
  for (const Evaluation& e : c.evaluations) {
    ojson x;
    x["subject"] = e.subject;
    x["verdict"] = to_string(e.verdict);
    x["measured"] = e.measured;
    ojson v = ojson::object();
    for (const auto& [k, val] : e.values) v[k] = val;
    x["values"] = v;
    x["note"] = e.note;
    evs.push_back(x);
  }
  j["evaluations"] = evs;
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

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v == 0 ? 0.0 : v);
  return buf;
}

}  // namespace

std::string claims_json(const std::vector<ExperimentFacts>& experiments,
                        const std::vector<Claim>& claims, const Criteria& criteria,
                        const Provenance& provenance) {
  ojson j;
  j["format"] = std::string(kClaimsFormat);
  j["generator"] = {{"program", "analysis/thesis_claims"},
                    {"version", provenance.version},
                    {"commit", provenance.commit}};
  j["criteria"] = criteria_json(criteria);
  ojson xs = ojson::array();
  for (const ExperimentFacts& f : experiments) xs.push_back(experiment_json(f));
  j["experiments"] = xs;
  ojson cs = ojson::array();
  std::map<std::string, int> counts;
  for (const Verdict v :
       {Verdict::holds, Verdict::does_not_hold, Verdict::not_evaluable, Verdict::not_measured})
    counts[to_string(v)] = 0;
  for (const Claim& c : claims) {
    cs.push_back(claim_json(c));
    ++counts[to_string(c.verdict)];
  }
  j["claims"] = cs;
  ojson cj;
  for (const Verdict v :
       {Verdict::holds, Verdict::does_not_hold, Verdict::not_evaluable, Verdict::not_measured})
    cj[to_string(v)] = counts[to_string(v)];
  j["verdict_counts"] = cj;
  return j.dump(2) + "\n";
}

std::string claims_markdown(const std::vector<ExperimentFacts>& experiments,
                            const std::vector<Claim>& claims, const Criteria& criteria,
                            const Provenance& provenance) {
  std::string s;
  s += "# The thesis' claims (Ch. 3), measured\n\n";
  s += "Generated by `analysis/thesis_claims` (puma560 " + provenance.version + ", commit " +
       provenance.commit + ") from " + std::to_string(experiments.size()) +
       " scenario files; numbers in `claims.json`, traces in `<scenario>/trace.csv`.\n\n";
  s += "Readings. *Of order v*: within a factor " + num(criteria.order_factor) +
       " of v holds; much smaller also holds, read as an upper bound (better than the thesis). "
       "*Settled*: from contact onset + " +
       num(criteria.settle_window_s) + " s. *Force tracked*: |F - F^d| within " +
       num(100 * criteria.force_tolerance_fraction) +
       " % of F^d. A claim is *not evaluable* on a run that stopped (diverged or failed) before "
       "the end of what it measures; "
       "a claim that does not hold is a finding, explained in the last column.\n\n";
  s += "## Experiments\n\n";
  s += "| scenario | controller | task | model error | environment events | status | reached (s) | "
       "message |\n";
  s += "|---|---|---|---|---|---|---|---|\n";
  for (const ExperimentFacts& f : experiments) {
    std::string events;
    for (const EventResponse& e : f.events)
      events += (events.empty() ? "" : ", ") + e.description + " at " + num(e.t_s) + " s";
    s += "| " + md_cell(f.name) + " | " + f.controller + " | " + f.task + " | " +
         (f.model_error_kind == "none"
              ? std::string("none")
              : num(f.model_error_percent) + " % (" + f.model_error_kind + ")") +
         " | " + md_cell(events.empty() ? "none" : events) + " | " + f.status + " | " +
         num(f.reached_s) + " | " + md_cell(f.message) + " |\n";
  }
  s += "\n## Claims\n\n";
  s += "| claim | thesis value | measured | verdict | explanation |\n";
  s += "|---|---|---|---|---|\n";
  for (const Claim& c : claims) {
    s += "| **" + c.id + "** " + md_cell(c.text) + " | " + md_cell(c.thesis_value) + " | " +
         md_cell(c.measured) + " | " + verdict_md(c.verdict) + " | " + md_cell(c.explanation) +
         " |\n";
  }
  s += "\n## Details\n";
  for (const Claim& c : claims) {
    s += "\n### " + c.id + ". " + c.text + "\n\n";
    s += "- Thesis: " + c.source + "\n";
    s += "- Measured: " + c.measurement + "\n";
    s += "- Holds when: " + c.criterion + "\n\n";
    if (c.evaluations.empty()) {
      s += "No experiment of the set measures it.\n";
      continue;
    }
    s += "| subject | measured | verdict | note |\n|---|---|---|---|\n";
    for (const Evaluation& e : c.evaluations)
      s += "| " + md_cell(e.subject) + " | " + md_cell(e.measured) + " | " + verdict_md(e.verdict) +
           " | " + md_cell(e.note) + " |\n";
  }
  return s;
}

std::string claims_terminal_table(const std::vector<Claim>& claims, std::size_t width) {
  std::string s;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%-4s %-29s %s\n", "id", "verdict", "measured");
  s += buf;
  for (const Claim& c : claims) {
    std::snprintf(buf, sizeof buf, "%-4s %-29s ", c.id.c_str(), to_string(c.verdict));
    std::string line = buf + c.measured;
    if (line.size() > width) line = line.substr(0, width - 3) + "...";
    s += line + "\n";
  }
  return s;
}

}  // namespace puma::claims
