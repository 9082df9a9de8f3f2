#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "json_arrays.hpp"
#include "markdown_table.hpp"
#include "output.hpp"
#include "puma560/model/build_info.hpp"
#include "puma560/output/number_format.hpp"
#include "puma560/scenario/scenario.hpp"

namespace puma::normal_mobility {

namespace {

using json = nlohmann::ordered_json;
using analysis::json_array;
constexpr double kDeg = 180 / std::numbers::pi;
constexpr const char* kFormat = "puma560-normal-mobility/1";
constexpr const char* kPlacementFormat = "puma560-sphere-placement/1";

json proportion(const Proportion& p) {
  return {{"count", p.k},
          {"of", p.n},
          {"fraction", p.fraction},
          {"wilson_95_lower", p.lower},
          {"wilson_95_upper", p.upper}};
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
           {{"q_rad", json_array(m.q_contact_rad)},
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
      significant(r.tool_length_m, 3) +
      " m. mu <= 0: the position loop cancels the force loop's push.\n\n";
  const auto wilson = [](const Proportion& p) {
    return fixed(p.fraction, 4) + " (95 % Wilson [" + fixed(p.lower, 4) + ", " + fixed(p.upper, 4) +
           "])";
  };
  analysis::MarkdownTable table({"quantity", "value"});
  table.add_row(
      {"random in-limit poses (seed " + std::to_string(s.options.seed) + ")",
       std::to_string(s.drawn) + " drawn, " + std::to_string(s.evaluated) + " evaluated"});
  table.add_row({"fraction with mu <= 0", wilson(s.nonpositive)});
  table.add_row({"fraction with mu < 2.0e-3 /kg (Routh bound)", wilson(s.below_routh)});
  table.add_row({"mu range", "[" + significant(s.min_mu_per_kg, 3) + ", " +
                                 significant(s.max_mu_per_kg, 3) + "] /kg"});
  table.add_row({"median mu / (J_n A^-1 J_n^T)", fixed(s.ratio_quantiles[4], 3)});
  table.add_row({"min inertia-weighted mobility",
                 significant(s.min_weighted_per_kg, 3) + " /kg (always > 0)"});
  table.add_row(
      {"slice (theta1, theta4, theta5, theta6) = (" + fixed(m.options.theta1_rad * kDeg, 1) + ", " +
           fixed(m.options.theta4_rad * kDeg, 1) + ", " + fixed(m.options.theta5_rad * kDeg, 1) +
           ", " + fixed(m.options.theta6_rad * kDeg, 1) + ") deg, " +
           std::to_string(m.options.grid) + "^2 cells",
       fixed(m.nonpositive_fraction, 4) + " of the (theta2, theta3) box has mu <= 0"});
  md += table.str();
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
      fixed(m.options.theta1_rad * kDeg, 0) + ", " + fixed(m.options.theta4_rad * kDeg, 0) + ", " +
      fixed(m.options.theta5_rad * kDeg, 0) + ", " + fixed(m.options.theta6_rad * kDeg, 0) +
      ") deg</text>\n";
  for (std::size_t k = 0; k < m.cells.size(); ++k) {
    const SliceCell& c = m.cells[k];
    const double x = left + static_cast<double>(k % static_cast<std::size_t>(g)) * cw;
    const double y = top + size - static_cast<double>(k / static_cast<std::size_t>(g) + 1) * cw;
    s += "<rect x=\"" + fixed(x, 2) + "\" y=\"" + fixed(y, 2) + "\" width=\"" +
         fixed(cw + 0.05, 2) + "\" height=\"" + fixed(cw + 0.05, 2) + "\" fill=\"" +
         cell_colour(c) + "\"/>\n";
  }
  s += "<rect x=\"" + fixed(left, 0) + "\" y=\"" + fixed(top, 0) + "\" width=\"" + fixed(size, 0) +
       "\" height=\"" + fixed(size, 0) + "\" fill=\"none\" stroke=\"black\"/>\n";
  for (double x = std::ceil(x0 / 45) * 45; x <= x1 + 1e-9; x += 45)
    s += "<text x=\"" + fixed(px(x), 1) + "\" y=\"" + fixed(top + size + 18, 1) +
         "\" text-anchor=\"middle\">" + significant(x, 6) + "</text>\n";
  for (double y = std::ceil(y0 / 45) * 45; y <= y1 + 1e-9; y += 45)
    s += "<text x=\"" + fixed(left - 8, 1) + "\" y=\"" + fixed(py(y) + 4, 1) +
         "\" text-anchor=\"end\">" + significant(y, 6) + "</text>\n";
  s += "<text x=\"" + fixed(left + size / 2, 0) + "\" y=\"" + fixed(top + size + 40, 0) +
       "\" text-anchor=\"middle\">theta2 (deg)</text>\n";
  s += "<text transform=\"translate(" + fixed(left - 50, 0) + "," + fixed(top + size / 2, 0) +
       ") rotate(-90)\" text-anchor=\"middle\">theta3 (deg)</text>\n";
  const char* colours[] = {"#c0392b", "#f5b041", "#aed6f1", "#2e86c1", "#bbbbbb"};
  const char* labels[] = {"mu &lt;= 0 (force direction lost)", "0 &lt; mu &lt; 2.0e-3 /kg (Routh)",
                          "mu &lt; 0.2 J_n A^-1 J_n^T", "mu &gt;= 0.2 J_n A^-1 J_n^T",
                          "Euler- or S J_c-singular"};
  for (int i = 0; i < 5; ++i) {
    const double ly = 80 + 24 * i;
    s += "<rect x=\"720\" y=\"" + fixed(ly - 10, 0) + "\" width=\"24\" height=\"14\" fill=\"" +
         colours[i] + "\"/><text x=\"752\" y=\"" + fixed(ly + 2, 0) + "\">" + labels[i] +
         "</text>\n";
  }
  if (m.options.mark) {
    const double mx = px(m.options.mark->x() * kDeg), my = py(m.options.mark->y() * kDeg);
    s += "<path d=\"M" + fixed(mx - 7, 1) + "," + fixed(my - 7, 1) + "L" + fixed(mx + 7, 1) + "," +
         fixed(my + 7, 1) + "M" + fixed(mx - 7, 1) + "," + fixed(my + 7, 1) + "L" +
         fixed(mx + 7, 1) + "," + fixed(my - 7, 1) + "\" stroke=\"black\" stroke-width=\"2.5\"/>\n";
    s += "<text x=\"720\" y=\"244\">x: " + m.options.mark_label + "</text>\n";
  }
  s += "<text x=\"720\" y=\"220\">mu &lt;= 0 on " + fixed(100 * m.nonpositive_fraction, 1) +
       " % of the evaluated cells</text>\n";
  s += "</svg>\n";
  return s;
}

std::string summary_text(const MapResults& r) {
  const SampleStudy& s = r.study;
  std::string t = "normal_mobility: " + std::to_string(s.evaluated) +
                  " random in-limit poses: mu <= 0 on " + fixed(s.nonpositive.fraction, 4) +
                  " (95 % [" + fixed(s.nonpositive.lower, 4) + ", " +
                  fixed(s.nonpositive.upper, 4) + "]), mu < 2.0e-3 /kg on " +
                  fixed(s.below_routh.fraction, 4) + "\n";
  t += "normal_mobility: slice: mu <= 0 on " + fixed(r.slice.nonpositive_fraction, 4) + " of " +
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
           fixed(r.min_sigma_min_J0E, 4) + ", limit margin " +
           fixed(r.min_limit_margin_rad * kDeg, 2) + " deg (joint " +
           std::to_string(r.min_limit_margin_joint) + "), |sin beta| " +
           fixed(r.min_euler_sin_beta, 3) + "\n  contact path (" +
           std::to_string(m.contact_samples) + " samples): min mu " +
           scientific(m.min_mu_per_kg, 4) + " /kg at t = " + fixed(m.min_mu_time_s, 2) +
           " s, min mu / J_n A^-1 J_n^T " + fixed(m.min_ratio, 4) +
           " at t = " + fixed(m.min_ratio_time_s, 2) + " s, J_n A^-1 J_n^T in [" +
           fixed(m.min_unconstrained_per_kg, 4) + ", " + fixed(m.max_unconstrained_per_kg, 4) +
           "] /kg\n  contact point: mu " + scientific(m.at_contact_point.euclidean_per_kg, 4) +
           " /kg, weighted " + scientific(m.at_contact_point.inertia_weighted_per_kg, 4) +
           " /kg, J_n A^-1 J_n^T " + fixed(m.at_contact_point.unconstrained_per_kg, 4) + " /kg\n";
  };
  std::string t = line("old placement", old_placement);
  t += "search: " + std::to_string(s.options.candidates) + " candidates (seed " +
       std::to_string(s.options.seed) + "), " + std::to_string(s.screened_pass) +
       " pass at the screening period, " + std::to_string(s.dense_pass) + " of " +
       std::to_string(s.top.size()) + " finalists pass at 0.01 s\n";
  if (!s.found) return t + "no placement meets the criteria\n";
  const SpherePlacement& p = s.best.placement;
  t += "chosen (candidate " + std::to_string(s.best.index) + "): centre (" +
       fixed(p.centre_0_m.x(), 2) + ", " + fixed(p.centre_0_m.y(), 2) + ", " +
       fixed(p.centre_0_m.z(), 2) + ") m, radius " + fixed(p.radius_m, 2) + " m, u0 " +
       fixed(p.u_start_rad * kDeg, 0) + " deg, v0 " + fixed(p.v_start_rad * kDeg, 0) + " deg\n";
  t += line("chosen", s.best.path);
  t += "task block:\n" + task_block_json(s.task) + "\n";
  return t;
}

}  // namespace puma::normal_mobility
