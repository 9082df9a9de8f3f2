// The study's JSON, Markdown and histogram figures (report.hpp).
#include "report.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "markdown_table.hpp"
#include "puma560/output/number_format.hpp"
#include "quantiles.hpp"

namespace puma::monte_carlo {
namespace {

using nlohmann::ordered_json;

constexpr const char* kQuantileKeys[] = {"min", "p5", "p25", "p50", "p75", "p95", "max"};
constexpr int kBins = 20;

std::string cell(const MetricSummary& m) {
  if (m.count == 0) return "n/a";
  return significant(m.quantiles[3], 3) + " [" + significant(m.quantiles[1], 3) + ", " +
         significant(m.quantiles[5], 3) + "] (max " + significant(m.quantiles[6], 3) + ")";
}

ordered_json metric_json(const MetricSummary& m) {
  ordered_json q = ordered_json::object();
  for (std::size_t k = 0; k < 7; ++k)
    q[kQuantileKeys[k]] = m.count == 0 ? ordered_json() : ordered_json(m.quantiles[k]);
  return {{"count", m.count}, {"quantiles", q}};
}

ordered_json check_json(const ResidualCheck& c) {
  return {{"experiment", c.experiment},
          {"percent", c.percent},
          {"direction", c.direction},
          {"draws_checked", c.draws_checked},
          {"outside_inertia_constraint", c.outside_set},
          {"worst_case_local_max", c.bound},
          {"kkt_verified", c.kkt_verified},
          {"largest_sup_residual", c.largest_sup_residual},
          {"largest_ratio", c.largest_ratio},
          {"draw", c.index},
          {"seed", c.seed},
          {"verdict", c.verdict}};
}

std::size_t count_verdict(const std::vector<ResidualCheck>& checks, const std::string& prefix) {
  return static_cast<std::size_t>(std::count_if(checks.begin(), checks.end(), [&](const auto& c) {
    return c.verdict.rfind(prefix, 0) == 0;
  }));
}

// One histogram panel at (x0, y0), w x h.
std::string panel_svg(const MetricInfo& info, const MetricSummary& m, double x0, double y0,
                      double w, double h) {
  std::string s = fmt::format(
      "<g transform=\"translate({},{})\">\n<text x=\"0\" y=\"14\" font-size=\"13\">{} [{}]"
      "</text>\n",
      x0, y0, info.label, info.unit);
  const double top = 22, plot_h = h - top - 34;
  s += fmt::format(
      "<rect x=\"0\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" "
      "stroke=\"#888\"/>\n",
      top, w, plot_h);
  if (m.count == 0) {
    s += fmt::format(
        "<text x=\"8\" y=\"{}\" font-size=\"12\">no completed run measured it</text>"
        "\n</g>\n",
        top + 20);
    return s;
  }
  const double lo = m.values.front(), hi = m.values.back();
  const double width = hi > lo ? (hi - lo) / kBins : 1.0;
  std::vector<int> bins(kBins, 0);
  for (const double v : m.values)
    ++bins[std::size_t(std::min(kBins - 1, int(std::floor((v - lo) / width))))];
  const int peak = *std::max_element(bins.begin(), bins.end());
  for (int b = 0; b < kBins; ++b) {
    const double bh = plot_h * bins[std::size_t(b)] / peak;
    s += fmt::format(
        "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" "
        "fill=\"#4477aa\"/>\n",
        w * b / kBins, top + plot_h - bh, w / kBins, bh);
  }
  const double y_axis = top + plot_h + 14;
  s += fmt::format("<text x=\"0\" y=\"{}\" font-size=\"11\">{}</text>\n", y_axis,
                   significant(lo, 3));
  s += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"end\">{}</text>\n", w,
                   y_axis, significant(hi, 3));
  s += fmt::format(
      "<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\">n = {}, "
      "median {}, highest bin {}</text>\n</g>\n",
      w / 2, y_axis + 14, m.count, significant(m.quantiles[3], 3), peak);
  return s;
}

}  // namespace

const std::vector<MetricInfo>& metric_infos() {
  static const std::vector<MetricInfo> infos = {
      {"settled_rms_force_error_N", "settled RMS |F - F^d|", "N",
       &DrawMetrics::settled_rms_force_error_N, true},
      {"settled_max_tangential_error_m", "settled max tangential error", "m",
       &DrawMetrics::settled_max_tangential_error_m, true},
      {"free_max_position_error_m", "free-phase max |p^d - p|", "m",
       &DrawMetrics::free_max_position_error_m, false},
      {"peak_torque_ratio", "peak |tau| / limit", "1", &DrawMetrics::peak_torque_ratio, false}};
  return infos;
}

std::vector<LevelSummary> summarise(const StudySettings& s, const std::vector<Draw>& draws) {
  std::vector<LevelSummary> out;
  for (const ExperimentFile& e : s.experiments) {
    for (const int x : s.percents) {
      LevelSummary l{.experiment = e.name, .percent = x};
      std::vector<std::vector<double>> values(metric_infos().size());
      for (const Draw& d : draws) {
        if (d.experiment != e.name || d.percent != x) continue;
        ++l.draws;
        const DrawMetrics& m = d.metrics;
        if (m.status == "diverged") ++l.diverged;
        if (m.status == "failed") ++l.failed;
        if (m.status != "completed") continue;
        ++l.completed;
        for (std::size_t k = 0; k < metric_infos().size(); ++k) {
          const MetricInfo& info = metric_infos()[k];
          const bool present = info.needs_settled ? m.settled_present
                               : info.value == &DrawMetrics::free_max_position_error_m
                                   ? m.free_present
                                   : true;
          if (present) values[k].push_back(m.*info.value);
        }
      }
      l.divergence_rate = l.draws == 0 ? 0.0 : double(l.diverged + l.failed) / double(l.draws);
      for (std::vector<double>& v : values) {
        MetricSummary ms;
        ms.count = v.size();
        std::sort(v.begin(), v.end());
        if (!v.empty()) ms.quantiles = quantiles(v);
        ms.values = std::move(v);
        l.metrics.push_back(std::move(ms));
      }
      out.push_back(std::move(l));
    }
  }
  return out;
}

std::string full_study_command() { return "build/bin/monte_carlo --samples 1000 --threads 2"; }

std::string study_json(const StudySettings& s, const std::vector<LevelSummary>& levels,
                       const std::vector<ResidualCheck>& checks, bool bounds_loaded) {
  ordered_json experiments = ordered_json::array();
  for (const ExperimentFile& e : s.experiments) experiments.push_back(e.name);
  ordered_json lv = ordered_json::array();
  for (const LevelSummary& l : levels) {
    ordered_json metrics = ordered_json::object();
    for (std::size_t k = 0; k < metric_infos().size(); ++k)
      metrics[metric_infos()[k].key] = metric_json(l.metrics[k]);
    lv.push_back({{"experiment", l.experiment},
                  {"percent", l.percent},
                  {"draws", l.draws},
                  {"completed", l.completed},
                  {"diverged", l.diverged},
                  {"failed", l.failed},
                  {"divergence_rate", l.divergence_rate},
                  {"metrics", metrics},
                  {"histogram", histogram_file(l)}});
  }
  ordered_json cj = ordered_json::array();
  for (const ResidualCheck& c : checks) cj.push_back(check_json(c));
  const std::size_t violations = count_verdict(checks, kExceeds);
  std::size_t runs = 0, not_completed = 0;
  double max_rate = 0;
  for (const LevelSummary& l : levels) {
    runs += l.draws;
    not_completed += l.diverged + l.failed;
    max_rate = std::max(max_rate, l.divergence_rate);
  }
  ordered_json settings = sampling_settings_json(s, std::move(experiments));
  settings["model_error"] =
      "each inertial parameter of the estimate times (1 + delta_k), delta_k uniform in [-x/100, "
      "x/100) (scenario model_error random_box)";
  settings["quantile_definition"] = "Hyndman-Fan 7: linear between order statistics";
  settings["metrics_over"] = "the completed draws that reached the metric's phase";
  ordered_json j = {{"format", "puma560-monte-carlo/1"},
                    {"settings", settings},
                    {"full_study_command", full_study_command()},
                    {"runs", runs},
                    {"runs_diverged_or_failed", not_completed},
                    {"largest_divergence_rate", max_rate},
                    {"residual_checks_within", count_verdict(checks, "within")},
                    {"levels", lv},
                    {"residual_checks", cj},
                    {"cross_check",
                     {{"bounds_loaded", bounds_loaded},
                      {"checked", checks.size()},
                      {"within", count_verdict(checks, "within")},
                      {"violations", violations},
                      {"no_draw_inside_inertia_constraint", count_verdict(checks, "no draw")},
                      {"no_kkt_verified_bound", count_verdict(checks, "no KKT")},
                      {"not_checked", count_verdict(checks, "not checked")}}},
                    {"pass", violations == 0}};
  return j.dump(2) + "\n";
}

std::string study_markdown(const StudySettings& s, const std::vector<LevelSummary>& levels,
                           const std::vector<ResidualCheck>& checks) {
  std::string md = "# Monte Carlo robustness study\n\n";
  md += fmt::format(
      "{} random model errors per experiment and level x (each inertial parameter of the "
      "controller's model scaled independently by 1 + delta, delta uniform within +-x %: the "
      "per-parameter box of SPEC.md's worst-case studies, not its uniform scaling by 1 + x/100), "
      "seed "
      "{}{}. Cells: median [5 %, 95 %] (max) over the completed draws. The full study (N = 1000 "
      "per experiment and x: 20 000 runs of the ten experiments, 17 min on 2 cores at 100 ms a "
      "run, about 8 h at 3 s), from the source tree after "
      "`build/bin/worst_case` (every draw's residual is checked against its "
      "reports/worst_case/worst_case.json; `--worst-case FILE` names another), into "
      "reports/monte_carlo:\n\n```sh\n{}\n```"
      "\n\nShards (`--shard K/N`, then `monte_carlo merge`): analysis/README.md.\n\n",
      s.samples, s.seed,
      s.end_time_s > 0 ? ", runs shortened to " + round_trip(s.end_time_s) + " s" : "",
      full_study_command());
  analysis::MarkdownTable t({"experiment", "x %", "draws", "diverged or failed",
                             "settled RMS force error [N]", "settled tangential error [m]",
                             "free-phase position error [m]", "peak torque / limit"});
  for (const LevelSummary& l : levels)
    t.add_row({l.experiment, std::to_string(l.percent), std::to_string(l.draws),
               fixed(100 * l.divergence_rate, 1) + " %", cell(l.metrics[0]), cell(l.metrics[1]),
               cell(l.metrics[2]), cell(l.metrics[3])});
  md += t.str();
  md +=
      "\n## Every draw's residual against worst_case's local maxima\n\n"
      "Every draw's delta lies in worst_case's box at its level. Where its estimate also keeps "
      "worst_case's inertia constraint (λ_min ≥ α on the case-1 trajectory states), its sup_t "
      "abs(f_i) over those states is compared with worst_case's largest abs(f_i) at that level, "
      "a KKT-verified *local* maximum: a draw above it (exit status 1) shows that the local "
      "maximum is not the global one. Per experiment, x and direction: the largest ratio over "
      "the draws and the draw that reaches it.\n\n";
  analysis::MarkdownTable w({"experiment", "x %", "direction", "draws (outside α)",
                             "largest sup abs(f_i) / local max", "draw", "verdict"});
  for (const ResidualCheck& c : checks)
    w.add_row(
        {c.experiment, std::to_string(c.percent), c.direction,
         std::to_string(c.draws_checked) + " (" + std::to_string(c.outside_set) + ")",
         c.bound > 0 && c.draws_checked > c.outside_set ? significant(c.largest_ratio, 3) : "n/a",
         c.draws_checked > c.outside_set ? std::to_string(c.index) : "n/a", c.verdict});
  md += w.str();
  return md;
}

std::string histogram_file(const LevelSummary& level) {
  return "histograms/" + level.experiment + "_x" + std::to_string(level.percent) + ".svg";
}

std::string histogram_svg(const LevelSummary& l) {
  const double w = 340, h = 210, pad = 20;
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} "
      "{1}\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"20\" font-size=\"15\">{3}, model error {4} %: {5} draws, {6} "
      "diverged or failed</text>\n",
      2 * w + 3 * pad, 2 * h + 40, pad, l.experiment, l.percent, l.draws, l.diverged + l.failed);
  for (std::size_t k = 0; k < metric_infos().size(); ++k)
    s += panel_svg(metric_infos()[k], l.metrics[k], pad + double(k % 2) * (w + pad),
                   30 + double(k / 2) * h, w, h - 10);
  return s + "</svg>\n";
}

}  // namespace puma::monte_carlo
