#include "report.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "json_arrays.hpp"
#include "output.hpp"
#include "puma560/output/number_format.hpp"
#include "svg_plots.hpp"

namespace puma::singularity_map {

namespace {

using json = nlohmann::ordered_json;
constexpr double kDeg = 180 / std::numbers::pi;

json pt(const Eigen::Vector2d& x) { return json::array({x.x(), x.y()}); }

using puma::analysis::json_array;
using puma::analysis::write_file;

}  // namespace

Verdicts verdicts(const MapResults& r) {
  Verdicts v;
  v.determinant_matches = r.determinant.worst_scaled < 1e-13;
  v.refinement_stable = true;
  for (const RefinementLevel& l : r.refinement)
    v.refinement_stable =
        v.refinement_stable && l.faces == r.arrangement.faces.size() &&
        l.max_area_change_rad2 <= l.area_error_bound_rad2 + r.curves.area_error_bound_rad2 + 1e-12;
  v.grid_agrees = r.grid_agrees;
  v.labels_constant = r.label_constancy.ik_failures == 0;
  for (std::size_t i = 0; i < r.labels.size(); ++i)
    v.labels_constant = v.labels_constant && r.labels[i].ik_found &&
                        r.labels[i].ik == r.labels[i].from_factors &&
                        r.label_constancy.mismatches[i] == 0;
  v.non_cuspidal = r.cuspidality.non_cuspidal() && r.cuspidality.generic > 0;
  return v;
}

namespace {

// One entry per face of the arrangement (an aspect of the arm in the joint box): its area, its
// labels (from the inverse kinematics and from the factor signs), the grid's cross-check and the
// aspects it makes with the wrist intervals.
json aspect_faces(const MapResults& r) {
  const Arrangement& a = r.arrangement;
  json faces = json::array();
  for (std::size_t i = 0; i < a.faces.size(); ++i) {
    const ArrangementFace& f = a.faces[i];
    const FaceLabel& l = r.labels[i];
    const GridMatch& g = r.grid_match[i];
    json wrist = json::array();
    for (std::size_t w = 0; w < r.wrist.size(); ++w)
      wrist.push_back({{"aspect", i * r.wrist.size() + w},
                       {"label", to_string(IkBranch{l.ik.shoulder, l.ik.elbow, r.wrist[w].wrist})},
                       {"poses_with_a_solution_here",
                        r.cuspidality.aspect_reached.empty()
                            ? 0
                            : r.cuspidality.aspect_reached[i * r.wrist.size() + w]}});
    std::string id = "A";
    id += std::to_string(i + 1);
    faces.push_back({{"id", id},
                     {"area_rad2", f.area_rad2},
                     {"area_deg2", f.area_rad2 * kDeg * kDeg},
                     {"fraction_of_box", f.area_rad2 / r.box.area()},
                     {"label", to_string(l.ik)},
                     {"label_from_factor_signs", to_string(l.from_factors)},
                     {"shoulder_factor_positive", (l.pattern & 1) != 0},
                     {"elbow_factor_positive", (l.pattern & 2) != 0},
                     {"interior_point_rad", pt(f.interior_point)},
                     {"centroid_rad", pt(f.centroid)},
                     {"boundary_vertices", f.outer.size()},
                     {"holes", f.holes.size()},
                     {"label_samples", r.label_constancy.samples[i]},
                     {"label_mismatches", r.label_constancy.mismatches[i]},
                     {"grid_area_rad2", g.region >= 0 ? r.grid.regions[g.region].area_rad2 : 0.0},
                     {"grid_area_difference_rad2", g.area_difference_rad2},
                     {"grid_area_allowed_rad2", g.allowed_rad2},
                     {"grid_match", g.ok},
                     {"aspects_with_wrist", wrist}});
  }
  return faces;
}

// The check that no generic pose has two solutions in one aspect.
json non_cuspidality(const CuspidalityCheck& c) {
  return {
      {"statement",
       "no generic pose has two inverse-kinematics solutions in one aspect (configurations counted "
       "modulo 2 pi)"},
      {"poses", c.poses},
      {"generic_poses", c.generic},
      {"in_limit_solutions_histogram", c.in_limit_solutions},
      {"poses_with_two_solutions_in_one_aspect", c.violations},
      {"max_solutions_in_one_aspect", c.max_in_one_aspect},
      {"first_violation_state_rad", json_array(c.first_violation_q)},
      {"generating_configuration_recovered", c.generating_recovered},
      {"solution_label_mismatches", c.label_mismatches},
      {"solutions_not_located", c.unlocated},
      {"solutions_with_second_theta6_alias_in_limits", c.theta6_double_cover},
      {"torus_generic_poses", c.torus_generic},
      {"torus_poses_with_8_solutions", c.torus_eight},
      {"torus_poses_with_two_solutions_in_one_sign_pattern", c.torus_violations},
      {"non_cuspidal", c.non_cuspidal()}};
}

}  // namespace

std::string results_json(const MapResults& r) {
  const Verdicts v = verdicts(r);
  json j;
  j["format"] = kFormat;
  j["commit"] = PUMA_GIT_COMMIT;
  j["model"] = r.model_origin;
  j["tool_length_m"] = r.tool_length_m;
  j["options"] = {{"samples", r.options.samples},
                  {"seed", r.options.seed},
                  {"grid", r.options.grid},
                  {"tolerance_rad", r.options.tolerance_rad}};
  j["units"] = "angles rad (areas rad^2; *_deg fields in degrees), lengths m, det J m^3";

  const DeterminantCheck& d = r.determinant;
  j["determinant"] = {
      {"closed_form", "det J = a2 (d4 c3 - a3 s3)(d4 s23 + a2 c2 + a3 c23) s5"},
      {"states", d.states},
      {"tool_lengths_m", d.tool_lengths_m},
      {"jacobians_per_state_and_tool", "tool and wrist point x base and tool frame"},
      {"comparisons", d.comparisons},
      {"worst_relative_mismatch", d.worst_relative},
      {"worst_relative_state_rad", json_array(d.worst_relative_q)},
      {"worst_relative_closed_form_m3", d.worst_relative_closed},
      {"worst_mismatch_over_hadamard_bound", d.worst_scaled},
      {"worst_scaled_state_rad", json_array(d.worst_scaled_q)},
      {"smallest_abs_det_sampled_m3", d.smallest_abs_closed}};

  j["joint_box"] = {{"theta2_rad", {r.box.theta2_min, r.box.theta2_max}},
                    {"theta3_rad", {r.box.theta3_min, r.box.theta3_max}},
                    {"theta2_deg", {r.box.theta2_min * kDeg, r.box.theta2_max * kDeg}},
                    {"theta3_deg", {r.box.theta3_min * kDeg, r.box.theta3_max * kDeg}},
                    {"area_rad2", r.box.area()}};

  json pieces = json::array();
  for (const CurvePiece& c : r.curves.pieces)
    pieces.push_back({{"kind", to_string(c.kind)},
                      {"branch", c.branch},
                      {"points", c.points.size()},
                      {"start_rad", pt(c.points.front())},
                      {"end_rad", pt(c.points.back())}});
  j["curves"] = {{"tolerance_rad", r.curves.tolerance_rad},
                 {"deviation_bound_rad", r.curves.deviation_bound_rad},
                 {"measured_midpoint_deviation_rad", r.curves.measured_deviation_rad},
                 {"area_error_bound_rad2", r.curves.area_error_bound_rad2},
                 {"segments", r.curves.segments},
                 {"pieces", pieces}};

  const Arrangement& a = r.arrangement;
  const json faces = aspect_faces(r);
  double area_sum = 0;
  for (const ArrangementFace& f : a.faces) area_sum += f.area_rad2;
  json refinement = json::array();
  for (const RefinementLevel& l : r.refinement)
    refinement.push_back({{"tolerance_rad", l.tolerance_rad},
                          {"deviation_bound_rad", l.deviation_bound_rad},
                          {"area_error_bound_rad2", l.area_error_bound_rad2},
                          {"curve_segments", l.curve_segments},
                          {"faces", l.faces},
                          {"areas_rad2", l.areas_rad2},
                          {"max_area_change_rad2", l.max_area_change_rad2}});
  j["arrangement"] = {{"library", "CGAL Arrangement_2, Arr_segment_traits_2, Epeck (exact)"},
                      {"input_segments", a.input_segments},
                      {"vertices", a.vertices},
                      {"edges", a.edges},
                      {"faces", a.faces.size()},
                      {"area_sum_rad2", area_sum},
                      {"refinement", refinement}};
  j["aspects"] = faces;

  json wrist = json::array();
  for (const WristInterval& w : r.wrist)
    wrist.push_back({{"theta5_rad", {w.theta5_min_rad, w.theta5_max_rad}},
                     {"theta5_deg", {w.theta5_min_rad * kDeg, w.theta5_max_rad * kDeg}},
                     {"wrist", w.wrist == Wrist::no_flip ? "no_flip" : "flip"}});
  j["wrist"] = {{"factor", "s5"}, {"intervals", wrist}};
  j["aspects_in_joint_space"] = r.aspects_6d();

  json regions = json::array();
  for (const GridRegion& g : r.grid.regions)
    regions.push_back({{"shoulder_factor_positive", (g.pattern & 1) != 0},
                       {"elbow_factor_positive", (g.pattern & 2) != 0},
                       {"cells", g.cells},
                       {"area_rad2", g.area_rad2},
                       {"area_tolerance_rad2", g.area_tolerance_rad2}});
  j["grid_check"] = {{"cells", {r.grid.n2, r.grid.n3}},
                     {"cell_area_rad2", r.grid.cell_area_rad2},
                     {"crossed_cells", r.grid.crossed_cells},
                     {"regions", r.grid.regions.size()},
                     {"agrees_with_arrangement", r.grid_agrees},
                     {"region_list", regions},
                     {"torus_regions_without_limits", r.torus_grid.regions.size()}};

  const LabelConstancy& lc = r.label_constancy;
  j["label_constancy"] = {{"samples", r.options.samples},
                          {"unlocated", lc.unlocated},
                          {"near_singular_skipped", lc.near_singular},
                          {"ik_failures", lc.ik_failures}};

  j["non_cuspidality"] = non_cuspidality(r.cuspidality);

  json surfaces = json::array();
  for (const SingularSurface& s : r.surfaces)
    surfaces.push_back({{"name", s.name},
                        {"shape", s.shape},
                        {"radius_m", s.radius_m},
                        {"within_joint_limits", s.within_limits},
                        {"file", s.name + ".off"},
                        {"vertices", s.mesh.vertices.size()},
                        {"triangles", s.mesh.triangles.size()},
                        {"max_vertex_deviation_m", s.max_deviation_m},
                        {"z_range_m", {s.z_min_m, s.z_max_m}}});
  j["cartesian_images"] = surfaces;
  j["verdicts"] = {{"determinant_matches", v.determinant_matches},
                   {"refinement_stable", v.refinement_stable},
                   {"grid_agrees", v.grid_agrees},
                   {"labels_constant", v.labels_constant},
                   {"non_cuspidal", v.non_cuspidal}};
  return j.dump(2) + "\n";
}

std::string curves_csv(const MapResults& r) {
  std::string s = "piece,kind,branch,theta2_rad,theta3_rad\n";
  for (std::size_t i = 0; i < r.curves.pieces.size(); ++i) {
    const CurvePiece& c = r.curves.pieces[i];
    for (const Eigen::Vector2d& x : c.points)
      s += std::to_string(i) + "," + to_string(c.kind) + "," + std::to_string(c.branch) + "," +
           significant(x.x(), 17) + "," + significant(x.y(), 17) + "\n";
  }
  return s;
}

std::string summary_text(const MapResults& r) {
  const Verdicts v = verdicts(r);
  const auto ok = [](bool b) { return b ? "yes" : "NO"; };
  std::string s;
  s += "singularity_map (" + std::string(kFormat) + ")  model " + r.model_origin + "\n";
  s += "(1) det J closed form vs numeric LU, " + std::to_string(r.determinant.comparisons) +
       " comparisons: worst relative " + significant(r.determinant.worst_relative, 3) +
       ", worst / Hadamard bound " + significant(r.determinant.worst_scaled, 3) + "  [" +
       ok(v.determinant_matches) + "]\n";
  s += "(2) box theta2 [" + fixed(r.box.theta2_min * kDeg, 0) + ", " +
       fixed(r.box.theta2_max * kDeg, 0) + "] deg x theta3 [" + fixed(r.box.theta3_min * kDeg, 0) +
       ", " + fixed(r.box.theta3_max * kDeg, 0) + "] deg, area " + fixed(r.box.area(), 4) +
       " rad^2; " + std::to_string(r.curves.pieces.size()) +
       " curve pieces, deviation <= " + significant(r.curves.deviation_bound_rad, 2) + " rad\n";
  s += "    arrangement: " + std::to_string(r.arrangement.faces.size()) + " faces (" +
       std::to_string(r.arrangement.vertices) + " vertices, " +
       std::to_string(r.arrangement.edges) + " edges); refinement stable [" +
       ok(v.refinement_stable) + "]; grid " + std::to_string(r.grid.n2) +
       "^2: " + std::to_string(r.grid.regions.size()) + " regions [" + ok(v.grid_agrees) +
       "]; torus grid: " + std::to_string(r.torus_grid.regions.size()) + " regions\n";
  s += "    aspect  label       area rad^2   deg^2     grid rad^2   label samples/mismatches\n";
  double sum = 0;
  for (std::size_t i = 0; i < r.arrangement.faces.size(); ++i) {
    const ArrangementFace& f = r.arrangement.faces[i];
    const GridMatch& g = r.grid_match[i];
    sum += f.area_rad2;
    s += fmt::format("    A{:<5} {:<11} {:<12.6f} {:<9.1f} {:<12.6f} {}/{}\n", i + 1,
                     to_string(r.labels[i].ik), f.area_rad2, f.area_rad2 * kDeg * kDeg,
                     g.region >= 0 ? r.grid.regions[g.region].area_rad2 : 0.0,
                     r.label_constancy.samples[i], r.label_constancy.mismatches[i]);
  }
  s += "    sum " + fixed(sum, 9) + " rad^2 (box " + fixed(r.box.area(), 9) +
       "); labels constant [" + ok(v.labels_constant) + "]\n";
  s += "    wrist factor s5 splits theta5 into " + std::to_string(r.wrist.size()) +
       " intervals: " + std::to_string(r.aspects_6d()) + " aspects in joint space\n";
  const CuspidalityCheck& c = r.cuspidality;
  s += "(3) non-cuspidal: " + std::to_string(c.generic) + " generic poses, max " +
       std::to_string(c.max_in_one_aspect) + " solution(s) per aspect, " +
       std::to_string(c.violations) + " violations; torus: " + std::to_string(c.torus_eight) + "/" +
       std::to_string(c.torus_generic) + " poses with 8 solutions, " +
       std::to_string(c.torus_violations) + " violations  [" + ok(v.non_cuspidal) + "]\n";
  s += "(4)";
  for (const SingularSurface& sf : r.surfaces)
    s += " " + sf.name + " R = " + fixed(sf.radius_m, 4) + " m" +
         (sf.within_limits ? "" : " (outside limits)") + ";";
  s += "\n";
  return s;
}

std::vector<std::filesystem::path> write_outputs(const MapResults& r,
                                                 const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir))
    throw std::runtime_error("cannot create the output folder " + dir.string());
  std::vector<std::filesystem::path> out;
  auto put = [&](const std::string& name, const std::string& text) {
    write_file(dir / name, text);
    out.push_back(dir / name);
  };
  put("singularity_map.json", results_json(r));
  put("curves.csv", curves_csv(r));
  put("aspect_map.svg", aspect_map_svg(r.box, r.curves, r.arrangement.faces, r.labels));
  put("cartesian_section.svg", cartesian_section_svg(r.surfaces));
  for (const SingularSurface& s : r.surfaces)
    put(s.name + ".off",
        to_off(s.mesh,
               {"puma560 singularity_map: " + s.name + ", wrist-centre positions (m), frame 0",
                s.shape + " radius " + significant(s.radius_m, 9) + " m" +
                    (s.within_limits ? ", image of the joint limits"
                                     : ", whole torus (outside the joint limits)")}));
  return out;
}

}  // namespace puma::singularity_map
