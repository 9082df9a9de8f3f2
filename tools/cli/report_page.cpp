// index.html of the report (report_document.hpp): reports/page_template.html filled with the
// findings panel (this file), the steps table, the key figures and one section per step
// (report_page_steps.cpp). Every number comes from summary.json or the steps' own JSON files.
#include <algorithm>
#include <set>

#include "report_document.hpp"
#include "report_page_parts.hpp"

namespace puma::cli {

namespace page {

namespace {

std::string tile(const std::string& css_class, const std::string& number,
                 const std::string& words) {
  return fill("tile", {{"class", css_class}, {"number", number}, {"text", words}});
}

std::string verdict_badge(const std::string& verdict) {
  if (verdict == "holds") return badge("holds", verdict);
  if (verdict == "does not hold") return badge("not-holding", verdict);
  return badge("other", verdict);
}

std::string titled(const std::string& title, const std::string& table) {
  return fill("titled_table", {{"title", title}, {"table", table}});
}

// 0 for "does not hold", 1 for "not evaluable ...", 2 for "holds": the order of the table.
int verdict_rank(const std::string& verdict) {
  if (verdict == "does not hold") return 0;
  return verdict == "holds" ? 2 : 1;
}

// Every claim, those that do not hold first, then those not evaluable, then those that hold.
std::string claims_table(const ClaimsFindings& f) {
  std::vector<ClaimFinding> claims = f.claims;
  std::stable_sort(claims.begin(), claims.end(), [](const ClaimFinding& a, const ClaimFinding& b) {
    return verdict_rank(a.verdict) < verdict_rank(b.verdict);
  });
  std::vector<std::vector<std::string>> rows;
  for (const ClaimFinding& c : claims)
    rows.push_back({text(c.id), text(c.text), text(c.thesis_value), verdict_badge(c.verdict),
                    text(c.measured)});
  return table_html({"claim", "the thesis says", "thesis value", "reference runs", "measured"},
                    rows);
}

std::string stopped_runs_table(const ClaimsFindings& f) {
  std::vector<std::vector<std::string>> rows;
  for (const StoppedRun& r : f.stopped_runs) {
    const bool expected = std::find(r.expected_statuses.begin(), r.expected_statuses.end(),
                                    r.status) != r.expected_statuses.end();
    const std::string kind = !r.variant ? "reference run"
                             : expected ? "stress variant, " + r.status + " as its finding expects"
                                        : "stress variant, not expected to stop";
    rows.push_back({text(r.name), text(kind), badge("fail", r.status),
                    text(number_text(r.reached_s) + " of " + number_text(r.planned_end_s)),
                    text(r.message)});
  }
  return table_html({"run", "kind", "status", "stopped at (s)", "why"}, rows);
}

std::string variants_table(const ClaimsFindings& f) {
  std::vector<std::vector<std::string>> rows;
  for (const VariantFinding& v : f.variants)
    rows.push_back({text(v.name), v.demonstrates_finding ? badge("yes", "yes") : badge("no", "no"),
                    text(v.status), text(v.choice), text(v.finding)});
  return table_html({"variant", "shows its finding", "run", "the choice it changes", "the finding"},
                    rows);
}

}  // namespace

std::string findings_tiles(const std::optional<ClaimsFindings>& claims) {
  if (!claims) return "";
  const auto holding = std::count_if(claims->claims.begin(), claims->claims.end(),
                                     [](const ClaimFinding& c) { return c.verdict == "holds"; });
  const auto not_holding =
      std::count_if(claims->claims.begin(), claims->claims.end(),
                    [](const ClaimFinding& c) { return c.verdict == "does not hold"; });
  const auto other = static_cast<long>(claims->claims.size()) - holding - not_holding;
  const auto reference_stopped =
      std::count_if(claims->stopped_runs.begin(), claims->stopped_runs.end(),
                    [](const StoppedRun& r) { return !r.variant; });
  const auto shown = std::count_if(claims->variants.begin(), claims->variants.end(),
                                   [](const VariantFinding& v) { return v.demonstrates_finding; });
  const std::string of_claims = " of " + std::to_string(claims->claims.size()) + " thesis claims ";
  std::string s =
      tile("good", std::to_string(holding), of_claims + "hold") + "\n" +
      tile(not_holding ? "bad" : "good", std::to_string(not_holding), of_claims + "do not hold") +
      "\n";
  if (other) s += tile("neutral", std::to_string(other), of_claims + "not evaluable") + "\n";
  const auto variants_stopped = static_cast<long>(claims->stopped_runs.size()) - reference_stopped;
  s += tile(reference_stopped  ? "bad"
            : variants_stopped ? "neutral"
                               : "good",
            std::to_string(claims->stopped_runs.size()),
            " runs diverged or failed: " + std::to_string(reference_stopped) + " of " +
                std::to_string(claims->reference_runs) + " reference, " +
                std::to_string(variants_stopped) + " of " +
                std::to_string(claims->variants.size()) + " stress variants");
  if (!claims->variants.empty())
    s += "\n" + tile(shown == static_cast<long>(claims->variants.size()) ? "good" : "bad",
                     std::to_string(shown) + " / " + std::to_string(claims->variants.size()),
                     "stress variants show their finding");
  return s;
}

std::string findings_tables(const std::optional<ClaimsFindings>& claims) {
  if (!claims)
    return fill("paragraph", {{"text", "The thesis claims step did not run: no claims table."}});
  std::string s = titled("The claims of Ch. 3 in the reference runs", claims_table(*claims));
  if (!claims->stopped_runs.empty())
    s += titled("Runs that diverged or failed", stopped_runs_table(*claims));
  if (!claims->variants.empty())
    s += titled("What each stress variant shows", variants_table(*claims));
  return s;
}

}  // namespace page

std::string report_html_document(const Json& summary, const std::vector<ReportStep>& steps,
                                 const std::string& dir) {
  int checks = 0, checks_passed = 0, not_ok = 0;
  std::set<std::string> ran;  // the steps that ran and passed in this report
  for (const Json& st : summary.at("steps")) {
    const std::string status = st.at("status");
    if (st.at("kind") == "check") {
      ++checks;
      checks_passed += status == "pass";
    }
    if (status == "pass" || status == "ran")
      ran.insert(st.at("name").get<std::string>());
    else
      ++not_ok;
  }
  const bool pass = summary.at("pass").get<bool>();
  // The findings come from this report's thesis_claims step only: a claims.json left in DIR
  // by an earlier report (`--only verify` into an old folder, a step that failed this time)
  // is not shown as this run's.
  const std::optional<ClaimsFindings> claims =
      ran.count("thesis_claims") ? read_claims_findings(dir) : std::nullopt;
  const bool quick = summary.at("settings").at("quick").get<bool>();
  return page::fill(
      "", {{"version", summary.at("version").get<std::string>()},
           {"commit", summary.at("commit").get<std::string>()},
           {"settings", quick ? "quick settings" : "default settings"},
           {"result_class", pass ? "pass" : "fail"},
           {"result_word", pass ? "PASS" : "FAIL"},
           {"checks_passed", std::to_string(checks_passed) + " / " + std::to_string(checks)},
           {"checks_text", pass ? "checks passed; every analysis ran"
                                : std::to_string(not_ok) + " step(s) failed or did not run"},
           {"finding_tiles", page::findings_tiles(claims)},
           {"finding_tables", page::findings_tables(claims)},
           {"step_rows", page::step_rows(summary, dir)},
           {"key_figures", page::key_figures(dir, ran)},
           {"step_sections", page::step_sections(summary, steps, dir)}});
}

}  // namespace puma::cli
