// The worst-case step on the report page: its verdicts as a table and a one-line headline,
// read from worst_case.json's problems (the gain (3.27) each worst model error needs against
// the thesis' gain), instead of the program's verdict lines.
#include <algorithm>
#include <map>
#include <tuple>

#include "report_page_parts.hpp"

namespace puma::cli::page {

namespace fs = std::filesystem;

namespace {

// One verdict: a task, a law, a state set and a model-error box, over its directions.
struct Verdict {
  std::string task, law, state_set;
  double box_percent = 0;
  double worst_ratio = 0;  // max over directions of required gain / thesis gain
  double required_gain = 0, thesis_gain = 0;
  std::string direction;  // where the worst ratio is
};

std::vector<Verdict> verdicts(const fs::path& dir) {
  const Json j = read_json_file(dir / "worst_case" / "worst_case.json");
  std::vector<Verdict> out;
  if (j.is_discarded() || !j.contains("problems")) return out;
  std::map<std::tuple<std::string, std::string, std::string, double>, std::size_t> index;
  for (const Json& p : j.at("problems")) {
    if (!p.value("thesis_gain", Json()).is_number() ||
        !p.value("required_gain_3_27", Json()).is_number())
      continue;
    const auto key = std::make_tuple(p.value("task", ""), p.value("law", ""),
                                     p.value("state_set", ""), p.value("box_percent", 0.0));
    auto [it, fresh] = index.emplace(key, out.size());
    if (fresh)
      out.push_back({.task = std::get<0>(key),
                     .law = std::get<1>(key),
                     .state_set = std::get<2>(key),
                     .box_percent = std::get<3>(key)});
    Verdict& v = out[it->second];
    const double gain = p.at("thesis_gain").get<double>();
    const double required = p.at("required_gain_3_27").get<double>();
    if (gain > 0 && required / gain >= v.worst_ratio) {
      v.worst_ratio = required / gain;
      v.required_gain = required;
      v.thesis_gain = gain;
      v.direction = p.value("direction", "");
    }
  }
  return out;
}

}  // namespace

std::string worst_case_headline(const fs::path& dir) {
  const std::vector<Verdict> vs = verdicts(dir);
  if (vs.empty()) return "";
  const auto enough =
      std::count_if(vs.begin(), vs.end(), [](const Verdict& v) { return v.worst_ratio <= 1; });
  const auto worst = std::max_element(vs.begin(), vs.end(), [](const Verdict& a, const Verdict& b) {
    return a.worst_ratio < b.worst_ratio;
  });
  return fill("headline_item",
              {{"label", "thesis gain enough"},
               {"value", std::to_string(enough) + " of " + std::to_string(vs.size())},
               {"unit", "cases; worst needs " + number_text(worst->worst_ratio) + "× (" +
                            worst->task + " " + worst->law + ", " + worst->state_set + ", " +
                            number_text(worst->box_percent) + " %)"}});
}

std::string worst_case_table(const fs::path& dir) {
  std::vector<std::vector<std::string>> rows;
  for (const Verdict& v : verdicts(dir))
    rows.push_back({text(v.task), text(v.law), text(v.state_set), text(number_text(v.box_percent)),
                    text(number_text(v.thesis_gain)), text(number_text(v.required_gain)),
                    text(v.direction), text(number_text(v.worst_ratio) + "×"),
                    v.worst_ratio <= 1 ? badge("yes", "enough") : badge("no", "NOT enough")});
  if (rows.empty()) return "";
  return fill(
      "titled_table",
      {{"title", "Verdicts: the gain (3.27) the worst model error needs"},
       {"table", table_html({"task", "law", "states", "model error ± %", "thesis gain",
                             "needed gain", "worst direction", "needed / thesis", "verdict"},
                            rows)}});
}

}  // namespace puma::cli::page
