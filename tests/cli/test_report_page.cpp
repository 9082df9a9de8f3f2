// The report page (tools/cli/report_page*.cpp): its template's slots, and the findings panel
// read from a thesis_claims/claims.json of a report folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "report_document.hpp"
#include "report_findings.hpp"
#include "report_page_parts.hpp"
#include "report_page_template.hpp"

namespace {

namespace fs = std::filesystem;
using puma::cli::Json;

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(ReportPageTemplate, TextSlotsAreEscapedHtmlSlotsAreNot) {
  const puma::cli::PageTemplate t(
      "<p>{{a}} {{{b}}}</p>\n<!-- fragment row -->\n<tr>{{{cells}}}</tr>\n<!-- end row -->\n");
  EXPECT_EQ(t.fill("", {{"a", "<x> & y"}, {"b", "<i>z</i>"}}),
            "<p>&lt;x&gt; &amp; y <i>z</i></p>\n");
  EXPECT_EQ(t.fill("row", {{"cells", "<td>1</td>"}}), "<tr><td>1</td></tr>\n");
}

TEST(ReportPageTemplate, AMissingOrUnknownSlotIsAnError) {
  const puma::cli::PageTemplate t("<p>{{a}}</p>");
  EXPECT_THROW(t.fill("", {}), std::logic_error);
  EXPECT_THROW(t.fill("", {{"a", "1"}, {"b", "2"}}), std::logic_error);
  EXPECT_THROW(t.fill("nope", {{"a", "1"}}), std::logic_error);
  EXPECT_THROW(puma::cli::PageTemplate("<!-- fragment x -->never closed"), std::logic_error);
}

TEST(ReportPageTemplate, TheEmbeddedTemplateHasThePageAndItsFragments) {
  const std::string row =
      puma::cli::page_template().fill("badge", {{"class", "pass"}, {"text", "PASS"}});
  EXPECT_EQ(row, "<span class=\"badge pass\">PASS</span>\n");
  EXPECT_TRUE(
      contains(std::string(puma::cli::embedded_page_template()), "<section id=\"findings\">"));
}

// A report folder with a claims.json of two claims, one reference run that diverged and one
// variant.
class ReportFindings : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("report_page_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "thesis_claims");
    const Json claims = {
        {"claims",
         {{{"id", "1a"},
           {"text", "the force is tracked"},
           {"thesis_value", "within 5 %"},
           {"reference", {{"verdict", "holds"}, {"measured", "0.1 N"}}}},
          {{"id", "2b"},
           {"text", "the <b>errors</b> are of order 1e-5 m"},
           {"thesis_value", "1e-5 m"},
           {"reference", {{"verdict", "does not hold"}, {"measured", "3e-3 m"}}}}}},
        {"experiments",
         {{{"name", "planar_dnl_case1"}, {"simulation", {{"status", "completed"}}}},
          {{"name", "sphere_passive_case2"},
           {"simulation",
            {{"status", "diverged"},
             {"reached_s", 3.5},
             {"planned_end_s", 10.0},
             {"message", "joint speed q_dot[2]"}}}}}},
        {"variants",
         {{{"name", "planar_passive_case1_thesis_damping"},
           {"variant_of", "planar_passive_case1"},
           {"choice", "the thesis' damping"},
           {"finding", "the run diverges"},
           {"expect", {{"status", {"diverged", "failed"}}}},
           {"demonstrates_finding", true},
           {"experiment",
            {{"name", "planar_passive_case1_thesis_damping"},
             {"simulation",
              {{"status", "diverged"}, {"reached_s", 1.25}, {"planned_end_s", 10.0}}}}}}}}};
    std::ofstream(dir_ / "thesis_claims" / "claims.json") << claims.dump(2);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ReportFindings, ClaimsRunsAndVariantsAreReadFromClaimsJson) {
  const auto f = puma::cli::read_claims_findings(dir_);
  ASSERT_TRUE(f.has_value());
  ASSERT_EQ(f->claims.size(), 2u);
  EXPECT_EQ(f->claims[1].id, "2b");
  EXPECT_EQ(f->claims[1].verdict, "does not hold");
  EXPECT_EQ(f->reference_runs, 2);
  ASSERT_EQ(f->stopped_runs.size(), 2u);
  EXPECT_EQ(f->stopped_runs[0].name, "sphere_passive_case2");
  EXPECT_FALSE(f->stopped_runs[0].variant);
  EXPECT_DOUBLE_EQ(f->stopped_runs[0].reached_s, 3.5);
  EXPECT_TRUE(f->stopped_runs[1].variant);
  EXPECT_EQ(f->stopped_runs[1].expected_statuses, (std::vector<std::string>{"diverged", "failed"}));
  ASSERT_EQ(f->variants.size(), 1u);
  EXPECT_TRUE(f->variants[0].demonstrates_finding);
}

TEST_F(ReportFindings, NoClaimsFileNoFindings) {
  fs::remove(dir_ / "thesis_claims" / "claims.json");
  EXPECT_FALSE(puma::cli::read_claims_findings(dir_).has_value());
  std::ofstream(dir_ / "thesis_claims" / "claims.json") << "{ not json";
  EXPECT_FALSE(puma::cli::read_claims_findings(dir_).has_value());
}

TEST_F(ReportFindings, ThePageLeadsWithTheFindingsPanel) {
  const Json summary = {{"version", "1.0"},
                        {"commit", "abc"},
                        {"settings", {{"quick", false}, {"threads", 2}}},
                        {"pass", true},
                        {"steps",
                         {{{"name", "thesis_claims"},
                           {"title", "Claims"},
                           {"kind", "analysis"},
                           {"status", "ran"},
                           {"exit_code", 0},
                           {"message", ""},
                           {"headlines", Json::array()}}}}};
  puma::cli::ReportStep step;
  step.name = "thesis_claims";
  step.title = "Claims";
  const std::string html = puma::cli::report_html_document(summary, {step}, dir_.string());
  const std::size_t findings = html.find("<section id=\"findings\">");
  ASSERT_NE(findings, std::string::npos);
  EXPECT_LT(findings, html.find("<table id=\"steps\">"));
  EXPECT_GT(html.find("<div id=\"result\" class=\"pass\">PASS"), findings);
  EXPECT_LT(findings, html.find("<section id=\"thesis_claims\""));
  // 1 of 2 claims holds, 1 does not; 1 of 2 reference runs and the variant diverged; the variant
  // shows its finding.
  EXPECT_TRUE(contains(html, "<b>1</b> of 2 thesis claims hold")) << html;
  EXPECT_TRUE(contains(html, "<b>1</b> of 2 thesis claims do not hold")) << html;
  EXPECT_TRUE(contains(html, "<b>2</b> runs diverged or failed: 1 of 2 reference, 1 of 1 stress"))
      << html;
  EXPECT_TRUE(contains(html, "<b>1 / 1</b>stress variants show their finding")) << html;
  EXPECT_TRUE(contains(html, "the &lt;b&gt;errors&lt;/b&gt; are of order 1e-5 m")) << html;
  EXPECT_TRUE(contains(html, "sphere_passive_case2")) << html;
  EXPECT_TRUE(contains(html, "stress variant, diverged as its finding expects")) << html;
}

// A summary of one step with `status` (the rest of the page's inputs fixed).
Json one_step_summary(const std::string& name, const std::string& status) {
  return {{"version", "1.0"},
          {"commit", "abc"},
          {"settings", {{"quick", false}, {"threads", 2}}},
          {"pass", status == "pass" || status == "ran"},
          {"steps",
           {{{"name", name},
             {"title", name},
             {"kind", "analysis"},
             {"status", status},
             {"exit_code", status == "ran" ? 0 : 2},
             {"message", ""},
             {"headlines", Json::array()}}}}};
}

// A claims.json that this report's thesis_claims step did not write (it failed, or the report
// ran other steps into an old folder) is not shown as this run's findings.
TEST_F(ReportFindings, ClaimsOfAStepThatDidNotPassInThisReportAreNotShown) {
  puma::cli::ReportStep step;
  step.name = "thesis_claims";
  step.title = "Claims";
  const std::string failed = puma::cli::report_html_document(
      one_step_summary("thesis_claims", "error"), {step}, dir_.string());
  EXPECT_FALSE(contains(failed, "thesis claims hold")) << failed;
  EXPECT_TRUE(contains(failed, "The thesis claims step did not run")) << failed;
  puma::cli::ReportStep verify;
  verify.name = "verify";
  verify.title = "verify";
  const std::string other =
      puma::cli::report_html_document(one_step_summary("verify", "pass"), {verify}, dir_.string());
  EXPECT_FALSE(contains(other, "thesis claims hold")) << other;
  // The same folder with the step passing: the findings are shown (the test can fail).
  const std::string ran = puma::cli::report_html_document(one_step_summary("thesis_claims", "ran"),
                                                          {step}, dir_.string());
  EXPECT_TRUE(contains(ran, "<b>1</b> of 2 thesis claims hold")) << ran;
}

// A step file of a format the page does not expect (here an interval end spelled "inf") leaves
// its figure out; the page is still written.
TEST_F(ReportFindings, AMalformedStepFileLeavesItsFigureOutNotThePage) {
  fs::create_directories(dir_ / "gain_margins");
  std::ofstream(dir_ / "gain_margins" / "gain_margins.json")
      << R"({"cases": [{"scenario": "x", "scenario_reading": true, "task_point": 0,
           "model_error_percent": 0.0, "k_e_stable_interval": [{"sample_period_s": 0.001,
           "lower_N_m": 0, "upper_N_m": "inf", "upper_bounded": true}]}]})";
  std::string figures;
  EXPECT_NO_THROW(figures = puma::cli::page::key_figures(dir_.string(), {"gain_margins"}));
  EXPECT_TRUE(contains(figures, "No key figure")) << figures;
  EXPECT_EQ(puma::cli::page::unless_malformed([]() -> std::string {
              return Json::parse("{\"a\": 1}").at("a").get<std::string>();
            }),
            "");
}

}  // namespace

namespace {

// An SVG without a viewBox is given one from its width and height (single or double quotes),
// so the page's CSS scales it instead of clipping its right part (the aspect map's legend).
TEST(ReportPageFigures, InlineSvgGetsAViewBoxFromItsSize) {
  const fs::path file = fs::temp_directory_path() / "report_page_test_figure.svg";
  std::ofstream(file) << "<?xml version='1.0'?>\n<svg xmlns='http://www.w3.org/2000/svg' "
                         "width='680' height='600'><text x='600'>legend</text></svg>\n";
  const std::string html = puma::cli::page::figure_html(file, "a <caption>");
  fs::remove(file);
  EXPECT_TRUE(contains(html, "<svg viewBox=\"0 0 680 600\" xmlns=")) << html;
  EXPECT_FALSE(contains(html, "<?xml")) << html;
  EXPECT_TRUE(contains(html, "<figcaption>a &lt;caption&gt;</figcaption>")) << html;
}

}  // namespace
