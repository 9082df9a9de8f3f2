// The pieces of the report page (index.html): small HTML builders over the fragments of
// reports/page_template.html, and the page's parts, each a function of summary.json and the
// report folder. Internal to report_page*.cpp.
#pragma once

#include <functional>
#include <set>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "json_output.hpp"
#include "report_document.hpp"
#include "report_findings.hpp"
#include "report_page_template.hpp"
#include "report_steps.hpp"

namespace puma::cli::page {

// The fragment `name` of the page template with `slots` filled.
std::string fill(const std::string& name, const Slots& slots);

// An SVG inlined (viewBox added when missing, so CSS scales it) or a PNG as a data URI.
std::string figure_html(const std::filesystem::path& file, const std::string& caption,
                        bool wide = false);

// A table: header cells as text, body cells as HTML.
std::string table_html(const std::vector<std::string>& head,
                       const std::vector<std::vector<std::string>>& rows);

std::string badge(const std::string& css_class, const std::string& text);
std::string number_text(double v);       // 4 significant digits
std::string text(const std::string& s);  // HTML-escaped

// The parts, in page order.
std::string findings_tiles(const std::optional<ClaimsFindings>& claims);
std::string findings_tables(const std::optional<ClaimsFindings>& claims);
std::string step_rows(const Json& summary, const std::string& dir);
// The key figures of the steps in `ran` (the steps that ran and passed in this report: a
// figure left in DIR by an earlier report is not shown as this run's).
std::string key_figures(const std::string& dir, const std::set<std::string>& ran);
// `part()`, or "" when the step file it reads is not of the format it expects (a file of
// another version left in DIR): a figure or table left out, never the page.
std::string unless_malformed(const std::function<std::string()>& part);
// The stable k_e interval of the force loop per experiment (report_page_stability.cpp).
std::string stability_boundary(const std::filesystem::path& dir);
// The worst-case step's verdicts (report_page_worst_case.cpp).
std::string worst_case_headline(const std::filesystem::path& dir);
std::string worst_case_table(const std::filesystem::path& dir);
std::string step_sections(const Json& summary, const std::vector<ReportStep>& steps,
                          const std::string& dir);

}  // namespace puma::cli::page
