#include "comparison_report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "markdown_table.hpp"
#include "puma560/output/number_format.hpp"

namespace puma::analysis {

namespace {

using json = nlohmann::ordered_json;

json metrics_json(const RunMetrics& m) {
  json j;
  j["status"] = m.status;
  j["end_time_s"] = m.end_time_s;
  j["message"] = m.message;
  j["free_phase"] = {{"present", m.free_present},
                     {"max_position_error_m", m.free_max_position_error_m},
                     {"max_orientation_error_deg", m.free_max_orientation_error_deg}};
  j["hybrid_phase"] = {
      {"present", m.contact_present},
      {"settled_present", m.settled_present},
      {"max_tangential_error_m", m.hybrid_max_tangential_error_m},
      {"settled_max_tangential_error_m", m.hybrid_settled_max_tangential_error_m},
      {"max_orientation_error_deg", m.hybrid_max_orientation_error_deg},
      {"settled_max_orientation_error_deg", m.hybrid_settled_max_orientation_error_deg}};
  j["force"] = {{"max_error_N", m.max_force_error_N},
                {"settled_max_error_N", m.settled_max_force_error_N},
                {"settled_rms_error_N", m.settled_rms_force_error_N},
                {"peak_measured_N", m.peak_measured_force_N},
                {"overshoot_N", m.force_overshoot_N}};
  j["contact_transient"] = {{"onset_time_s", m.onset_time_s},
                            {"onset_normal_speed_m_s", m.onset_normal_speed_m_s},
                            {"releases", m.contact_releases}};
  j["torque"] = {{"peak_ratio_to_limit", m.peak_torque_ratio},
                 {"peak_joint", m.peak_torque_joint},
                 {"limits_respected", m.torque_limits_respected}};
  return j;
}

// A gain: a number, a vector (its entries) or a matrix (its rows).
json matrix_json(const Eigen::MatrixXd& M) {
  if (M.size() == 1) return M(0, 0);
  json rows = json::array();
  if (M.cols() == 1) {
    for (Eigen::Index i = 0; i < M.rows(); ++i) rows.push_back(M(i, 0));
    return rows;
  }
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    json r = json::array();
    for (Eigen::Index k = 0; k < M.cols(); ++k) r.push_back(M(i, k));
    rows.push_back(r);
  }
  return rows;
}

json tuning_json(const StructureRow& r) {
  json j;
  j["rule"] = r.rule;
  j["statement"] = rule_statement(r.rule);
  json gains = json::object();
  for (const TunedGain& g : r.tuned_gains) {
    gains[g.name] = {{"unit", g.unit}, {"value", matrix_json(g.value)}};
  }
  j["gains"] = gains;
  return j;
}

// The diagonal of a gain (its entries when a vector), and "full" when it has off-diagonal
// entries.
std::string gain_text(const TunedGain& g) {
  const Eigen::VectorXd d =
      g.value.cols() == 1 ? Eigen::VectorXd(g.value.col(0)) : Eigen::VectorXd(g.value.diagonal());
  std::string s = g.name + " ";
  if (d.size() > 1) s += g.value.cols() > 1 ? "diag(" : "(";
  for (Eigen::Index i = 0; i < d.size(); ++i)
    s += (i ? ", " : "") + significant(without_negative_zero(d[i]), 3);
  if (d.size() > 1) s += ")";
  if (g.value.cols() > 1 && !g.value.isDiagonal(0.0)) s += " full";
  return s + " " + g.unit;
}

std::string status_text(const StructureRow& r) {
  if (!r.applicable) return "not applicable";
  if (r.metrics.status == "completed") return "completed";
  return r.metrics.status + " at " + significant(without_negative_zero(r.metrics.end_time_s), 3) +
         " s";
}

std::string tuning_markdown(const std::vector<StructureRow>& rows) {
  const TuningTarget t = thesis_dnl_target();
  std::string md =
      "\n## Tuning\n\n" + std::string(kTuningStatement) +
      " Target: omega_n = " + significant(without_negative_zero(t.omega_n_rad_s), 3) +
      " rad/s, zeta = " + significant(without_negative_zero(t.zeta), 3) + " (" + kTargetSource +
      "); w = omega_n, z = zeta. Full matrices: `control_comparison.json` " + "(`tuning`).\n\n";
  MarkdownTable table({"task", "structure", "rule", "gains"});
  for (const StructureRow& r : rows) {
    std::string gains;
    for (const TunedGain& g : r.tuned_gains) gains += (gains.empty() ? "" : "; ") + gain_text(g);
    if (gains.empty()) gains = r.gains;
    table.add_row({r.task, r.label, "`" + r.rule + "`: " + rule_statement(r.rule), gains});
  }
  return md + table.str();
}

}  // namespace

std::string comparison_json(const ComparisonSettings& s, const std::vector<StructureRow>& rows,
                            const std::vector<std::pair<std::string, TuningPose>>& tuning_poses) {
  json j;
  j["format"] = "puma560-control-comparison/2";
  j["settings"] = {{"quick", s.quick},
                   {"settle_window_s", s.settle_window_s},
                   {"scenarios", "<task>_dnl_case1.json, <task>_passive_case1.json"}};
  j["metric_definitions"] = {
      {"free_phase",
       "reference in free-motion mode: max |p^d - p| (m), max angle of R^d R^T (deg)"},
      {"hybrid_phase",
       "reference in contact mode: max(|x_c|, |y_c|) of R_c0 (p^d - p) (m), angle of R^d R^T "
       "(deg); "
       "settled from first onset + settle window"},
      {"force",
       "|F - F^d|, F = k_e delta the measured force (1.85), contact mode; overshoot = max(0, max F "
       "- F^d)"},
      {"torque", "max over t and joints of |tau_j| / limit_j"},
      {"contact_transient", "normal speed delta_dot at the first contact onset"}};
  const TuningTarget t = thesis_dnl_target();
  json rules = json::object();
  for (const char* id :
       {kRuleThesis, kRuleDecoupled, kRuleJointPd, kRuleJointPid, kRuleDecentralised,
        kRuleCartesian, kRulePassivity, kRuleExternal, kRuleFilter}) {
    rules[id] = rule_statement(id);
  }
  j["tuning"] = {
      {"statement", kTuningStatement},
      {"target", {{"omega_n_rad_s", t.omega_n_rad_s}, {"zeta", t.zeta}, {"from", kTargetSource}}},
      {"rules", rules}};
  json poses = json::object();
  for (const auto& [task, pose] : tuning_poses) {
    json q = json::array();
    for (int k = 0; k < kDof; ++k) q.push_back(pose.q_rad[k]);
    poses[task] = {{"q_c_rad", q},
                   {"A_kg_m2", matrix_json(pose.A_kg_m2)},
                   {"Lambda_c", matrix_json(pose.Lambda_c)},
                   {"axis_mass_kg", matrix_json(pose.axis_mass_kg)}};
  }
  j["tuning"]["poses"] = poses;
  json tasks = json::object();
  for (const StructureRow& r : rows) {
    json row;
    row["id"] = r.id;
    row["label"] = r.label;
    row["equations"] = r.equations;
    row["force_handling"] = r.force_handling;
    row["gains"] = r.gains;
    row["tuning"] = tuning_json(r);
    row["applicable"] = r.applicable;
    row["note"] = r.note;
    if (r.applicable) row["metrics"] = metrics_json(r.metrics);
    tasks[r.task].push_back(row);
  }
  j["tasks"] = tasks;
  return j.dump(2) + "\n";
}

std::string comparison_markdown(const ComparisonSettings& s,
                                const std::vector<StructureRow>& rows) {
  std::string md = "# Chapter-2 control structures on the thesis tasks\n\n";
  md +=
      std::string(
          "Case 1 of the thesis (exact model, no disturbance, k_e = 2000 N/m, F^d = 10 N)") +
      (s.quick ? ", **quick run** (ends 0.6 s after the planned contact (RK4 step 0.2 ms))" : "") +
      ". Free: max |p^d - p| and orientation angle; hybrid (settled, from onset + " +
      significant(without_negative_zero(s.settle_window_s), 3) +
      " s): max(|x_c|, |y_c|) and orientation angle; force |F - F^d| with the measured force; "
      "torque: peak |tau| / limit.\n";
  for (const std::string task : {"planar", "sphere"}) {
    md += "\n## " +
          std::string(task == "planar" ? "Planar task (joints 2, 3, 5)"
                                       : "3-D sphere task (six joints)") +
          "\n\n";
    MarkdownTable table({"structure", "eq.", "status", "free pos (m)", "free ori (deg)",
                         "hybrid x_c,y_c (m)", "hybrid ori (deg)", "F err max (N)",
                         "F err settled (N)", "F overshoot (N)", "onset speed (m/s)",
                         "torque/limit", "force"});
    for (const StructureRow& r : rows) {
      if (r.task != task) continue;
      const RunMetrics& m = r.metrics;
      if (!r.applicable) {
        table.add_row({r.label, r.equations, status_text(r), r.note});  // the rest empty
        continue;
      }
      const auto value = [](bool present, double x) {
        return present ? significant(without_negative_zero(x), 3) : std::string("-");
      };
      table.add_row(
          {r.label, r.equations, status_text(r), value(m.free_present, m.free_max_position_error_m),
           value(m.free_present, m.free_max_orientation_error_deg),
           value(m.settled_present, m.hybrid_settled_max_tangential_error_m),
           value(m.settled_present, m.hybrid_settled_max_orientation_error_deg),
           value(m.contact_present, m.max_force_error_N),
           value(m.settled_present, m.settled_max_force_error_N),
           value(m.contact_present, m.force_overshoot_N),
           m.onset_time_s >= 0 ? significant(without_negative_zero(m.onset_normal_speed_m_s), 3)
                               : "no contact",
           significant(without_negative_zero(m.peak_torque_ratio), 3) + " (j" +
               std::to_string(m.peak_torque_joint) + ")",
           r.force_handling});
    }
    md += table.str();
  }
  md += tuning_markdown(rows);
  return md;
}

std::string comparison_summary(const std::vector<StructureRow>& rows) {
  // The widths are fmt's: numbers right-aligned, as printf's %9.2e (">" also for inf and nan).
  std::string s =
      fmt::format("{:<7} {:<32} {:<20} {:>9} {:>9} {:>9} {:>9} {:>7}\n", "task", "structure",
                  "status", "free_pos", "hyb_xcyc", "F_max", "F_settl", "tau/lim");
  for (const StructureRow& r : rows) {
    const RunMetrics& m = r.metrics;
    s += fmt::format("{:<7} {:<32} {:<20} {:>9.2e} {:>9.2e} {:>9.3g} {:>9.3g} {:>7.2f}\n", r.task,
                     r.label, status_text(r), m.free_max_position_error_m,
                     m.hybrid_settled_max_tangential_error_m, m.max_force_error_N,
                     m.settled_max_force_error_N, m.peak_torque_ratio);
  }
  return s;
}

}  // namespace puma::analysis
