#include "report.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "json_arrays.hpp"
#include "json_fields.hpp"
#include "puma560/model/model.hpp"  // PUMA_VERSION, PUMA_GIT_COMMIT
#include "puma560/output/number_format.hpp"

namespace puma::workspace {

// workspace.json's "options": the settings that change the results (not --threads or the mesh
// export; the tool length is in "model").
PUMA_JSON_FIELDS(Options, samples, levels, seed, alpha_3d_m, alpha_2d_m, heights_m, orientations,
                 dexterity_positions, map_cell_m, reference_intervals)

namespace {

using analysis::json_array;
using nlohmann::json;

json optional_number(const std::optional<double>& x) { return x ? json(*x) : json(nullptr); }

json levels_json(const std::vector<Level>& levels, const std::string& unit) {
  json a = json::array();
  for (const Level& l : levels)
    a.push_back({{"samples", l.samples},
                 {"points", l.points},
                 {"alpha_shape_" + unit, l.value},
                 {"convex_hull_" + unit, l.hull},
                 {"relative_change", l.relative_change},
                 {"relative_error", optional_number(l.relative_error)}});
  return a;
}

json study_json(const Study& s) {
  const std::string unit = s.unit == "m^3" ? "volume_m3" : "area_m2";
  json j = {{"name", s.name},
            {"description", s.description},
            {"alpha_m", s.alpha_m},
            {"reference_" + unit, optional_number(s.reference)},
            {"reference_method", s.reference_method},
            {"levels", levels_json(s.levels, unit)}};
  if (s.monte_carlo)
    j["monte_carlo"] = {{unit, *s.monte_carlo},
                        {"standard_error", s.monte_carlo_stderr},
                        {"candidates", s.levels.empty() ? 0 : s.levels.back().samples}};
  return j;
}

json map_json(const Map& m) {
  std::size_t reachable = 0;
  double lo = INFINITY, hi = -INFINITY;
  for (const double v : m.value) {
    if (std::isnan(v)) continue;
    ++reachable;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {{"x0_m", m.x0_m},
          {"z0_m", m.z0_m},
          {"cell_m", m.cell_m},
          {"nx", m.nx},
          {"nz", m.nz},
          {"reachable_cells", reachable},
          {"min", reachable ? json(lo) : json(nullptr)},
          {"max", reachable ? json(hi) : json(nullptr)}};
}

}  // namespace

std::string result_json(const Result& r, const KinematicParameters& p,
                        const std::vector<std::string>& files) {
  const Options& o = r.options;
  const Annulus a = planar_wrist_annulus(p);
  json j;
  j["format"] = kFormat;
  j["program"] = {{"name", "workspace"}, {"version", PUMA_VERSION}, {"commit", PUMA_GIT_COMMIT}};
  j["model"] = {{"a2_m", p.a2_m},
                {"a3_m", p.a3_m},
                {"d2_m", p.d2_m},
                {"d3_m", p.d3_m},
                {"d4_m", p.d4_m},
                {"shoulder_offset_m", p.shoulder_offset_m()},
                {"tool_length_m", o.tool_length_m},
                {"lower_limits_rad", json_array<json>(p.lower_limit_rad)},
                {"upper_limits_rad", json_array<json>(p.upper_limit_rad)}};
  j["options"] = o;
  j["planar_wrist_annulus"] = {{"inner_radius_m", a.inner_m},
                               {"outer_radius_m", a.outer_m},
                               {"area_m2", a.area_m2()},
                               {"free_arm_volume_m3", free_arm_wrist_volume(p)}};
  json solids = json::array();
  for (const Solid& s : r.solids) {
    json x = study_json(s.study);
    x["finest"] = {{"boundary_area_m2", s.finest.boundary_area_m2},
                   {"interior_cells", s.finest.interior_cells},
                   {"boundary_triangles", s.finest.boundary.triangles.size()},
                   {"hull_triangles", s.finest.hull.triangles.size()}};
    solids.push_back(x);
  }
  j["solids"] = solids;
  json sections = json::array();
  for (const Section& s : r.sections) {
    json x = study_json(s.study);
    x["plane"] = s.plane;
    x["axes"] = {s.axes[0], s.axes[1]};
    x["boundary_edges"] = s.boundary.size();
    if (s.annulus)
      x["analytic_boundary"] = {{"inner_radius_m", s.annulus->inner_m},
                                {"outer_radius_m", s.annulus->outer_m}};
    if (s.min_radius_m) x["sample_radius_m"] = {{"min", *s.min_radius_m}, {"max", *s.max_radius_m}};
    sections.push_back(x);
  }
  j["sections"] = sections;
  const Dexterity& d = r.dexterity;
  json dex = {
      {"definition",
       "a position is dexterous when each of the first K test orientations (uniform random "
       "rotations) has an IK solution inside all six joint limits"},
      {"orientations", d.orientations},
      {"positions", d.positions},
      {"positions_from", "tool points (and wrist centres) of q uniform in the joint limits"}};
  json rows = json::array();
  for (std::size_t k = 0; k < d.tested.size(); ++k)
    rows.push_back({{"orientations_tested", d.tested[k]},
                    {"dexterous_fraction_tool", d.fraction_tool[k]},
                    {"dexterous_fraction_l6_0", d.fraction_wrist[k]}});
  dex["fractions"] = rows;
  dex["arm_plane_map"] = map_json(d.map);
  dex["arm_plane_map"]["value"] =
      "fraction of the K orientations reachable at the tool point (x0, d2 + d3, z0)";
  dex["arm_plane_map"]["dexterous_cells"] = d.map_dexterous_cells;
  dex["arm_plane_map"]["reachable_cells"] = d.map_reachable_cells;
  if (d.exact_fraction_wrist) {
    dex["exact_wrist_test"] = {{"definition",
                                "l6 = 0: every orientation is reachable iff dist(0, conv{z4 axes "
                                "of the arm solutions}) <= "
                                "-cos(theta5_max) (analysis/workspace/reachability.hpp)"},
                               {"dexterous_fraction_l6_0", *d.exact_fraction_wrist},
                               {"max_margin", d.exact_max_margin}};
    dex["exact_wrist_test"]["arm_plane_map"] = map_json(d.margin_map);
    dex["exact_wrist_test"]["arm_plane_map"]["value"] =
        "margin -cos(theta5_max) - dist(0, conv{z4}) at the wrist centre (x0, d2 + d3, z0); "
        "dexterous iff >= 0";
    dex["exact_wrist_test"]["arm_plane_map"]["dexterous_cells"] = d.margin_map_dexterous_cells;
  }
  j["dexterity"] = dex;
  const Singularity& s = r.singularity;
  json sing = {{"measure",
                "sigma_min of J_0W (wrist point, base frame), lib/puma560/kinematics "
                "singular_value_measures"},
               {"samples", s.samples}};
  json qs = json::array(), below = json::array();
  for (const auto& [q, v] : s.quantiles) qs.push_back({{"quantile", q}, {"sigma_min", v}});
  for (const auto& [t, f] : s.below) below.push_back({{"threshold", t}, {"fraction_below", f}});
  sing["quantiles"] = qs;
  sing["fraction_below"] = below;
  sing["arm_plane_map"] = map_json(s.map);
  sing["arm_plane_map"]["value"] =
      "max over the IK solutions (joints 1-3 in the limits) reaching the wrist centre (x0, d2 + "
      "d3, z0) of sigma_min "
      "at (q1, q2, q3, 0, pi/2, 0)";
  j["singularity"] = sing;
  j["files"] = files;
  return j.dump(2) + "\n";
}

std::string convergence_csv(const Result& r) {
  std::ostringstream out;
  out << "study,unit,level,samples,points,alpha_shape,convex_hull,relative_change,relative_error,"
         "reference\n";
  auto rows = [&](const Study& s) {
    for (std::size_t k = 0; k < s.levels.size(); ++k) {
      const Level& l = s.levels[k];
      out << s.name << ',' << s.unit << ',' << k << ',' << l.samples << ',' << l.points << ','
          << round_trip(l.value) << ',' << round_trip(l.hull) << ','
          << round_trip(l.relative_change) << ',';
      if (l.relative_error) out << round_trip(*l.relative_error);
      out << ',';
      if (s.reference) out << round_trip(*s.reference);
      out << '\n';
    }
  };
  for (const Solid& s : r.solids) rows(s.study);
  for (const Section& s : r.sections) rows(s.study);
  return out.str();
}

namespace {

// The vertex and face lines, the same in OFF and in ASCII PLY: "x y z", then "3 i j k".
void mesh_body(std::ostream& out, const TriangleMesh& m) {
  for (const Eigen::Vector3d& v : m.vertices)
    out << round_trip(v.x()) << ' ' << round_trip(v.y()) << ' ' << round_trip(v.z()) << '\n';
  for (const auto& t : m.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
}

}  // namespace

std::string mesh_off(const TriangleMesh& m) {
  std::ostringstream out;
  out << "OFF\n" << m.vertices.size() << ' ' << m.triangles.size() << " 0\n";
  mesh_body(out, m);
  return out.str();
}

std::string mesh_ply(const TriangleMesh& m) {
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\ncomment puma560 workspace boundary, metres, base frame 0\n"
      << "element vertex " << m.vertices.size()
      << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element face " << m.triangles.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  mesh_body(out, m);
  return out.str();
}

std::string summary_text(const Result& r) {
  std::ostringstream out;
  auto level_line = [&](const Study& s) {
    out << "  " << s.name << " (alpha " << significant(s.alpha_m, 3) << " m)";
    if (s.reference) out << "  reference " << significant(*s.reference, 6) << ' ' << s.unit;
    if (s.monte_carlo)
      out << "  Monte Carlo " << significant(*s.monte_carlo, 5) << " +- "
          << significant(s.monte_carlo_stderr, 2);
    out << '\n';
    for (const Level& l : s.levels) {
      out << "    N " << fmt::format("{:>9.0f}", static_cast<double>(l.samples)) << "  alpha "
          << significant(l.value, 6) << "  hull " << significant(l.hull, 6) << "  change "
          << fmt::format("{:+.2e}", l.relative_change);
      if (l.relative_error) out << "  vs ref " << fmt::format("{:+.2e}", *l.relative_error);
      out << '\n';
    }
  };
  out << "workspace: volumes (m^3), alpha shape and convex hull at N, 4N, 16N ...\n";
  for (const Solid& s : r.solids) level_line(s.study);
  out << "sections: areas (m^2)\n";
  for (const Section& s : r.sections) {
    level_line(s.study);
    if (s.min_radius_m && s.annulus)
      out << "    sample radii [" << significant(*s.min_radius_m, 6) << ", "
          << significant(*s.max_radius_m, 6) << "] m vs annulus ["
          << significant(s.annulus->inner_m, 6) << ", " << significant(s.annulus->outer_m, 6)
          << "] m\n";
  }
  const Dexterity& d = r.dexterity;
  out << "dexterous fraction of " << d.positions << " sampled positions (K orientations tested):";
  for (std::size_t k = 0; k < d.tested.size(); ++k)
    out << "  K=" << d.tested[k] << ": tool " << fixed(d.fraction_tool[k], 4) << ", l6=0 "
        << fixed(d.fraction_wrist[k], 4);
  out << "\n  arm-plane map (tool): " << d.map_dexterous_cells << " of " << d.map_reachable_cells
      << " reachable cells dexterous\n";
  if (d.exact_fraction_wrist)
    out << "  exact test, l6 = 0: dexterous fraction " << fixed(*d.exact_fraction_wrist, 4)
        << ", largest margin " << fmt::format("{:+.3f}", d.exact_max_margin)
        << " (>= 0 is dexterous), " << d.margin_map_dexterous_cells
        << " dexterous arm-plane cells\n";
  const Singularity& s = r.singularity;
  out << "sigma_min(J_0W) over " << s.samples << " random q:";
  for (const auto& [q, v] : s.quantiles)
    out << "  q" << significant(q, 6) << " " << significant(v, 3);
  out << "\n ";
  for (const auto& [t, f] : s.below) out << "  below " << significant(t, 6) << ": " << fixed(f, 4);
  out << '\n';
  return out.str();
}

}  // namespace puma::workspace
