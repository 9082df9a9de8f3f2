// `puma verify` and `puma report`: the checks pass on the embedded model, fail on a wrong
// one, and the summary files are complete and deterministic.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "run_puma.hpp"

namespace puma_cli_test {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kKinematicsCheckIds = {
    "model_data",     "fk_closed_vs_dh",       "ik_round_trip",
    "jacobian_vs_fd", "det_closed_vs_numeric", "hand_values_qz"};
const std::vector<std::string> kDynamicsCheckIds = {
    "dyn_inertia_spd",     "dyn_rne_decomposition",   "dyn_inertia_derivative",
    "dyn_skew_symmetry",   "dyn_factorised_coriolis", "dyn_regressor",
    "dyn_forward_inverse", "dyn_energy_conservation"};
const std::vector<std::string> kCheckIds = [] {
  std::vector<std::string> all = kKinematicsCheckIds;
  all.insert(all.end(), kDynamicsCheckIds.begin(), kDynamicsCheckIds.end());
  return all;
}();

// value <= threshold, or >= for the checks whose value is a margin (min eigenvalue).
bool within_threshold(const nlohmann::json& c) {
  const double v = c["value"].get<double>(), t = c["threshold"].get<double>();
  return c["comparison"] == ">=" ? v >= t : v <= t;
}

const nlohmann::json& check(const nlohmann::json& summary, const std::string& id) {
  for (const auto& c : summary["checks"])
    if (c["id"] == id) return c;
  throw std::runtime_error("no check " + id);
}

TEST(VerifyCommand, PassesOnTheEmbeddedModelAndWritesSummaryAndReport) {
  const TempDir dir;
  const fs::path out = dir.path() / "run";
  const Outcome r =
      run_puma({"verify", "--samples", "200", "--seed", "3", "--json", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json s = r.json();
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "summary.json")), s);
  EXPECT_EQ(slurp(out / "summary.json"), r.out);  // the same bytes
  ASSERT_EQ(s["checks"].size(), kCheckIds.size());
  for (std::size_t i = 0; i < kCheckIds.size(); ++i) {
    const auto& c = s["checks"][i];
    EXPECT_EQ(c["id"], kCheckIds[i]);
    EXPECT_TRUE(c["pass"].get<bool>()) << c.dump(2);
    ASSERT_TRUE(c["comparison"] == "<=" || c["comparison"] == ">=") << c.dump(2);
    EXPECT_TRUE(within_threshold(c)) << c.dump(2);
  }
  EXPECT_TRUE(s["all_pass"].get<bool>());
  EXPECT_EQ(s["settings"]["samples"], 200);
  EXPECT_EQ(s["settings"]["seed"], 3);
  const std::string md = slurp(out / "report.md");
  for (const std::string& id : kCheckIds)
    EXPECT_NE(md.find("`" + id + "`"), std::string::npos) << id;
  EXPECT_TRUE(contains(md, "all 14 checks passed"));
}

TEST(VerifyCommand, SummaryCarriesTheNumbersOfEachCheck) {
  const Outcome r = run_puma({"verify", "--samples", "100", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = r.json();
  const auto& ik = check(s, "ik_round_trip")["details"];
  EXPECT_EQ(ik["poses"], 100);
  EXPECT_EQ(ik["generating_q_found"], 100);
  int total = 0;
  for (const auto& [n, k] : ik["poses_by_solution_count"].items()) total += k.get<int>();
  EXPECT_EQ(total, 100);
  EXPECT_LE(ik["worst_residual"].get<double>(), 1e-9);
  const auto& hand = check(s, "hand_values_qz")["details"];
  const std::vector<double> w = numbers(hand["wrist_centre"]);
  EXPECT_NEAR(w[0], 0.4115, 1e-12);
  EXPECT_NEAR(w[1], 0.1501, 1e-12);
  EXPECT_NEAR(w[2], 0.4331, 1e-12);
  EXPECT_LE(check(s, "jacobian_vs_fd")["details"]["max_abs_deviation"].get<double>(), 1e-6);
  EXPECT_EQ(check(s, "fk_closed_vs_dh")["threshold"].get<double>(), 1e-9);
  EXPECT_EQ(check(s, "ik_round_trip")["threshold"].get<double>(), 1e-9);
  EXPECT_EQ(check(s, "jacobian_vs_fd")["threshold"].get<double>(), 1e-6);
}

TEST(VerifyCommand, DynamicsChecksReportTheirWorstValuesAndThresholds) {
  const Outcome r = run_puma({"verify", "--samples", "120", "--seed", "5", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = r.json();
  EXPECT_EQ(s["settings"]["dynamics"]["states"], 120);
  for (const std::string& id : kDynamicsCheckIds) {
    const nlohmann::json& c = check(s, id);
    EXPECT_TRUE(c["pass"].get<bool>()) << c.dump(2);
    EXPECT_TRUE(c["value"].is_number()) << id;
    if (id != "dyn_energy_conservation") {
      EXPECT_EQ(c["details"]["states"], 120) << id;
    }
  }
  // The documented thresholds.
  const std::map<std::string, double> thresholds = {
      {"dyn_inertia_spd", 1e-6},          {"dyn_rne_decomposition", 1e-10},
      {"dyn_inertia_derivative", 1e-6},   {"dyn_skew_symmetry", 1e-10},
      {"dyn_factorised_coriolis", 1e-10}, {"dyn_regressor", 1e-10},
      {"dyn_forward_inverse", 1e-9},      {"dyn_energy_conservation", 1e-8}};
  for (const auto& [id, t] : thresholds) EXPECT_EQ(check(s, id)["threshold"].get<double>(), t);
  // A(q) positive definite: the value is the smallest eigenvalue, which must stay above
  // the threshold; without the motor inertias it is that of the wrist links alone.
  const nlohmann::json& spd = check(s, "dyn_inertia_spd");
  EXPECT_EQ(spd["comparison"], ">=");
  EXPECT_EQ(spd["value"].get<double>(),
            std::min(spd["details"]["min_eigenvalue_with_motor_inertia"].get<double>(),
                     spd["details"]["min_eigenvalue_without_motor_inertia"].get<double>()));
  EXPECT_GT(spd["details"]["min_eigenvalue_with_motor_inertia"].get<double>(),
            spd["details"]["min_eigenvalue_without_motor_inertia"].get<double>());
  EXPECT_EQ(spd["details"]["cholesky_failures"], 0);
  for (const std::string& id : kDynamicsCheckIds)
    if (id != "dyn_inertia_spd") {
      EXPECT_EQ(check(s, id)["comparison"], "<=") << id;
    }
  // The skew-symmetry check also bounds the finite-difference variant.
  const nlohmann::json& skew = check(s, "dyn_skew_symmetry")["details"];
  EXPECT_LE(skew["max_quadratic_form_finite_difference_A_dot"].get<double>(), 1e-6);
  EXPECT_LE(skew["max_abs_N_plus_Nt"].get<double>(), 1e-10);
  // The energy run: RK4, 1e-4 s, 0.5 s, no friction, and the motion is not trivial.
  const nlohmann::json& energy = check(s, "dyn_energy_conservation")["details"];
  EXPECT_EQ(energy["step_s"].get<double>(), 1e-4);
  EXPECT_EQ(energy["duration_s"].get<double>(), 0.5);
  EXPECT_EQ(energy["steps"], 5000);
  EXPECT_EQ(energy["steps_done"], 5000);
  EXPECT_FALSE(energy["aborted"].get<bool>());
  EXPECT_GT(energy["max_kinetic_energy_J"].get<double>(),
            2 * energy["min_kinetic_energy_J"].get<double>());
  EXPECT_NE(energy["final_q_rad"], energy["q0_rad"]);
  EXPECT_LE(energy["max_abs_energy_drift_J"].get<double>(),
            1e-8 * energy["max_kinetic_energy_J"].get<double>());
  // The energy run does not depend on the seed or the sample count.
  const Outcome other = run_puma({"verify", "--samples", "7", "--seed", "99", "--json"});
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_EQ(check(other.json(), "dyn_energy_conservation"), check(s, "dyn_energy_conservation"));
}

TEST(VerifyCommand, DynamicsUseAtMost2000States) {
  const Outcome r = run_puma({"verify", "--samples", "2300", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = r.json();
  EXPECT_EQ(s["settings"]["dynamics"]["states"], 2000);
  EXPECT_EQ(check(s, "dyn_regressor")["details"]["states"], 2000);
  EXPECT_EQ(check(s, "ik_round_trip")["details"]["poses"], 2300);
}

// A wrist whose last link has no inertia about its own axis and no motor inertia: A(q) is
// singular, and the checks that need A^-1 say so instead of crashing.
TEST(VerifyCommand, SingularInertiaFailsTheDynamicsChecksWithExitOne) {
  const TempDir dir;
  nlohmann::json m = model_file_json();
  m["joints"][5]["link"]["inertia_com_kg_m2"] = {{"xx", 0}, {"yy", 0}, {"zz", 0},
                                                 {"xy", 0}, {"xz", 0}, {"yz", 0}};
  m["joints"][5]["motor"]["inertia_kg_m2"] = 0;
  const std::string model = dir.write("singular.json", m.dump(2));
  const Outcome r = run_puma({"verify", "--samples", "40", "--model", model, "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json s = r.json();
  EXPECT_FALSE(s["all_pass"].get<bool>());
  const nlohmann::json& spd = check(s, "dyn_inertia_spd");
  EXPECT_FALSE(spd["pass"].get<bool>());
  EXPECT_LT(spd["value"].get<double>(), 1e-12);
  EXPECT_FALSE(check(s, "dyn_forward_inverse")["pass"].get<bool>());
  EXPECT_GT(check(s, "dyn_forward_inverse")["details"]["states_where_A_is_not_positive_definite"]
                .get<int>(),
            0);
  EXPECT_FALSE(check(s, "dyn_energy_conservation")["pass"].get<bool>());
  EXPECT_TRUE(check(s, "dyn_energy_conservation")["details"]["aborted"].get<bool>());
  // The identities that do not invert A still hold, and so does the kinematics.
  for (const char* id : {"dyn_rne_decomposition", "dyn_factorised_coriolis", "dyn_regressor",
                         "dyn_skew_symmetry", "ik_round_trip"})
    EXPECT_TRUE(check(s, id)["pass"].get<bool>()) << id;
  const Outcome table = run_puma({"verify", "--samples", "40", "--model", model});
  EXPECT_EQ(table.exit_code, 1);
  EXPECT_TRUE(contains(table.out, "3 of 14 checks FAILED"));
}

TEST(VerifyCommand, SameSeedGivesIdenticalOutputAndAnotherSeedDoesNot) {
  const Outcome a = run_puma({"verify", "--samples", "50", "--seed", "9", "--json"});
  const Outcome b = run_puma({"verify", "--samples", "50", "--seed", "9", "--json"});
  const Outcome c = run_puma({"verify", "--samples", "50", "--seed", "10", "--json"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
}

TEST(VerifyCommand, WrongGeometryFailsTheChecksWithExitOne) {
  const TempDir dir;
  nlohmann::json m = model_file_json();
  m["joints"][3]["dh"]["d_m"] = 0.4332;  // a valid model, but not the PUMA 560 of the SPEC
  const std::string model = dir.write("d4.json", m.dump(2));
  const Outcome r = run_puma({"verify", "--samples", "20", "--model", model, "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json s = r.json();
  EXPECT_FALSE(s["all_pass"].get<bool>());
  EXPECT_FALSE(check(s, "model_data")["pass"].get<bool>());
  EXPECT_EQ(check(s, "model_data")["details"]["worst_dh_entry"], "joints[3].dh.d_m");
  EXPECT_FALSE(check(s, "hand_values_qz")["pass"].get<bool>());
  EXPECT_TRUE(check(s, "ik_round_trip")["pass"].get<bool>());  // the algorithms still agree
  const Outcome table = run_puma({"verify", "--samples", "20", "--model", model});
  EXPECT_EQ(table.exit_code, 1);
  EXPECT_TRUE(contains(table.out, "FAIL"));
}

TEST(VerifyCommand, TableFitsOneScreen) {
  const Outcome r = run_puma({"verify", "--samples", "100"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int lines = 0;
  for (char ch : r.out) lines += ch == '\n';
  EXPECT_LE(lines, 40) << r.out;
  for (const std::string& id : kCheckIds) EXPECT_NE(r.out.find(id), std::string::npos) << id;
  EXPECT_TRUE(contains(r.out, "all 14 checks passed"));
  EXPECT_TRUE(contains(r.out, ">= 1.000e-06"));  // the SPD margin
}

TEST(VerifyCommand, BadSampleCountOrSeedIsBadUsage) {
  for (const char* n : {"0", "-5", "abc", "1.5", "", "99999999999"}) {
    const Outcome r = run_puma({"verify", "--samples", n});
    EXPECT_EQ(r.exit_code, 2) << n;
    EXPECT_TRUE(contains(r.err, "--samples"));
  }
  EXPECT_EQ(run_puma({"verify", "--seed", "-1"}).exit_code, 2);
}

TEST(VerifyCommand, UnwritableOutDirectoryIsBadInput) {
  const TempDir dir;
  const std::string file = dir.write("a_file", "x");
  const Outcome r = run_puma({"verify", "--samples", "5", "--out", file + "/sub"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--out"));
}

// `puma report` (the main job) on a subset of its steps; the whole job with --quick and its
// HTML in Chromium is cli.report_html (tests/cli/report_html_test.sh).
TEST(ReportCommand, WritesItsStepsAndDocumentsUnderReportsLatestOfTheCurrentDirectory) {
  const TempDir dir;
  const Outcome r =
      run_puma({"report", "--only", "verify,check_dh", "--quick", "--quiet"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const fs::path latest = dir.path() / "reports" / "latest";
  for (const char* f :
       {"summary.json", "timing.json", "report.md", "index.html", "verify/summary.json",
        "verify/report.md", "check_dh/check_dh.json", "check_dh/check_dh.md"})
    EXPECT_TRUE(fs::exists(latest / f)) << f;
  const nlohmann::json s = nlohmann::json::parse(slurp(latest / "summary.json"));
  EXPECT_EQ(s["format"], "puma560-report/1");
  EXPECT_TRUE(s["pass"].get<bool>());
  ASSERT_EQ(s["steps"].size(), 2u);
  EXPECT_EQ(s["steps"][0]["name"], "verify");
  EXPECT_EQ(s["steps"][0]["status"], "pass");
  EXPECT_EQ(s["steps"][0]["headlines"][0]["value"], 14);  // checks passed
  // The verify step is `puma verify` with the quick sample count.
  const Outcome v = run_puma({"verify", "--samples", "200", "--json"});
  EXPECT_EQ(v.out, slurp(latest / "verify" / "summary.json"));
  EXPECT_TRUE(contains(r.out, "report: PASS"));
}

// The thesis_claims step shows the claims table's two columns: in summary.json the count of
// claims holding in the reference runs and, per stress variant, whether it demonstrates its
// finding; in report.md the claims table. A source tree with one reference run cut to its
// first 0.2 s and a renamed copy of it as the one variant keeps the runs to a second.
TEST(ReportCommand, TheClaimsStepShowsTheReferenceAndStressVariantColumns) {
  const TempDir dir;
  const fs::path src = dir.path() / "src";
  fs::create_directories(src / "scenarios" / "variants");
  nlohmann::ordered_json s =
      nlohmann::ordered_json::parse(slurp(fs::path(PUMA_SCENARIO_DIR) / "planar_dnl_case1.json"));
  s["simulation"]["end_time_s"] = 0.2;
  std::ofstream(src / "scenarios" / "planar_dnl_case1.json") << s.dump(2);
  s["name"] = "planar_dnl_case1_copy";
  std::ofstream(src / "scenarios" / "variants" / "planar_dnl_case1_copy.json") << s.dump(2);
  std::ofstream(src / "scenarios" / "variants" / "variants.json")
      << R"({"format": "puma560-variants/1", "variants": [{"file": "planar_dnl_case1_copy.json",
             "variant_of": "planar_dnl_case1", "choice": "none, a copy",
             "finding": "a copy completes", "expect": {"status": "completed",
             "claims": {"1a": "holds"}}}]})";
  const Outcome r = run_puma({"report", "--only", "thesis_claims", "--quiet", "--source",
                              src.string(), "--out", (dir.path() / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir.path() / "out" / "summary.json"));
  ASSERT_EQ(summary["steps"].size(), 1u);
  std::map<std::string, nlohmann::json> h;
  for (const nlohmann::json& x : summary["steps"][0]["headlines"]) h[x["label"]] = x["value"];
  EXPECT_EQ(h["claims"], 16);
  // The claims a 0.2 s free-motion run can judge (1a, 1b, 11, ...): counted from claims.json,
  // not restated here.
  const nlohmann::json claims =
      nlohmann::json::parse(slurp(dir.path() / "out" / "thesis_claims" / "claims.json"));
  int holding = 0;
  for (const nlohmann::json& c : claims["claims"]) holding += c["reference"]["verdict"] == "holds";
  EXPECT_GE(holding, 2);
  EXPECT_EQ(h["holding in the reference runs"], holding);
  EXPECT_EQ(h["stress variants"], 1);
  EXPECT_EQ(h["variants demonstrating their finding"], 1);
  EXPECT_EQ(h["finding demonstrated, per variant"],
            nlohmann::json({{"planar_dnl_case1_copy", true}}));
  const std::string md = slurp(dir.path() / "out" / "report.md");
  EXPECT_TRUE(contains(md, "finding demonstrated, per variant planar_dnl_case1_copy: yes"));
  EXPECT_NE(md.find("| claim | thesis value | reference configuration | stress variants |"),
            std::string::npos);
  EXPECT_NE(md.find("planar_dnl_case1_copy → holds"), std::string::npos);
}

// The monte_carlo step without the worst_case step before it (--only): it must not read an
// earlier report's worst_case.json (here one whose bounds every draw exceeds) nor fail for the
// lack of one; its check says "not checked". One 0.2 s reference run keeps it to a second.
TEST(ReportCommand, MonteCarloAloneChecksAgainstNoEarlierReportsWorstCase) {
  const TempDir dir;
  const fs::path src = dir.path() / "src", out = dir.path() / "out";
  fs::create_directories(src / "scenarios");
  nlohmann::ordered_json s =
      nlohmann::ordered_json::parse(slurp(fs::path(PUMA_SCENARIO_DIR) / "planar_dnl_case1.json"));
  s["simulation"]["end_time_s"] = 0.2;
  std::ofstream(src / "scenarios" / "planar_dnl_case1.json") << s.dump(2);
  fs::create_directories(out / "worst_case");
  nlohmann::json problems = nlohmann::json::array();
  for (const char* direction : {"x_c", "z_c", "phi"})
    for (const double x : {50.0, 100.0})
      problems.push_back({{"task", "planar"},
                          {"law", "dnl"},
                          {"box_percent", x},
                          {"state_set", "trajectory"},
                          {"direction", direction},
                          {"worst_residual", 1e-12},
                          {"ipopt", {{"certified", true}}}});
  std::ofstream(out / "worst_case" / "worst_case.json")
      << nlohmann::json({{"format", "puma560-worst-case/1"},
                         {"settings", {{"min_inertia_ratio", 0.1}, {"sample_period_s", 0.05}}},
                         {"problems", problems}})
             .dump();
  const Outcome r = run_puma({"report", "--only", "monte_carlo", "--quiet", "--source",
                              src.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json study =
      nlohmann::json::parse(slurp(out / "monte_carlo" / "monte_carlo.json"));
  EXPECT_FALSE(study["cross_check"]["bounds_loaded"].get<bool>());
  EXPECT_EQ(study["cross_check"]["violations"], 0);
  EXPECT_EQ(study["cross_check"]["not_checked"], 2);  // one experiment at two levels
}

TEST(ReportCommand, AFailingCheckFailsTheReportAndIsShownAsFailed) {
  const TempDir dir;
  // A source tree whose golden dynamics set has one torque changed in its 10th digit.
  const fs::path src = dir.path() / "src";
  fs::create_directories(src / "tests" / "golden");
  fs::copy(fs::path(PUMA_SCENARIO_DIR), src / "scenarios", fs::copy_options::recursive);
  fs::copy(fs::path(PUMA_SCENARIO_DIR) / ".." / "tests" / "golden" / "traces",
           src / "tests" / "golden" / "traces", fs::copy_options::recursive);
  const fs::path csv = src / "tests" / "golden" / "traces" / "dynamics_reference.csv";
  std::string text = slurp(csv);
  const std::size_t row = text.find('\n', text.find("q1,")) + 1;  // first data row
  std::size_t field = row;
  for (int k = 0; k < 18; ++k) field = text.find(',', field) + 1;  // the tau1 column
  const std::size_t end = text.find(',', field);
  const double tau1 = std::stod(text.substr(field, end - field));
  char changed[64];
  std::snprintf(changed, sizeof changed, "%.17g", tau1 * (1 + 1e-9));
  text.replace(field, end - field, changed);
  { std::ofstream(csv) << text; }
  const Outcome r = run_puma({"report", "--only", "golden", "--quick", "--quiet", "--source",
                              src.string(), "--out", (dir.path() / "out").string()});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const nlohmann::json s = nlohmann::json::parse(slurp(dir.path() / "out" / "summary.json"));
  EXPECT_FALSE(s["pass"].get<bool>());
  EXPECT_EQ(s["steps"][0]["status"], "fail");
  EXPECT_NE(slurp(dir.path() / "out" / "index.html").find("<div id=\"result\" class=\"fail\">FAIL"),
            std::string::npos);
}

TEST(ReportCommand, RejectsUnknownOptionsAndSteps) {
  const TempDir dir;
  EXPECT_EQ(run_puma({"report", "--samples", "7"}, dir.path()).exit_code, 2);
  const Outcome r = run_puma({"report", "--only", "nosuch"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "no step 'nosuch'"));
}

TEST(ReportCommand, AnEmptyOrRepeatedStepSelectionIsBadUsage) {
  // A selection of no step would be a report of nothing that passes; a step named twice
  // would run twice. Both are refused before anything is written.
  const TempDir dir;
  for (const char* only : {"", ",", "verify,", ",verify", "verify,,check_dh"}) {
    const Outcome r = run_puma({"report", "--only", only}, dir.path());
    EXPECT_EQ(r.exit_code, 2) << "'" << only << "'\n" << r.out;
    EXPECT_NE(r.err.find("--only"), std::string::npos) << "'" << only << "': " << r.err;
    EXPECT_EQ(r.out.find("PASS"), std::string::npos) << r.out;
  }
  const Outcome twice = run_puma({"report", "--only", "check_dh,verify,check_dh"}, dir.path());
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_TRUE(contains(twice.err, "--only: step 'check_dh' given twice"));
  EXPECT_FALSE(fs::exists(dir.path() / "reports")) << "a refused selection wrote a report folder";
}

}  // namespace
}  // namespace puma_cli_test
