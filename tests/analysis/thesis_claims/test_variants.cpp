// The stress variants of the claims table: the manifest (variants_manifest.hpp) and its bad
// input, the substitution of a variant for its reference run on synthetic facts
// (variant_claims.hpp), and the two columns in claims.json, claims.md and the terminal table
// (claims_report.hpp). No simulation: facts written by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "claim_fixtures.hpp"
#include "claims.hpp"
#include "claims_report.hpp"
#include "support/error_message.hpp"
#include "variant_claims.hpp"
#include "variants_manifest.hpp"

namespace {

namespace fs = std::filesystem;
using puma::claims::Claim;
using puma::claims::ExperimentFacts;
using puma::claims::ManifestError;
using puma::claims::VariantEntry;
using puma::claims::VariantRun;
using puma::claims::VariantVerdict;
using puma::claims::Verdict;

const std::vector<std::string> kIds = puma::claims::claim_ids();

std::vector<VariantEntry> parse(const std::string& text) {
  return puma::claims::parse_variants_manifest(text, "dir/variants.json", kIds);
}

// The message of the ManifestError `text` raises ("" when it parses).
std::string error_of(const std::string& text) {
  return puma::testing::error_message<ManifestError>([&] { (void)parse(text); });
}

// A manifest with one entry whose body (inside the entry's braces) is `entry`.
std::string manifest(const std::string& entry) {
  return R"({"format": "puma560-variants/1", "variants": [{)" + entry + "}]}";
}

const std::string kEntry =
    R"("file": "a_unilateral.json", "variant_of": "a", "choice": "contact model",
       "finding": "it chatters", "expect": {"status": ["diverged", "failed"],
       "claims": {"11": "does not hold", "1a": "holds"}})";

TEST(VariantsManifest, ReadsEveryFieldInTheFilesOrder) {
  const std::vector<VariantEntry> v = parse(manifest(kEntry));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].file, "a_unilateral.json");
  EXPECT_EQ(v[0].variant_of, "a");
  EXPECT_EQ(v[0].choice, "contact model");
  EXPECT_EQ(v[0].finding, "it chatters");
  EXPECT_EQ(v[0].expect.status, (std::vector<std::string>{"diverged", "failed"}));
  ASSERT_EQ(v[0].expect.claims.size(), 2u);
  EXPECT_EQ(v[0].expect.claims[0].first, "11");  // the manifest's order, not sorted
  EXPECT_EQ(v[0].expect.claims[0].second, Verdict::does_not_hold);
  EXPECT_EQ(v[0].expect.claims[1].first, "1a");
  EXPECT_EQ(v[0].expect.claims[1].second, Verdict::holds);
}

TEST(VariantsManifest, AStatusAloneOrClaimsAloneIsAnExpectation) {
  const std::string base =
      R"("file": "b.json", "variant_of": "a", "choice": "c", "finding": "f", "expect": )";
  const std::vector<VariantEntry> s = parse(manifest(base + R"({"status": "completed"})"));
  EXPECT_EQ(s[0].expect.status, std::vector<std::string>{"completed"});
  EXPECT_TRUE(s[0].expect.claims.empty());
  const std::vector<VariantEntry> c =
      parse(manifest(base + R"j({"claims": {"3a": "not evaluable (run diverged)"}})j"));
  EXPECT_TRUE(c[0].expect.status.empty());
  EXPECT_EQ(c[0].expect.claims.at(0).second, Verdict::not_evaluable);
  EXPECT_TRUE(parse(R"({"format": "puma560-variants/1", "variants": []})").empty());
}

TEST(VariantsManifest, AMissingKeyIsNamedWithTheFile) {
  const std::string e = error_of(manifest(
      R"("file": "b.json", "variant_of": "a", "choice": "c", "expect": {"status": "completed"})"));
  EXPECT_EQ(e, "dir/variants.json: key 'variants[0].finding': missing");
  EXPECT_EQ(error_of(R"({"format": "puma560-variants/1"})"),
            "dir/variants.json: key 'variants': missing");
}

TEST(VariantsManifest, AnUnknownKeyIsRejected) {
  const std::string e = error_of(manifest(kEntry + R"(, "comment": "x")"));
  EXPECT_NE(e.find("key 'variants[0].comment': unknown key"), std::string::npos) << e;
  const std::string x = error_of(manifest(
      R"("file": "b.json", "variant_of": "a", "choice": "c", "finding": "f",
         "expect": {"status": "completed", "speed": 1})"));
  EXPECT_NE(x.find("key 'variants[0].expect.speed': unknown key"), std::string::npos) << x;
}

TEST(VariantsManifest, ADuplicateKeyIsRejectedWithItsPath) {
  EXPECT_EQ(error_of(manifest(
                R"("file": "b.json", "variant_of": "a", "choice": "c", "finding": "f",
                   "expect": {"status": "completed", "status": "diverged"})")),
            "dir/variants.json: key 'variants[0].expect.status': duplicate key");
  EXPECT_EQ(error_of(R"({"format": "puma560-variants/1", "format": "x", "variants": []})"),
            "dir/variants.json: key 'format': duplicate key");
  // The same key in two different objects is not a duplicate.
  EXPECT_EQ(error_of(R"({"format": "puma560-variants/1", "variants": [{)" + kEntry + "}, {" +
                     kEntry + "}]}"),
            "");
}

TEST(VariantsManifest, WrongValuesAreNamed) {
  const std::string base = R"("file": "b.json", "variant_of": "a", "choice": "c", "finding": "f")";
  EXPECT_NE(error_of(manifest(base + R"(, "expect": {})"))
                .find("key 'variants[0].expect': expected at least one of: status, claims"),
            std::string::npos);
  EXPECT_NE(error_of(manifest(base + R"(, "expect": {"status": "crashed"})"))
                .find("key 'variants[0].expect.status': expected one of 'completed'"),
            std::string::npos);
  EXPECT_NE(error_of(manifest(base + R"(, "expect": {"status": []})"))
                .find("key 'variants[0].expect.status': expected a status or a non-empty list"),
            std::string::npos);
  EXPECT_NE(error_of(manifest(base + R"(, "expect": {"claims": {"12": "holds"}})"))
                .find("key 'variants[0].expect.claims.12': no such claim"),
            std::string::npos);
  EXPECT_NE(error_of(manifest(base + R"(, "expect": {"claims": {"11": "fails"}})"))
                .find("key 'variants[0].expect.claims.11': expected one of 'holds'"),
            std::string::npos);
  EXPECT_NE(error_of(manifest(R"("file": "sub/b.json", "variant_of": "a", "choice": "c",
                                 "finding": "f", "expect": {"status": "completed"})"))
                .find("key 'variants[0].file': expected the name of a scenario file"),
            std::string::npos);
  EXPECT_NE(error_of(manifest(R"("file": 3, "variant_of": "a", "choice": "c",
                                 "finding": "f", "expect": {"status": "completed"})"))
                .find("key 'variants[0].file': expected a string"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"format": "puma560-variants/2", "variants": []})"),
            "dir/variants.json: key 'format': expected 'puma560-variants/1', got "
            "'puma560-variants/2'");
  EXPECT_NE(error_of("{\"format\": ").find("dir/variants.json: not valid JSON"), std::string::npos);
}

// The message of check_variants_folder ("" when the folder matches).
std::string folder_error(const std::vector<VariantEntry>& v, const std::vector<std::string>& files,
                         const std::vector<std::string>& references) {
  return puma::testing::error_message<ManifestError>([&] {
    (void)puma::claims::check_variants_folder(v, "dir/variants.json", files, references);
  });
}

TEST(VariantsManifest, TheFolderMustMatchTheManifest) {
  const std::vector<VariantEntry> v = parse(manifest(kEntry));
  EXPECT_EQ(folder_error(v, {"a_unilateral.json"}, {"a", "b"}), "");
  EXPECT_EQ(folder_error(v, {}, {"a"}),
            "dir/variants.json: key 'variants[0].file': 'a_unilateral.json' is not a file of the "
            "variants folder");
  EXPECT_EQ(folder_error(v, {"a_unilateral.json", "stray.json"}, {"a"}),
            "dir/variants.json: the variants folder has 'stray.json', which the manifest does not "
            "list (add an entry for it)");
  EXPECT_EQ(folder_error(v, {"a_unilateral.json"}, {"b", "c"}),
            "dir/variants.json: key 'variants[0].variant_of': 'a' names no reference scenario "
            "(they are: b, c)");
  const std::vector<VariantEntry> twice = {v[0], v[0]};
  EXPECT_EQ(folder_error(twice, {"a_unilateral.json"}, {"a"}),
            "dir/variants.json: key 'variants[1].file': 'a_unilateral.json' is listed twice");
}

TEST(VariantsManifest, TheProjectsManifestListsItsFolderAndNamesReferenceRuns) {
  const fs::path dir = fs::path(PUMA_SOURCE_DIR) / "scenarios";
  std::ifstream in(dir / "variants" / "variants.json");
  ASSERT_TRUE(in) << "scenarios/variants/variants.json";
  std::ostringstream text;
  text << in.rdbuf();
  std::vector<std::string> files, references;
  for (const fs::directory_entry& e : fs::directory_iterator(dir / "variants"))
    if (e.path().extension() == ".json" && e.path().filename() != "variants.json")
      files.push_back(e.path().filename().string());
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") references.push_back(e.path().stem().string());
  const std::vector<VariantEntry> v =
      puma::claims::parse_variants_manifest(text.str(), "scenarios/variants/variants.json", kIds);
  EXPECT_GE(v.size(), 3u);
  EXPECT_EQ(folder_error(v, files, references), "");
}

using puma::claims::fixtures::claim;
using puma::claims::fixtures::good_run;

// The reference set: planar DNL and Passive case 1, both good, the Passive one less precise.
std::vector<ExperimentFacts> reference_set() {
  ExperimentFacts d = good_run("planar_dnl_case1", "planar", "dnl_pid");
  ExperimentFacts p = good_run("planar_passive_case1", "planar", "passive_pid");
  p.free_max_position_error_m = 3e-5;
  p.settled_max_tangential_error_m = 2e-4;
  return {p, d};  // any order
}

// A variant of planar DNL case 1 that diverges in contact, after a precise free phase.
VariantRun chattering_variant() {
  VariantRun v;
  v.entry = parse(manifest(
      R"("file": "planar_dnl_case1_unilateral.json", "variant_of": "planar_dnl_case1",
         "choice": "contact model", "finding": "it chatters",
         "expect": {"status": "diverged", "claims": {"11": "does not hold", "1a": "holds"}})"))[0];
  v.facts = good_run("planar_dnl_case1_unilateral", "planar", "dnl_pid");
  v.facts.file = v.entry.file;
  v.facts.status = "diverged";
  v.facts.reached_s = 3.07;
  v.facts.message = "diverged at t = 3.07 s: penetration";
  return v;
}

const VariantVerdict* under(const Claim& c, const std::string& variant) {
  for (const VariantVerdict& v : c.variants)
    if (v.variant == variant) return &v;
  return nullptr;
}

TEST(VariantClaims, TheVariantTakesItsReferenceRunsPlace) {
  const std::vector<ExperimentFacts> s =
      puma::claims::substitute(reference_set(), chattering_variant());
  ASSERT_EQ(s.size(), 2u);
  std::vector<std::string> names = {s[0].name, s[1].name};
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names,
            (std::vector<std::string>{"planar_dnl_case1_unilateral", "planar_passive_case1"}));
  VariantRun unknown = chattering_variant();
  unknown.entry.variant_of = "sphere_dnl_case1";
  EXPECT_THROW(puma::claims::substitute(reference_set(), unknown), std::invalid_argument);
  VariantRun clash = chattering_variant();
  clash.facts.name = "planar_passive_case1";
  EXPECT_THROW(puma::claims::substitute(reference_set(), clash), std::invalid_argument);
}

TEST(VariantClaims, EachClaimJudgingTheReferenceRunGetsTheVariantsVerdict) {
  const puma::claims::ClaimsTable t =
      puma::claims::evaluate_claims_table(reference_set(), {chattering_variant()});
  const std::string v = "planar_dnl_case1_unilateral";
  // The reference column is the claims of the reference set alone.
  EXPECT_EQ(claim(t.claims, "11").verdict, Verdict::holds);
  ASSERT_EQ(t.experiments.size(), 2u);
  EXPECT_EQ(t.experiments[0].name, "planar_dnl_case1");  // sorted by name
  // Stability judges every run: under V it does not hold, on E it held, and the claim over
  // the whole substituted set does not hold either.
  const VariantVerdict* s = under(claim(t.claims, "11"), v);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->variant_of, "planar_dnl_case1");
  EXPECT_EQ(s->verdict, Verdict::does_not_hold);
  EXPECT_EQ(s->reference_verdict, Verdict::holds);
  EXPECT_EQ(s->set_verdict, Verdict::does_not_hold);
  ASSERT_EQ(s->evaluations.size(), 1u);
  EXPECT_EQ(s->evaluations[0].subject, v);
  EXPECT_EQ(s->measured, "diverged at t = 3.07 s");
  // The free phase, before the divergence, is still judged; the contact is not evaluable.
  EXPECT_EQ(under(claim(t.claims, "1a"), v)->verdict, Verdict::holds);
  EXPECT_EQ(under(claim(t.claims, "3a"), v)->verdict, Verdict::not_evaluable);
  // A pair claim pairs V with E's partner.
  const VariantVerdict* pair = under(claim(t.claims, "7a"), v);
  ASSERT_NE(pair, nullptr);
  ASSERT_EQ(pair->evaluations.size(), 1u);
  EXPECT_EQ(pair->evaluations[0].subject, v + " vs planar_passive_case1");
  EXPECT_EQ(pair->reference_verdict, Verdict::holds);
  // A claim that never judges E (the Passive free phase) has no variant entry.
  EXPECT_TRUE(claim(t.claims, "2a").variants.empty());
  EXPECT_TRUE(claim(t.claims, "1a").variants.size() == 1);
}

TEST(VariantClaims, AVariantIdenticalToItsReferenceRunGetsTheReferenceVerdicts) {
  VariantRun same = chattering_variant();
  same.facts = reference_set()[1];
  same.facts.name = "planar_dnl_case1_copy";
  same.entry.expect.status = {"completed"};
  same.entry.expect.claims.clear();
  const puma::claims::ClaimsTable t = puma::claims::evaluate_claims_table(reference_set(), {same});
  int judged = 0;
  for (const Claim& c : t.claims) {
    for (const VariantVerdict& v : c.variants) {
      ++judged;
      EXPECT_EQ(v.verdict, v.reference_verdict) << c.id;
      EXPECT_EQ(v.set_verdict, c.verdict) << c.id;
    }
  }
  EXPECT_GE(judged, 8);  // 1a 1b 3a 3b 3c 4 5 6 7a 11
  ASSERT_EQ(t.variants.size(), 1u);
  EXPECT_TRUE(t.variants[0].demonstrates_finding);
}

TEST(VariantClaims, TheFindingIsDemonstratedOnlyWhenEveryExpectationIsMet) {
  const puma::claims::ClaimsTable ok =
      puma::claims::evaluate_claims_table(reference_set(), {chattering_variant()});
  ASSERT_EQ(ok.variants.size(), 1u);
  const puma::claims::VariantResult& r = ok.variants[0];
  ASSERT_EQ(r.checks.size(), 3u);
  EXPECT_EQ(r.checks[0].what, "status");
  EXPECT_EQ(r.checks[0].expected, "diverged");
  EXPECT_EQ(r.checks[0].measured, "diverged at t = 3.07 s");
  EXPECT_EQ(r.checks[1].what, "claim 11");
  EXPECT_TRUE(r.checks[0].met && r.checks[1].met && r.checks[2].met);
  EXPECT_TRUE(r.demonstrates_finding);

  // The same run, expected to complete: the status check fails, so does the finding.
  VariantRun completes = chattering_variant();
  completes.entry.expect.status = {"completed", "failed"};
  const puma::claims::ClaimsTable no =
      puma::claims::evaluate_claims_table(reference_set(), {completes});
  EXPECT_EQ(no.variants[0].checks[0].expected, "completed or failed");
  EXPECT_FALSE(no.variants[0].checks[0].met);
  EXPECT_TRUE(no.variants[0].checks[1].met);
  EXPECT_FALSE(no.variants[0].demonstrates_finding);

  // An expectation on a claim that does not judge the reference run cannot be met.
  VariantRun elsewhere = chattering_variant();
  elsewhere.entry.expect.claims = {{"2a", Verdict::holds}};
  const puma::claims::ClaimsTable off =
      puma::claims::evaluate_claims_table(reference_set(), {elsewhere});
  EXPECT_EQ(off.variants[0].checks[1].measured, "the claim does not judge planar_dnl_case1");
  EXPECT_FALSE(off.variants[0].demonstrates_finding);
}

TEST(ClaimsTableReport, JsonHasTheReferenceAndTheVariantsColumns) {
  const puma::claims::Criteria c;
  const puma::claims::ClaimsTable t =
      puma::claims::evaluate_claims_table(reference_set(), {chattering_variant()}, c);
  const nlohmann::json j = nlohmann::json::parse(puma::claims::claims_json(t, c));
  EXPECT_EQ(j["format"], "puma560-thesis-claims/2");
  ASSERT_EQ(j["variants"].size(), 1u);
  const nlohmann::json& v = j["variants"][0];
  EXPECT_EQ(v["name"], "planar_dnl_case1_unilateral");
  EXPECT_EQ(v["file"], "planar_dnl_case1_unilateral.json");
  EXPECT_EQ(v["variant_of"], "planar_dnl_case1");
  EXPECT_EQ(v["choice"], "contact model");
  EXPECT_EQ(v["finding"], "it chatters");
  EXPECT_EQ(v["expect"]["status"], nlohmann::json::array({"diverged"}));
  EXPECT_EQ(v["expect"]["claims"]["11"], "does not hold");
  EXPECT_EQ(v["checks"].size(), 3u);
  EXPECT_EQ(v["demonstrates_finding"], true);
  EXPECT_EQ(v["experiment"]["simulation"]["status"], "diverged");
  const nlohmann::json& c11 = j["claims"][15];
  ASSERT_EQ(c11["id"], "11");
  EXPECT_EQ(c11["reference"]["verdict"], "holds");
  EXPECT_EQ(c11["reference"]["evaluations"].size(), 2u);
  ASSERT_EQ(c11["variants"].size(), 1u);
  EXPECT_EQ(c11["variants"][0]["variant"], "planar_dnl_case1_unilateral");
  EXPECT_EQ(c11["variants"][0]["verdict"], "does not hold");
  EXPECT_EQ(c11["variants"][0]["reference_verdict"], "holds");
  EXPECT_EQ(c11["variants"][0]["set_verdict"], "does not hold");
  EXPECT_EQ(c11["variants"][0]["measured"], "diverged at t = 3.07 s");
  EXPECT_EQ(c11["variants"][0]["evaluations"][0]["runs"],
            nlohmann::json::array({"planar_dnl_case1_unilateral"}));
  EXPECT_TRUE(j["claims"][2]["variants"].empty());  // 2a: the Passive run only
  // The headline numbers of puma report.
  EXPECT_EQ(j["claim_count"], 16);
  EXPECT_EQ(j["reference_verdict_counts"]["holds"].get<int>() +
                j["reference_verdict_counts"]["does not hold"].get<int>() +
                j["reference_verdict_counts"]["not evaluable (run diverged)"].get<int>() +
                j["reference_verdict_counts"]["not evaluable (not measured)"].get<int>(),
            16);
  EXPECT_EQ(j["variant_count"], 1);
  EXPECT_EQ(j["variants_demonstrating_finding"], 1);
  EXPECT_EQ(j["variant_findings"]["planar_dnl_case1_unilateral"], true);
}

TEST(ClaimsTableReport, MarkdownClaimsTableHasTheTwoColumns) {
  const puma::claims::Criteria c;
  const puma::claims::ClaimsTable t =
      puma::claims::evaluate_claims_table(reference_set(), {chattering_variant()}, c);
  const std::string md = puma::claims::claims_markdown(t, c);
  EXPECT_NE(md.find("| claim | thesis value | reference configuration | stress variants | "
                    "explanation (reference) |"),
            std::string::npos);
  // Claim 11's row: the reference verdict, then the variant's.
  const std::size_t row = md.find("| **11** ");
  ASSERT_NE(row, std::string::npos);
  const std::string line = md.substr(row, md.find('\n', row) - row);
  EXPECT_NE(
      line.find("| holds: holds on 2 of 2 | planar_dnl_case1_unilateral → **does not hold** |"),
      std::string::npos)
      << line;
  // 2a judges no run with a variant.
  const std::size_t row2a = md.find("| **2a** ");
  EXPECT_NE(md.substr(row2a, md.find('\n', row2a) - row2a).find("| — |"), std::string::npos);
  // The variants table, and the per-claim details of the variant.
  EXPECT_NE(md.find("## Stress variants"), std::string::npos);
  EXPECT_NE(
      md.find("| planar_dnl_case1_unilateral | planar_dnl_case1 | contact model | it chatters "
              "| diverged | 3.07 |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| planar_dnl_case1_unilateral | planar_dnl_case1 | holds | **does not hold** "
                    "| **does not hold** | diverged at t = 3.07 s |"),
            std::string::npos);
  // Without variants the column is there, empty, and the variants section says why.
  const std::string none =
      puma::claims::claims_markdown(puma::claims::evaluate_claims_table(reference_set(), {}), c);
  EXPECT_NE(none.find("| reference configuration | stress variants |"), std::string::npos);
  EXPECT_NE(none.find("No stress variant was run"), std::string::npos);
}

TEST(ClaimsTableReport, TerminalTableHasTheTwoColumnsAndTheVariantsLegend) {
  const puma::claims::ClaimsTable t =
      puma::claims::evaluate_claims_table(reference_set(), {chattering_variant()});
  const std::string s = puma::claims::claims_terminal_table(t);
  EXPECT_EQ(
      s.rfind("id   reference                     stress variants  measured (reference)\n", 0), 0u)
      << s;
  EXPECT_NE(s.find("\n11   holds                         V1 fails         holds on 2 of 2\n"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("\n2a   holds                         -                "), std::string::npos)
      << s;
  EXPECT_NE(s.find("\nV1 planar_dnl_case1_unilateral (for planar_dnl_case1): demonstrates its "
                   "finding: yes; diverged; contact model\n"),
            std::string::npos)
      << s;
}

}  // namespace
