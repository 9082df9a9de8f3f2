#include "report_document.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "markdown_html.hpp"
#include "puma560/model/model.hpp"
#include "puma560/output/number_format.hpp"

namespace puma::cli {

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return "";
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The step's figure files, in order: the listed names, and for the figures step every PNG
// under thesis_claims/<run>/figures/, then thesis_claims/variants/<run>/figures/.
std::vector<fs::path> figure_files(const ReportStep& step, const fs::path& dir) {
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

std::string base64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += t[(v >> 6) & 63];
    out += t[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? t[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// An SVG file as inline markup (its XML declaration and DOCTYPE dropped).
std::string inline_svg(const std::string& svg) {
  const std::size_t start = svg.find("<svg");
  return start == std::string::npos ? "" : svg.substr(start);
}

std::string value_text(const Json& v) {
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
      s += value_text(it.value());
    }
    return s;
  }
  return v.dump();
}

std::string status_word(const std::string& s) {
  if (s == "pass") return "PASS";
  if (s == "fail") return "FAIL";
  if (s == "ran") return "ran";
  return "ERROR";
}

}  // namespace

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
          value_text(h.at("value")) +
          (h.at("unit").get<std::string>().empty() ? "" : " " + h.at("unit").get<std::string>());
    s << "| [" << st.at("title").get<std::string>() << "](#" << st.at("name").get<std::string>()
      << ") | " << st.at("kind").get<std::string>() << " | " << status_word(st.at("status"))
      << " | " << head << " |\n";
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
    for (const fs::path& f : figure_files(step, dir)) {
      const std::string rel = fs::relative(f, dir).string();
      s << "![" << rel << "](" << rel << ")\n";
    }
  }
  return s.str();
}

std::string report_html_document(const Json& summary, const std::vector<ReportStep>& steps,
                                 const std::string& dir) {
  const bool pass = summary.at("pass").get<bool>();
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>PUMA 560 verification report</title>\n<style>\n"
    << "body{font-family:sans-serif;max-width:1200px;margin:1em auto;padding:0 1em;color:#222}\n"
    << "table{border-collapse:collapse;margin:0.5em 0;font-size:0.9em}td,th{border:1px solid #bbb;"
       "padding:2px 6px;text-align:left;vertical-align:top}th{background:#eee}\n"
    << ".badge{display:inline-block;padding:2px "
       "8px;border-radius:4px;font-weight:bold;color:#fff}\n"
    << ".pass,.ran{background:#2a7d2a}.fail,.error{background:#b22222}\n"
    << "#result{font-size:1.4em;padding:0.4em;border-radius:6px;color:#fff}\n"
    << "pre{background:#f6f6f6;padding:0.5em;overflow-x:auto;font-size:0.85em}\n"
    << "figure{display:inline-block;margin:0.3em}figure img,figure "
       "svg{max-width:560px;height:auto}\n"
    << "section{border-top:2px solid #ccc;margin-top:1.5em}\n</style>\n</head>\n<body>\n"
    << "<h1>PUMA 560 reference tool: verification report</h1>\n"
    << "<div id=\"result\" class=\"" << (pass ? "pass" : "fail") << "\">"
    << (pass ? "PASS" : "FAIL") << ": every step "
    << (pass ? "ran and every check passed" : "did not pass, see the table") << "</div>\n"
    << "<p>Version " << html_escape(summary.at("version").get<std::string>()) << ", commit <code>"
    << html_escape(summary.at("commit").get<std::string>()) << "</code>, "
    << (summary.at("settings").at("quick").get<bool>() ? "quick settings" : "default settings")
    << ". Generated by <code>puma report</code> from the JSON and Markdown files of each step "
       "(machine-readable: <code>summary.json</code>).</p>\n"
    << "<table "
       "id=\"steps\">\n<thead><tr><th>step</th><th>kind</th><th>result</th><th>headline</th></tr></"
       "thead>\n<tbody>\n";
  for (const Json& st : summary.at("steps")) {
    const std::string status = st.at("status");
    std::string head;
    for (const Json& x : st.at("headlines"))
      head += (head.empty() ? "" : "<br>") + html_escape(x.at("label").get<std::string>()) +
              ": <b>" + html_escape(value_text(x.at("value"))) + "</b> " +
              html_escape(x.at("unit").get<std::string>());
    h << "<tr><td><a href=\"#" << html_escape(st.at("name")) << "\">" << html_escape(st.at("title"))
      << "</a></td><td>" << html_escape(st.at("kind")) << "</td><td><span class=\"badge "
      << html_escape(status) << "\">" << status_word(status) << "</span></td><td>" << head
      << "</td></tr>\n";
  }
  h << "</tbody>\n</table>\n";
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const ReportStep& step = steps[i];
    const Json& st = summary.at("steps").at(i);
    const std::string status = st.at("status");
    h << "<section id=\"" << html_escape(step.name) << "\">\n<h2>" << html_escape(step.title)
      << " <span class=\"badge " << html_escape(status) << "\">" << status_word(status)
      << "</span></h2>\n";
    if (!st.at("message").get<std::string>().empty())
      h << "<p>" << html_escape(st.at("message").get<std::string>()) << "</p>\n";
    const std::string stdout_text = read_file(fs::path(dir) / step.name / "stdout.txt");
    if (!stdout_text.empty())
      h << "<details open><summary>Program summary (stdout)</summary><pre>"
        << html_escape(stdout_text) << "</pre></details>\n";
    for (const std::string& md : step.markdown) {
      const std::string text = read_file(fs::path(dir) / step.name / md);
      if (!text.empty()) h << markdown_to_html(text, 2, step.name + "-");
    }
    const std::vector<fs::path> figs = figure_files(step, dir);
    if (!figs.empty()) {
      h << "<details" << (step.name == "figures" ? "" : " open") << "><summary>Figures ("
        << figs.size() << ")</summary>\n";
      for (const fs::path& f : figs) {
        const std::string bytes = read_file(f);
        const std::string rel = fs::relative(f, dir).string();
        h << "<figure>";
        if (f.extension() == ".svg")
          h << inline_svg(bytes);
        else
          h << "<img alt=\"" << html_escape(rel) << "\" src=\"data:image/png;base64,"
            << base64(bytes) << "\">";
        h << "<figcaption>" << html_escape(rel) << "</figcaption></figure>\n";
      }
      h << "</details>\n";
    }
    h << "</section>\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace puma::cli
