#include "ik_report.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "puma560/output/number_format.hpp"

namespace puma::ik_verify {

namespace {

using Json = nlohmann::ordered_json;

constexpr std::array<IkStatus, 5> kStatuses = {
    IkStatus::regular, IkStatus::singular, IkStatus::unreachable_shoulder,
    IkStatus::unreachable_elbow, IkStatus::outside_joint_limits};

double ratio(std::int64_t a, std::int64_t b) {
  return b > 0 ? static_cast<double>(a) / static_cast<double>(b) : 0.0;
}

Json categories(const std::array<std::int64_t, kCategoryCount>& c) {
  Json j = Json::object();
  for (int k = 0; k < kCategoryCount; ++k) j[to_string(static_cast<Category>(k))] = c[k];
  return j;
}

Json counts_json(const Counts& c, bool full) {
  Json j;
  j["poses"] = c.poses;
  j["poses_with_tool"] = c.with_tool;
  j["solutions"] = c.solutions;
  j["solution_counts"] = categories(c.category);
  if (full) {
    Json st = Json::object();
    for (std::size_t k = 0; k < kStatuses.size(); ++k) st[to_string(kStatuses[k])] = c.status[k];
    j["status_counts"] = st;
    Json lim = Json::object();
    for (int k = 0; k <= 8; ++k) lim[std::to_string(k)] = c.limited_count[k];
    lim["infinite"] = c.limited_count[9];
    j["within_limits_solution_counts"] = lim;
    j["within_limits_solutions"] = c.limited_solutions;
    j["generating_q_within_limits"] = c.q_within_limits;
  }
  j["wrong_solutions"] = {{"generic", c.wrong},
                          {"near_singular", c.wrong_near_singular},
                          {"poses_with_any", c.poses_with_wrong},
                          {"rate_per_solution", ratio(c.wrong, c.solutions)}};
  j["generating_q_not_recovered"] = {{"generic", c.not_recovered},
                                     {"near_singular", c.not_recovered_near_singular},
                                     {"rate_per_pose", ratio(c.not_recovered, c.poses)}};
  j["generating_q_not_recovered_within_limits"] = {
      {"generic", c.not_recovered_within_limits},
      {"at_limit_edge", c.not_recovered_at_limit_edge},
      {"near_singular", c.not_recovered_within_limits_near_singular}};
  j["duplicate_solutions"] = c.duplicate;
  j["impossible_counts"] = c.impossible_count;
  j["limit_filter_mismatches"] = c.limit_filter_mismatch;
  j["reported_residual_mismatches"] = c.reported_residual_mismatch;
  j["worst_residual"] = {{"position_m", c.worst_position_m},
                         {"rotation_rad", c.worst_rotation_rad},
                         {"pose", c.worst_residual},
                         {"pose_index", c.worst_index},
                         {"generic_pose", c.worst_residual_generic},
                         {"generic_pose_index", c.worst_generic_index}};
  if (full) j["worst_recovery_distance_generic_rad"] = c.worst_recovery_distance_generic_rad;
  Json n;
  n["poses"] = c.numeric_poses;
  n["solutions_found"] = c.numeric_solutions;
  n["within_limits_solutions_found"] = c.numeric_limited_solutions;
  if (full) {
    Json agree = Json::object();
    for (int a = 0; a < kCategoryCount; ++a) {
      Json row = Json::object();
      for (int b = 0; b < kCategoryCount; ++b)
        row[to_string(static_cast<Category>(b))] = c.agreement[a][b];
      agree[to_string(static_cast<Category>(a))] = row;
    }
    n["category_agreement_analytic_by_numeric"] = agree;
  }
  n["category_mismatches"] = {{"generic", c.category_mismatch},
                              {"near_singular", c.category_mismatch_near_singular}};
  n["missing_solutions"] = {{"generic", c.missing},
                            {"near_singular", c.missing_near_singular},
                            {"poses_generic", c.poses_with_missing},
                            {"rate_per_pose", ratio(c.poses_with_missing, c.numeric_poses)}};
  n["missing_within_limits"] = {
      {"generic", c.missing_within_limits},
      {"at_limit_edge", c.missing_within_limits_at_edge},
      {"near_singular", c.missing_within_limits_near_singular},
      {"poses_generic", c.poses_with_missing_within_limits},
      {"rate_per_pose", ratio(c.poses_with_missing_within_limits, c.numeric_poses)}};
  n["analytic_solutions_not_found_numerically"] = {{"solutions", c.not_found},
                                                   {"poses", c.poses_with_not_found}};
  j["numeric"] = n;
  return j;
}

// Appends ",field" (plain appends: GCC 12 warns falsely, -Wrestrict, on chains of
// const char* + std::string).
void field(std::string& s, const std::string& v) {
  s += ',';
  s += v;
}

std::string record_row(const char* group, const PoseRecord& r, double tool_length_m) {
  std::string s = group;
  field(s, std::to_string(r.pose.index));
  field(s, to_string(r.pose.set));
  field(s, r.pose.with_tool ? "1" : "0");
  field(s, round_trip(r.pose.with_tool ? tool_length_m : 0.0));
  field(s, round_trip(r.pose.offset));
  for (int j = 0; j < kDof; ++j) field(s, round_trip(r.pose.q_rad[j]));
  field(s, to_string(r.status));
  field(s, singularities_to_string(r.singularities));
  field(s, to_string(r.category));
  field(s, std::to_string(r.count));
  field(s, std::to_string(r.limited_count));
  field(s, r.numeric_checked ? to_string(r.numeric_category) : "");
  field(s, r.numeric_checked ? std::to_string(r.numeric_count) : "");
  field(s, r.numeric_checked ? std::to_string(r.numeric_limited_count) : "");
  field(s, round_trip(r.worst_position_m));
  field(s, round_trip(r.worst_rotation_rad));
  field(s, round_trip(r.recovery_distance_rad));
  field(s, round_trip(r.proximity));
  field(s, round_trip(r.pose_proximity));
  field(s, problems_to_string(r.problems));
  s += '\n';
  return s;
}

}  // namespace

std::string sweep_json(const SweepResult& r) {
  const SweepSettings& s = r.settings;
  Json j;
  j["format"] = "puma560-ik-verify/1";
  j["generator"] = {
      {"program", "analysis/ik_verify"}, {"version", PUMA_VERSION}, {"commit", PUMA_GIT_COMMIT}};
  j["model"] = r.model_origin;
  j["settings"] = {{"samples", s.samples},
                   {"seed", s.seed},
                   {"numeric_samples", r.all.numeric_poses},
                   {"tool_lengths_m", {0.0, s.tool_length_m}},
                   {"residual_tolerance", s.residual_tolerance},
                   {"match_tolerance_rad", s.match_tolerance_rad},
                   {"near_singular_threshold", s.near_singular_threshold},
                   {"limit_edge_rad", s.limit_edge_rad},
                   {"numeric_solver",
                    {{"method",
                      "multi-start Levenberg-Marquardt on [dp; log(R_d R^T)], DH-product FK and "
                      "geometric Jacobian"},
                     {"starts", s.numeric.starts},
                     {"max_iterations", s.numeric.max_iterations},
                     {"tolerance", s.numeric.tolerance},
                     {"cluster_tolerance_rad", s.numeric.cluster_tolerance_rad},
                     {"family_sigma_threshold", s.numeric.family_sigma_threshold},
                     {"family_probe_rad", s.numeric.family_probe_rad},
                     {"family_tolerance", s.numeric.family_tolerance}}}};
  j["notes"] = {
      "Categories count the analytic solutions without joint limits, modulo 2 pi: 8, 4, 2 or 0 "
      "distinct "
      "solutions, 'infinite' when some branch is a wrist family (sin theta5 = 0), 'other' for a "
      "count the PUMA 560 "
      "cannot have.",
      "Residuals are recomputed with the DH product (1.10) against the target, itself FK_DH(q) of "
      "the generating q.",
      "'near_singular' findings are at configurations within near_singular_threshold of a singular "
      "surface, where "
      "the analytic solver merges the two roots of a branch by design (IkOptions singular "
      "tolerances); 'generic' "
      "findings elsewhere are defects. The goal is zero generic wrong and zero generic missing "
      "solutions.",
      "The numeric cross-check runs on a subsample (numeric.poses of the poses, indices floor(k N "
      "/ M)): it is about "
      "a thousand times slower than the closed form. Throughput is in timing.json, not here, so "
      "that this file does "
      "not depend on the machine or on --threads."};
  j["analytic"] = counts_json(r.all, true);
  Json sets = Json::array();
  for (int k = 0; k < kPoseSetCount; ++k) {
    const PoseSet ps = static_cast<PoseSet>(k);
    Json e;
    e["name"] = to_string(ps);
    e["description"] = describe(ps);
    e["weight"] = set_weight(ps);
    e.update(counts_json(r.by_set[k], false));
    sets.push_back(e);
  }
  j["pose_sets"] = sets;
  j["worst_cases_csv"] = "worst_cases.csv";
  return j.dump(2) + "\n";
}

std::string worst_cases_csv(const SweepResult& r) {
  std::string s =
      "group,index,set,with_tool,tool_length_m,offset,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad,"
      "status,"
      "singularities,category,count,within_limits_count,numeric_category,numeric_count,numeric_"
      "within_limits_count,"
      "worst_position_error_m,worst_rotation_error_rad,recovery_distance_rad,singular_proximity,"
      "pose_singular_proximity,"
      "problems\n";
  for (const PoseRecord& p : r.problems)
    s += record_row((p.problems & kGenericDefects) ? "defect" : "finding", p,
                    r.settings.tool_length_m);
  for (const PoseRecord& p : r.worst)
    s += record_row("worst_residual", p, r.settings.tool_length_m);
  return s;
}

std::string timing_json(const SweepResult& r, int threads) {
  Json j;
  j["format"] = "puma560-ik-verify-timing/1";
  j["threads"] = threads;
  j["samples"] = r.settings.samples;
  j["analytic_seconds"] = r.analytic_seconds;
  j["analytic_poses_per_second"] =
      r.analytic_seconds > 0 ? r.settings.samples / r.analytic_seconds : 0.0;
  j["numeric_samples"] = r.all.numeric_poses;
  j["numeric_seconds"] = r.numeric_seconds;
  j["numeric_poses_per_second"] =
      r.numeric_seconds > 0 ? r.all.numeric_poses / r.numeric_seconds : 0.0;
  j["note"] =
      "analytic: pose generation, two analytic IK calls (with and without the limit filter) and "
      "the DH-product "
      "residual of every solution per pose; numeric: two multi-start searches (torus and limit "
      "box) per pose";
  return j.dump(2) + "\n";
}

std::string summary_text(const SweepResult& r, int threads) {
  const Counts& c = r.all;
  const SweepSettings& s = r.settings;
  std::string o;
  o += fmt::format("ik_verify: {} poses (seed {}), l6 = 0 and {:g} m; model {}\n", c.poses, s.seed,
                   s.tool_length_m, r.model_origin);
  o += "analytic solutions per pose (no limits):";
  for (int k = 0; k < kCategoryCount; ++k) {
    o += fmt::format("  {}: {}", to_string(static_cast<Category>(k)), c.category[k]);
  }
  o += "\n  inside the joint limits:";
  for (int k = 0; k <= 8; ++k) {
    o += fmt::format(" {}:{}", k, c.limited_count[k]);
  }
  o += fmt::format(" inf:{}\n", c.limited_count[9]);
  o += fmt::format("wrong solutions: {} generic of {} (rate {:.3g}), {} near-singular\n", c.wrong,
                   c.solutions, ratio(c.wrong, c.solutions), c.wrong_near_singular);
  o += fmt::format(
      "worst residual: {:.3g} (m or rad, pose {}); away from singularities {:.3g} (pose {})\n",
      c.worst_residual, c.worst_index, c.worst_residual_generic, c.worst_generic_index);
  o += fmt::format(
      "generating q not recovered: {} generic, {} near-singular; within limits: {} generic, {} at "
      "a limit edge, {} near-singular\n",
      c.not_recovered, c.not_recovered_near_singular, c.not_recovered_within_limits,
      c.not_recovered_at_limit_edge, c.not_recovered_within_limits_near_singular);
  o += fmt::format(
      "duplicates {}, impossible counts {}, limit-filter mismatches {}, misreported residuals {}\n",
      c.duplicate, c.impossible_count, c.limit_filter_mismatch, c.reported_residual_mismatch);
  o += fmt::format(
      "numeric cross-check on a subsample of {} poses (--numeric-samples; ~1000x slower than the "
      "closed form):\n",
      c.numeric_poses);
  o += fmt::format(
      "  missing solutions: {} generic in {} poses (rate {:.3g} per pose), {} near-singular\n  "
      "missing inside the limits: {} generic, {} at a limit edge, {} near-singular\n  category "
      "disagreements: {} generic, {} near-singular; analytic solutions the search missed: {}\n",
      c.missing, c.poses_with_missing, ratio(c.poses_with_missing, c.numeric_poses),
      c.missing_near_singular, c.missing_within_limits, c.missing_within_limits_at_edge,
      c.missing_within_limits_near_singular, c.category_mismatch, c.category_mismatch_near_singular,
      c.not_found);
  o +=
      "per set           poses      8      4      2      0    inf  wrong notrec  numeric missing\n";
  for (int k = 0; k < kPoseSetCount; ++k) {
    const Counts& x = r.by_set[k];
    o += fmt::format("  {:<17} {:>8} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>8} {:>7}\n",
                     to_string(static_cast<PoseSet>(k)), x.poses, x.category[3], x.category[2],
                     x.category[1], x.category[0], x.category[4], x.wrong, x.not_recovered,
                     x.numeric_poses, x.missing);
  }
  o += fmt::format(
      "throughput ({} threads): analytic {:.3g} poses/s ({:.2f} s), numeric {:.3g} poses/s ({:.2f} "
      "s)\n",
      threads, r.analytic_seconds > 0 ? c.poses / r.analytic_seconds : 0.0, r.analytic_seconds,
      r.numeric_seconds > 0 ? c.numeric_poses / r.numeric_seconds : 0.0, r.numeric_seconds);
  return o;
}

}  // namespace puma::ik_verify
