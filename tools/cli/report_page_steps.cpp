// The steps table, the key figures and the step sections of the report page
// (report_page_parts.hpp).
#include <algorithm>
#include <map>

#include "markdown_html.hpp"
#include "report_document.hpp"
#include "report_page_parts.hpp"

namespace puma::cli::page {

namespace fs = std::filesystem;

namespace {

// A headline value too long for a table cell (thesis_claims' finding per variant, a text of
// lines) is left out: the findings panel or the step's section shows it as a table.
constexpr std::size_t kHeadlineValueMax = 60;

std::string summary_headline(const Json& headlines) {
  std::string s;
  for (const Json& x : headlines) {
    const std::string value = headline_value_text(x.at("value"));
    if (value.size() > kHeadlineValueMax || value.find('\n') != std::string::npos) continue;
    s +=
        (s.empty() ? "" : "<br>") +
        fill("headline_item", {{"label", x.at("label")}, {"value", value}, {"unit", x.at("unit")}});
  }
  return s;
}

// The runs with figures: thesis_claims/<run>/figures, then thesis_claims/variants/<run>/figures.
std::vector<fs::path> figure_runs(const fs::path& dir, bool variants) {
  const fs::path claims = dir / "thesis_claims" / (variants ? "variants" : "");
  std::vector<fs::path> runs;
  if (!fs::is_directory(claims)) return runs;
  for (const auto& e : fs::directory_iterator(claims))
    if (e.is_directory() && fs::is_directory(e.path() / "figures")) runs.push_back(e.path());
  std::sort(runs.begin(), runs.end());
  return runs;
}

std::string figures_headline(const fs::path& dir) {
  const std::size_t reference = figure_runs(dir, false).size();
  const std::size_t variants = figure_runs(dir, true).size();
  std::size_t panels = 0;
  for (const bool v : {false, true})
    for (const fs::path& run : figure_runs(dir, v))
      for (const auto& f : fs::directory_iterator(run / "figures"))
        panels += f.path().extension() == ".png";
  return fill("headline_item",
              {{"label", "panels"},
               {"value", std::to_string(panels)},
               {"unit", "for " + std::to_string(reference) + " reference runs and " +
                            std::to_string(variants) + " stress variants"}});
}

// control_comparison.json: per task, the structures run and how their runs ended.
std::string control_comparison_headline(const fs::path& dir) {
  const Json j = read_json_file(dir / "control_comparison" / "control_comparison.json");
  if (j.is_discarded() || !j.contains("tasks") || !j.at("tasks").is_object()) return "";
  std::string s;
  for (auto task = j.at("tasks").begin(); task != j.at("tasks").end(); ++task) {
    std::map<std::string, int> statuses;
    int not_applicable = 0;
    for (const Json& row : task.value()) {
      if (row.value("applicable", false) && row.contains("metrics"))
        ++statuses[row.at("metrics").value("status", std::string("?"))];
      else
        ++not_applicable;
    }
    std::string counts;
    for (const auto& [status, n] : statuses)
      counts += (counts.empty() ? "" : ", ") + std::to_string(n) + " " + status;
    if (not_applicable) counts += ", " + std::to_string(not_applicable) + " not applicable";
    s += (s.empty() ? "" : "<br>") +
         fill("headline_item", {{"label", task.key()}, {"value", counts}, {"unit", "structures"}});
  }
  return s;
}

std::string headline(const Json& st, const fs::path& dir) {
  const std::string name = st.at("name");
  if (name == "figures") return unless_malformed([&] { return figures_headline(dir); });
  if (name == "control_comparison")
    return unless_malformed([&] { return control_comparison_headline(dir); });
  if (name == "worst_case") return unless_malformed([&] { return worst_case_headline(dir); });
  return summary_headline(st.at("headlines"));
}

std::string group(const std::string& css_class, const std::string& title,
                  const std::string& figures) {
  return fill("figure_group", {{"class", css_class}, {"title", title}, {"figures", figures}});
}

std::string run_name(const fs::path& run) { return run.filename().string(); }

// One force panel (Fig. 3.13.9/10) and one error panel (Fig. 3.13.8) per reference run.
std::string experiment_figures(const fs::path& dir) {
  std::string s;
  for (const fs::path& run : figure_runs(dir, false)) {
    std::string figs;
    for (const char* panel : {"07_forces_moments.png", "06_errors_compliance.png"})
      if (fs::exists(run / "figures" / panel))
        figs += figure_html(run / "figures" / panel,
                            fs::relative(run / "figures" / panel, dir).string()) +
                "\n";
    if (!figs.empty()) s += group("experiment", run_name(run), figs);
  }
  return s;
}

std::string single_figure(const fs::path& file, const fs::path& dir, const std::string& title,
                          bool wide = true) {
  if (!fs::exists(file)) return "";
  return group("", title, figure_html(file, fs::relative(file, dir).string(), wide));
}

// The figures of a step, shown.
std::string step_figures(const ReportStep& step, const std::string& dir) {
  std::string figs;
  for (const fs::path& f : step_figure_files(step, dir))
    figs += figure_html(f, fs::relative(f, dir).string()) + "\n";
  return figs.empty() ? "" : group("", "Figures", figs);
}

// The figures step: every panel of every run, one collapsed group per run (the key figures
// above show the force and error panels of the reference runs).
std::string panels_per_run(const ReportStep& step, const std::string& dir) {
  std::string s, figs;
  fs::path run;
  std::size_t panels = 0;
  auto flush = [&] {
    if (figs.empty()) return;
    s += fill("collapsed", {{"summary", fs::relative(run, dir).string() + ": " +
                                            std::to_string(panels) + " panels"},
                            {"content", fill("block", {{"class", "figures"}, {"content", figs}})}});
    figs.clear();
    panels = 0;
  };
  for (const fs::path& f : step_figure_files(step, dir)) {
    const fs::path folder = f.parent_path().parent_path();  // <run>/figures/<panel>.png
    if (folder != run) flush();
    run = folder;
    figs += figure_html(f, fs::relative(f, dir).string()) + "\n";
    ++panels;
  }
  flush();
  return s;
}

}  // namespace

std::string step_rows(const Json& summary, const std::string& dir) {
  std::string s;
  for (const Json& st : summary.at("steps")) {
    const std::string status = st.at("status");
    s += fill("step_row", {{"name", st.at("name")},
                           {"title", st.at("title")},
                           {"kind", st.at("kind")},
                           {"status", status},
                           {"status_word", status_word(status)},
                           {"headline", headline(st, dir)}});
  }
  return s;
}

std::string unless_malformed(const std::function<std::string()>& part) {
  try {
    return part();
  } catch (const Json::exception&) {
    return "";
  }
}

std::string key_figures(const std::string& dir, const std::set<std::string>& ran) {
  const fs::path d(dir);
  std::string s;
  if (ran.count("singularity_map"))
    s += single_figure(d / "singularity_map" / "aspect_map.svg", d,
                       "Aspects and singular curves in the (θ2, θ3) joint-limit box");
  if (ran.count("workspace")) {
    const std::string workspace = single_figure(d / "workspace" / "section_arm_plane.svg", d,
                                                "Workspace: section in the arm plane", false) +
                                  single_figure(d / "workspace" / "dexterity_arm_plane.svg", d,
                                                "Workspace: dexterity in the arm plane", false);
    if (!workspace.empty()) s += fill("block", {{"class", "columns"}, {"content", workspace}});
  }
  if (ran.count("gain_margins")) s += unless_malformed([&] { return stability_boundary(d); });
  if (ran.count("thesis_claims") && ran.count("figures"))
    s += unless_malformed([&] { return experiment_figures(d); });
  if (s.empty())
    s = fill("paragraph", {{"text", "No key figure: the steps that draw them did not run."}});
  return s;
}

std::string step_sections(const Json& summary, const std::vector<ReportStep>& steps,
                          const std::string& dir) {
  std::string s;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const ReportStep& step = steps[i];
    const Json& st = summary.at("steps").at(i);
    const std::string status = st.at("status");
    const std::string message = st.at("message");
    std::string body = step.name == "worst_case" && (status == "pass" || status == "ran")
                           ? unless_malformed([&] { return worst_case_table(dir); })
                           : "";
    const std::string stdout_text = read_file(fs::path(dir) / step.name / "stdout.txt");
    if (!stdout_text.empty()) {
      const std::string pre = fill("preformatted", {{"text", stdout_text}});
      body += step.markdown.empty()
                  ? pre
                  : fill("collapsed", {{"summary", "Program summary (stdout)"}, {"content", pre}});
    }
    for (const std::string& md : step.markdown) {
      const std::string text = read_file(fs::path(dir) / step.name / md);
      if (!text.empty()) body += markdown_to_html(text, 2, step.name + "-");
    }
    body += step.name == "figures" ? panels_per_run(step, dir) : step_figures(step, dir);
    s += fill("step_section",
              {{"name", step.name},
               {"title", step.title},
               {"status", status},
               {"status_word", status_word(status)},
               {"message", message.empty() ? "" : fill("paragraph", {{"text", message}})},
               {"body", body}});
  }
  return s;
}

}  // namespace puma::cli::page
