#include "report_document.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "puma560/model/model.hpp"
#include "puma560/output/number_format.hpp"

namespace puma::cli {

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return "";
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> step_figure_files(const ReportStep& step, const fs::path& dir) {
  std::vector<fs::path> files;
  if (step.name == "figures") {
    for (const fs::path& claims : {dir / "thesis_claims", dir / "thesis_claims" / "variants"}) {
      if (!fs::is_directory(claims)) continue;
      std::vector<fs::path> runs;
      for (const auto& e : fs::directory_iterator(claims))
        if (e.is_directory() && fs::is_directory(e.path() / "figures")) runs.push_back(e.path());
      std::sort(runs.begin(), runs.end());
      for (const fs::path& run : runs) {
        std::vector<fs::path> pngs;
        for (const auto& f : fs::directory_iterator(run / "figures"))
          if (f.path().extension() == ".png") pngs.push_back(f.path());
        std::sort(pngs.begin(), pngs.end());
        files.insert(files.end(), pngs.begin(), pngs.end());
      }
    }
    return files;
  }
  for (const std::string& f : step.figures)
    if (fs::exists(dir / step.name / f)) files.push_back(dir / step.name / f);
  return files;
}

std::string headline_value_text(const Json& v) {
  if (v.is_null()) return "n/a";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number_float()) return significant(v.get<double>(), 4);  // summary.json keeps 17
  if (v.is_string()) return v.get<std::string>();
  if (v.is_object()) {  // e.g. variant name -> finding demonstrated: "a: yes, b: no"
    if (v.empty()) return "none";
    std::string s;
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (!s.empty()) s += ", ";
      s += it.key();
      s += ": ";
      s += headline_value_text(it.value());
    }
    return s;
  }
  return v.dump();
}

namespace {

// A headline as one Markdown table cell: a value of several lines (worst_case's verdicts)
// joined with "; " (a newline would end the table row), a pipe escaped.
std::string markdown_cell(const std::string& text) {
  std::string cell;
  std::size_t end = text.size();
  while (end > 0 && text[end - 1] == '\n') --end;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n')
      cell += "; ";
    else if (text[i] == '|')
      cell += "\\|";
    else
      cell += text[i];
  }
  return cell;
}

}  // namespace

std::string status_word(const std::string& s) {
  if (s == "pass") return "PASS";
  if (s == "fail") return "FAIL";
  if (s == "ran") return "ran";
  return "ERROR";
}

bool outcome_ok(const StepOutcome& o) { return o.status == "pass" || o.status == "ran"; }

Json report_summary(const std::vector<ReportStep>& steps, const std::vector<StepOutcome>& outcomes,
                    const ReportSettings& settings) {
  Json j;
  j["format"] = "puma560-report/1";
  j["program"] = "puma report";
  j["version"] = PUMA_VERSION;
  j["commit"] = PUMA_GIT_COMMIT;
  j["settings"] = {{"quick", settings.quick}, {"threads", settings.threads}};
  bool pass = true;
  Json js = Json::array();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const ReportStep& s = steps[i];
    const StepOutcome& o = outcomes[i];
    pass = pass && outcome_ok(o);
    Json h = Json::array();
    Json doc;
    if (!s.json.empty()) {
      const std::string text = read_file(fs::path(settings.out_dir) / s.name / s.json);
      doc = Json::parse(text, nullptr, false);
    }
    for (const Headline& hl : s.headlines) {
      Json v;  // null when the file or the key is missing
      if (!doc.is_discarded() && !doc.is_null()) {
        const Json::json_pointer ptr(hl.pointer);
        if (doc.contains(ptr)) v = doc.at(ptr);
      }
      h.push_back({{"label", hl.label},
                   {"value", v},
                   {"unit", hl.unit},
                   {"source", s.json + "#" + hl.pointer}});
    }
    js.push_back({{"name", s.name},
                  {"title", s.title},
                  {"kind", s.kind == StepKind::check ? "check" : "analysis"},
                  {"status", o.status},
                  {"exit_code", o.exit_code},
                  {"message", o.message},
                  {"headlines", h}});
  }
  j["pass"] = pass;
  j["steps"] = js;
  return j;
}

std::string report_markdown_document(const Json& summary, const std::vector<ReportStep>& steps,
                                     const std::string& dir) {
  std::ostringstream s;
  s << "# PUMA 560 reference tool: verification report\n\n"
    << "Result: **" << (summary.at("pass").get<bool>() ? "PASS" : "FAIL") << "** — version "
    << summary.at("version").get<std::string>() << ", commit `"
    << summary.at("commit").get<std::string>() << "`"
    << (summary.at("settings").at("quick").get<bool>() ? ", quick settings" : ", default settings")
    << ".\n\n"
    << "| step | kind | result | headline |\n|---|---|---|---|\n";
  for (const Json& st : summary.at("steps")) {
    std::string head;
    for (const Json& h : st.at("headlines"))
      head +=
          (head.empty() ? "" : "; ") + h.at("label").get<std::string>() + " " +
          headline_value_text(h.at("value")) +
          (h.at("unit").get<std::string>().empty() ? "" : " " + h.at("unit").get<std::string>());
    s << "| [" << st.at("title").get<std::string>() << "](#" << st.at("name").get<std::string>()
      << ") | " << st.at("kind").get<std::string>() << " | " << status_word(st.at("status"))
      << " | " << markdown_cell(head) << " |\n";
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const ReportStep& step = steps[i];
    const Json& st = summary.at("steps").at(i);
    s << "\n## " << step.title << "\n\n"
      << "Result: " << status_word(st.at("status"))
      << (st.at("message").get<std::string>().empty() ? ""
                                                      : " — " + st.at("message").get<std::string>())
      << ". Files: `" << step.name << "/`.\n\n";
    for (const std::string& md : step.markdown) {
      std::string text = read_file(fs::path(dir) / step.name / md);
      // Shift the program's headings one level down.
      std::string shifted;
      std::istringstream in(text);
      for (std::string line; std::getline(in, line);)
        shifted += (line.rfind('#', 0) == 0 ? "#" : "") + line + "\n";
      s << shifted << "\n";
    }
    for (const fs::path& f : step_figure_files(step, dir)) {
      const std::string rel = fs::relative(f, dir).string();
      s << "![" << rel << "](" << rel << ")\n";
    }
  }
  return s.str();
}

}  // namespace puma::cli
