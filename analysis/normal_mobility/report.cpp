#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <nlohmann/json.hpp>

#include "output.hpp"
#include "puma560/model/build_info.hpp"
#include "puma560/scenario/scenario.hpp"

namespace puma::normal_mobility {

namespace {

using json = nlohmann::ordered_json;
constexpr double kDeg = 180 / std::numbers::pi;
constexpr const char* kFormat = "puma560-normal-mobility/1";
constexpr const char* kPlacementFormat = "puma560-sphere-placement/1";

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

json proportion(const Proportion& p) {
  return {{"count", p.k},
          {"of", p.n},
          {"fraction", p.fraction},
          {"wilson_95_lower", p.lower},
          {"wilson_95_upper", p.upper}};
}

json vec(const JointVector& q) {
  json a = json::array();
  for (int i = 0; i < kDof; ++i) a.push_back(q[i]);
  return a;
}

json path_json(const SpherePathMobility& m) {
  const ReachabilityReport& r = m.reachability;
  return {{"reachable", r.reachable},
          {"meets_sim_check_criteria", meets(r)},
          {"min_sigma_min_J0E", r.min_sigma_min_J0E},
          {"min_limit_margin_deg", r.min_limit_margin_rad * kDeg},
          {"min_limit_margin_joint", r.min_limit_margin_joint},
          {"min_euler_sin_beta", r.min_euler_sin_beta},
          {"contact_samples", m.contact_samples},
          {"failed_samples", m.failed_samples},
          {"min_mu_euclidean_per_kg", m.min_mu_per_kg},
          {"min_mu_time_s", m.min_mu_time_s},
          {"min_mu_over_unconstrained", m.min_ratio},
          {"min_ratio_time_s", m.min_ratio_time_s},
          {"min_mu_inertia_weighted_per_kg", m.min_weighted_per_kg},
          {"unconstrained_range_per_kg", {m.min_unconstrained_per_kg, m.max_unconstrained_per_kg}},
          {"contact_point",
           {{"q_rad", vec(m.q_contact_rad)},
            {"mu_euclidean_per_kg", m.at_contact_point.euclidean_per_kg},
            {"mu_inertia_weighted_per_kg", m.at_contact_point.inertia_weighted_per_kg},
            {"J_n_A_inv_J_n_T_per_kg", m.at_contact_point.unconstrained_per_kg}}}};
}

const char* cell_colour(const SliceCell& c) {
  if (c.status != PoseStatus::evaluated) return "#bbbbbb";
  if (c.mu_per_kg <= 0) return "#c0392b";
  if (c.mu_per_kg < kRouthMobilityPerKg) return "#f5b041";
  if (c.ratio < 0.2) return "#aed6f1";
  return "#2e86c1";
}

}  // namespace

std::string results_json(const MapResults& r) {
  json j;
  j["format"] = kFormat;
  j["commit"] = PUMA_GIT_COMMIT;
  j["model"] = r.model_origin;
  j["tool_length_m"] = r.tool_length_m;
  j["definition"] =
      "mu = (J_n N)(N^T A^-1 J_n^T): normal acceleration per unit force command of the "
      "Euclidean (S J_c)^+ DNL law in the high-gain limit (proofs/hybrid_control.md section 7); "
      "surface normal along z_E, compliance frame c = E, 3-D control coordinates, true A with "
      "rotor inertias";
  j["units"] = "mobilities 1/kg, angles rad (*_deg in degrees)";
  const SampleStudy& s = r.study;
  json quantiles = json::array();
  for (std::size_t i = 0; i < kQuantiles.size(); ++i)
    quantiles.push_back({{"p", kQuantiles[i]}, {"ratio", s.ratio_quantiles[i]}});
  j["random_poses"] = {{"options", {{"samples", s.options.samples}, {"seed", s.options.seed}}},
                       {"distribution", "q uniform in the joint-limit box"},
                       {"drawn", s.drawn},
                       {"evaluated", s.evaluated},
                       {"euler_singular", s.euler_singular},
                       {"rank_deficient", s.rank_deficient},
                       {"mu_nonpositive", proportion(s.nonpositive)},
                       {"mu_below_routh_2e-3_per_kg", proportion(s.below_routh)},
                       {"min_mu_per_kg", s.min_mu_per_kg},
                       {"max_mu_per_kg", s.max_mu_per_kg},
                       {"min_mu_inertia_weighted_per_kg", s.min_weighted_per_kg},
                       {"mu_over_unconstrained_quantiles", quantiles}};
  const SliceMap& m = r.slice;
  json cells = json::array();
  for (const SliceCell& c : m.cells) {
    if (c.status == PoseStatus::evaluated)
      cells.push_back({c.theta2_rad, c.theta3_rad, c.mu_per_kg, c.ratio});
    else
      cells.push_back({c.theta2_rad, c.theta3_rad, nullptr, nullptr});
  }
  j["slice"] = {
      {"axes", "theta2, theta3 over their joint limits"},
      {"theta1_deg", m.options.theta1_rad * kDeg},
      {"theta4_deg", m.options.theta4_rad * kDeg},
      {"theta5_deg", m.options.theta5_rad * kDeg},
      {"theta6_deg", m.options.theta6_rad * kDeg},
      {"grid", m.options.grid},
      {"theta2_range_rad", {m.theta2_lower_rad, m.theta2_upper_rad}},
      {"theta3_range_rad", {m.theta3_lower_rad, m.theta3_upper_rad}},
      {"evaluated_cells", m.evaluated},
      {"mu_nonpositive_cells", m.nonpositive},
      {"mu_nonpositive_fraction", m.nonpositive_fraction},
      {"cell_columns", {"theta2_rad", "theta3_rad", "mu_per_kg", "mu_over_unconstrained"}},
      {"cells", cells}};
  if (m.options.mark) {
    j["slice"]["mark"] = {{"label", m.options.mark_label},
                          {"theta2_rad", m.options.mark->x()},
                          {"theta3_rad", m.options.mark->y()}};
  }
  return j.dump(1) + "\n";
}

std::string results_markdown(const MapResults& r) {
  const SampleStudy& s = r.study;
  const SliceMap& m = r.slice;
  std::string md = "# Normal mobility of the Euclidean (S J_c)^+ DNL law\n\n";
  md +=
      "mu = (J_n N)(N^T A^-1 J_n^T) (proofs/hybrid_control.md section 7) for a surface normal "
      "along the tool axis z_E (compliance frame c = E, 3-D control coordinates), true inertia "
      "with rotor inertias, tool length " +
      fmt("%.3g", r.tool_length_m) +
      " m. mu <= 0: the position loop cancels the force loop's push.\n\n";
  md += "| quantity | value |\n|---|---|\n";
  md += "| random in-limit poses (seed " + std::to_string(s.options.seed) + ") | " +
        std::to_string(s.drawn) + " drawn, " + std::to_string(s.evaluated) + " evaluated |\n";
  md += "| fraction with mu <= 0 | " + fmt("%.4f", s.nonpositive.fraction) + " (95 % Wilson [" +
        fmt("%.4f", s.nonpositive.lower) + ", " + fmt("%.4f", s.nonpositive.upper) + "]) |\n";
  md += "| fraction with mu < 2.0e-3 /kg (Routh bound) | " + fmt("%.4f", s.below_routh.fraction) +
        " (95 % Wilson [" + fmt("%.4f", s.below_routh.lower) + ", " +
        fmt("%.4f", s.below_routh.upper) + "]) |\n";
  md += "| mu range | [" + fmt("%.3g", s.min_mu_per_kg) + ", " + fmt("%.3g", s.max_mu_per_kg) +
        "] /kg |\n";
  md += "| median mu / (J_n A^-1 J_n^T) | " + fmt("%.3f", s.ratio_quantiles[4]) + " |\n";
  md += "| min inertia-weighted mobility | " + fmt("%.3g", s.min_weighted_per_kg) +
        " /kg (always > 0) |\n";
  md += "| slice (theta1, theta4, theta5, theta6) = (" + fmt("%.1f", m.options.theta1_rad * kDeg) +
        ", " + fmt("%.1f", m.options.theta4_rad * kDeg) + ", " +
        fmt("%.1f", m.options.theta5_rad * kDeg) + ", " + fmt("%.1f", m.options.theta6_rad * kDeg) +
        ") deg, " + std::to_string(m.options.grid) + "^2 cells | " +
        fmt("%.4f", m.nonpositive_fraction) + " of the (theta2, theta3) box has mu <= 0 |\n";
  md +=
      "\nFigure: `mobility_map.svg` (red: mu <= 0; orange: 0 < mu < 2.0e-3 /kg; light blue: "
      "mu below 0.2 J_n A^-1 J_n^T; blue: above; grey: Euler-singular or S J_c singular).\n";
  return md;
}

std::string slice_svg(const SliceMap& m) {
  const double left = 80, top = 50, size = 600;
  const double x0 = m.theta2_lower_rad * kDeg, x1 = m.theta2_upper_rad * kDeg;
  const double y0 = m.theta3_lower_rad * kDeg, y1 = m.theta3_upper_rad * kDeg;
  auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * size; };
  auto py = [&](double y) { return top + (y1 - y) / (y1 - y0) * size; };
  const int g = m.options.grid;
  const double cw = size / g;
  std::string s =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1060\" height=\"720\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"white\"/>\n<text x=\"80\" y=\"25\" font-size=\"15\">Normal mobility mu of the "
      "(S J_c)^+ DNL law, normal along z_E, slice (theta1, theta4, theta5, theta6) = (" +
      fmt("%.0f", m.options.theta1_rad * kDeg) + ", " + fmt("%.0f", m.options.theta4_rad * kDeg) +
      ", " + fmt("%.0f", m.options.theta5_rad * kDeg) + ", " +
      fmt("%.0f", m.options.theta6_rad * kDeg) + ") deg</text>\n";
  for (std::size_t k = 0; k < m.cells.size(); ++k) {
    const SliceCell& c = m.cells[k];
    const double x = left + static_cast<double>(k % static_cast<std::size_t>(g)) * cw;
    const double y = top + size - static_cast<double>(k / static_cast<std::size_t>(g) + 1) * cw;
    s += "<rect x=\"" + fmt("%.2f", x) + "\" y=\"" + fmt("%.2f", y) + "\" width=\"" +
         fmt("%.2f", cw + 0.05) + "\" height=\"" + fmt("%.2f", cw + 0.05) + "\" fill=\"" +
         cell_colour(c) + "\"/>\n";
  }
  s += "<rect x=\"" + fmt("%.0f", left) + "\" y=\"" + fmt("%.0f", top) + "\" width=\"" +
       fmt("%.0f", size) + "\" height=\"" + fmt("%.0f", size) +
       "\" fill=\"none\" stroke=\"black\"/>\n";
  for (double x = std::ceil(x0 / 45) * 45; x <= x1 + 1e-9; x += 45)
    s += "<text x=\"" + fmt("%.1f", px(x)) + "\" y=\"" + fmt("%.1f", top + size + 18) +
         "\" text-anchor=\"middle\">" + fmt("%g", x) + "</text>\n";
  for (double y = std::ceil(y0 / 45) * 45; y <= y1 + 1e-9; y += 45)
    s += "<text x=\"" + fmt("%.1f", left - 8) + "\" y=\"" + fmt("%.1f", py(y) + 4) +
         "\" text-anchor=\"end\">" + fmt("%g", y) + "</text>\n";
  s += "<text x=\"" + fmt("%.0f", left + size / 2) + "\" y=\"" + fmt("%.0f", top + size + 40) +
       "\" text-anchor=\"middle\">theta2 (deg)</text>\n";
  s += "<text transform=\"translate(" + fmt("%.0f", left - 50) + "," + fmt("%.0f", top + size / 2) +
       ") rotate(-90)\" text-anchor=\"middle\">theta3 (deg)</text>\n";
  const char* colours[] = {"#c0392b", "#f5b041", "#aed6f1", "#2e86c1", "#bbbbbb"};
  const char* labels[] = {"mu &lt;= 0 (force direction lost)", "0 &lt; mu &lt; 2.0e-3 /kg (Routh)",
                          "mu &lt; 0.2 J_n A^-1 J_n^T", "mu &gt;= 0.2 J_n A^-1 J_n^T",
                          "Euler- or S J_c-singular"};
  for (int i = 0; i < 5; ++i) {
    const double ly = 80 + 24 * i;
    s += "<rect x=\"720\" y=\"" + fmt("%.0f", ly - 10) + "\" width=\"24\" height=\"14\" fill=\"" +
         colours[i] + "\"/><text x=\"752\" y=\"" + fmt("%.0f", ly + 2) + "\">" + labels[i] +
         "</text>\n";
  }
  if (m.options.mark) {
    const double mx = px(m.options.mark->x() * kDeg), my = py(m.options.mark->y() * kDeg);
    s += "<path d=\"M" + fmt("%.1f", mx - 7) + "," + fmt("%.1f", my - 7) + "L" +
         fmt("%.1f", mx + 7) + "," + fmt("%.1f", my + 7) + "M" + fmt("%.1f", mx - 7) + "," +
         fmt("%.1f", my + 7) + "L" + fmt("%.1f", mx + 7) + "," + fmt("%.1f", my - 7) +
         "\" stroke=\"black\" stroke-width=\"2.5\"/>\n";
    s += "<text x=\"720\" y=\"244\">x: " + m.options.mark_label + "</text>\n";
  }
  s += "<text x=\"720\" y=\"220\">mu &lt;= 0 on " + fmt("%.1f", 100 * m.nonpositive_fraction) +
       " % of the evaluated cells</text>\n";
  s += "</svg>\n";
  return s;
}

std::string summary_text(const MapResults& r) {
  const SampleStudy& s = r.study;
  std::string t = "normal_mobility: " + std::to_string(s.evaluated) +
                  " random in-limit poses: mu <= 0 on " + fmt("%.4f", s.nonpositive.fraction) +
                  " (95 % [" + fmt("%.4f", s.nonpositive.lower) + ", " +
                  fmt("%.4f", s.nonpositive.upper) + "]), mu < 2.0e-3 /kg on " +
                  fmt("%.4f", s.below_routh.fraction) + "\n";
  t += "normal_mobility: slice: mu <= 0 on " + fmt("%.4f", r.slice.nonpositive_fraction) + " of " +
       std::to_string(r.slice.evaluated) + " cells\n";
  return t;
}

std::vector<std::filesystem::path> write_outputs(const MapResults& r,
                                                 const std::filesystem::path& out) {
  std::vector<std::filesystem::path> files = {out / "normal_mobility.json",
                                              out / "normal_mobility.md", out / "mobility_map.svg"};
  analysis::write_file(files[0], results_json(r));
  analysis::write_file(files[1], results_markdown(r));
  analysis::write_file(files[2], slice_svg(r.slice));
  return files;
}

std::string task_block_json(const SphereTaskParameters& p) {
  Scenario s = default_scenario(TaskKind::sphere);
  s.task = p;
  const json j = json::parse(scenario_to_json(s));
  return j["task"].dump(2);
}

std::string placement_json(const PlacementSearch& s, const SpherePathMobility& old_placement,
                           const SphereTaskParameters& old_task) {
  json j;
  j["format"] = kPlacementFormat;
  j["commit"] = PUMA_GIT_COMMIT;
  const PlacementCriteria& c = s.options.criteria;
  j["criteria"] = {{"min_sigma_min_J0E", c.reachability.min_sigma_min},
                   {"min_limit_margin_deg", c.reachability.min_limit_margin_rad * kDeg},
                   {"min_euler_sin_beta", c.reachability.min_euler_sin_beta},
                   {"min_mu_over_unconstrained", c.min_ratio},
                   {"min_mu_euclidean_per_kg", c.min_mu_per_kg},
                   {"objective",
                    "largest min(min mu / min_mu_euclidean_per_kg, min ratio / "
                    "min_mu_over_unconstrained) over the contact path"}};
  j["search"] = {{"candidates", s.options.candidates},
                 {"seed", s.options.seed},
                 {"screen_period_s", s.options.screen_period_s},
                 {"finalists", s.options.finalists},
                 {"screened_pass", s.screened_pass},
                 {"dense_pass", s.dense_pass}};
  j["found"] = s.found;
  if (s.found) {
    j["chosen"] = {{"candidate", s.best.index},
                   {"centre_0_m",
                    {s.best.placement.centre_0_m.x(), s.best.placement.centre_0_m.y(),
                     s.best.placement.centre_0_m.z()}},
                   {"radius_m", s.best.placement.radius_m},
                   {"u_start_deg", s.best.placement.u_start_rad * kDeg},
                   {"v_start_deg", s.best.placement.v_start_rad * kDeg},
                   {"margin", placement_margin(s.best.path, s.options.criteria)},
                   {"path", path_json(s.best.path)},
                   {"task", json::parse(task_block_json(s.task))}};
  }
  json top = json::array();
  for (const PlacementCandidate& f : s.top)
    top.push_back(
        {{"candidate", f.index},
         {"meets", f.meets},
         {"centre_0_m",
          {f.placement.centre_0_m.x(), f.placement.centre_0_m.y(), f.placement.centre_0_m.z()}},
         {"radius_m", f.placement.radius_m},
         {"u_start_deg", f.placement.u_start_rad * kDeg},
         {"v_start_deg", f.placement.v_start_rad * kDeg},
         {"min_mu_over_unconstrained", f.path.min_ratio},
         {"min_mu_euclidean_per_kg", f.path.min_mu_per_kg},
         {"margin", placement_margin(f.path, s.options.criteria)}});
  j["finalists"] = top;
  j["old_placement"] = {{"task", json::parse(task_block_json(old_task))},
                        {"path", path_json(old_placement)}};
  return j.dump(1) + "\n";
}

std::string placement_text(const PlacementSearch& s, const SpherePathMobility& old_placement) {
  auto line = [](const char* name, const SpherePathMobility& m) {
    const ReachabilityReport& r = m.reachability;
    return std::string(name) + ": reachable " + (r.reachable ? "yes" : "no") + ", sigma_min " +
           fmt("%.4f", r.min_sigma_min_J0E) + ", limit margin " +
           fmt("%.2f", r.min_limit_margin_rad * kDeg) + " deg (joint " +
           std::to_string(r.min_limit_margin_joint) + "), |sin beta| " +
           fmt("%.3f", r.min_euler_sin_beta) + "\n  contact path (" +
           std::to_string(m.contact_samples) + " samples): min mu " + fmt("%.4e", m.min_mu_per_kg) +
           " /kg at t = " + fmt("%.2f", m.min_mu_time_s) + " s, min mu / J_n A^-1 J_n^T " +
           fmt("%.4f", m.min_ratio) + " at t = " + fmt("%.2f", m.min_ratio_time_s) +
           " s, J_n A^-1 J_n^T in [" + fmt("%.4f", m.min_unconstrained_per_kg) + ", " +
           fmt("%.4f", m.max_unconstrained_per_kg) + "] /kg\n  contact point: mu " +
           fmt("%.4e", m.at_contact_point.euclidean_per_kg) + " /kg, weighted " +
           fmt("%.4e", m.at_contact_point.inertia_weighted_per_kg) + " /kg, J_n A^-1 J_n^T " +
           fmt("%.4f", m.at_contact_point.unconstrained_per_kg) + " /kg\n";
  };
  std::string t = line("old placement", old_placement);
  t += "search: " + std::to_string(s.options.candidates) + " candidates (seed " +
       std::to_string(s.options.seed) + "), " + std::to_string(s.screened_pass) +
       " pass at the screening period, " + std::to_string(s.dense_pass) + " of " +
       std::to_string(s.top.size()) + " finalists pass at 0.01 s\n";
  if (!s.found) return t + "no placement meets the criteria\n";
  const SpherePlacement& p = s.best.placement;
  t += "chosen (candidate " + std::to_string(s.best.index) + "): centre (" +
       fmt("%.2f", p.centre_0_m.x()) + ", " + fmt("%.2f", p.centre_0_m.y()) + ", " +
       fmt("%.2f", p.centre_0_m.z()) + ") m, radius " + fmt("%.2f", p.radius_m) + " m, u0 " +
       fmt("%.0f", p.u_start_rad * kDeg) + " deg, v0 " + fmt("%.0f", p.v_start_rad * kDeg) +
       " deg\n";
  t += line("chosen", s.best.path);
  t += "task block:\n" + task_block_json(s.task) + "\n";
  return t;
}

}  // namespace puma::normal_mobility
