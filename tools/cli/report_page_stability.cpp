// The stability-boundary key figure of the report page: the interval of environment
// stiffness k_e over which the force loop (3.28) is stable at the thesis' gains, per
// experiment, continuous and sampled, drawn from gain_margins.json (cases[].k_e_stable_interval)
// on a log axis with the thesis' k_e marked. Only the thesis configuration is drawn (the
// scenario's own sensor reading, task point 0, exact model); the step's section has the rest.
#include <cmath>

#include "puma560/output/number_format.hpp"
#include "report_page_parts.hpp"

namespace puma::cli::page {

namespace fs = std::filesystem;

namespace {

struct Interval {
  std::string label;
  bool stable_at_thesis = false;
  double lower_N_m = 0, upper_N_m = 0;
  bool lower_bounded = false, upper_bounded = false;
};

std::vector<Interval> intervals(const Json& j) {
  std::vector<Interval> out;
  for (const Json& c : j.value("cases", Json::array())) {
    if (!c.value("scenario_reading", false) || c.value("task_point", -1) != 0 ||
        c.value("model_error_percent", -1.0) != 0.0)
      continue;
    for (const Json& k : c.value("k_e_stable_interval", Json::array())) {
      const double ts = k.value("sample_period_s", 0.0);
      out.push_back({.label = c.value("scenario", "") + ", " +
                              (ts == 0 ? std::string("continuous") : number_text(ts * 1e3) + " ms"),
                     .stable_at_thesis = k.value("thesis_k_e_stable", false),
                     .lower_N_m = k.value("lower_N_m", 0.0),
                     .upper_N_m = k.value("upper_N_m", 0.0),
                     .lower_bounded = k.value("lower_bounded", false),
                     .upper_bounded = k.value("upper_bounded", false)});
    }
  }
  return out;
}

std::string num(double v) { return puma::fixed(v, 1); }

// The SVG: one row per interval, a bar from the lower to the upper stable k_e (open-ended
// bars run to the axis' end), the thesis' k_e as a dashed line.
std::string boundary_svg(const std::vector<Interval>& rows, double thesis_k_e_N_m) {
  constexpr double kLeft = 330, kWidth = 560, kTop = 40, kRow = 22, kDecadeLo = 1, kDecadeHi = 7;
  const double height = kTop + kRow * static_cast<double>(rows.size()) + 50;
  auto x = [&](double k_e) {
    const double d = std::clamp(std::log10(std::max(k_e, 1.0)), kDecadeLo, kDecadeHi);
    return kLeft + (d - kDecadeLo) / (kDecadeHi - kDecadeLo) * kWidth;
  };
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 920 " + num(height) +
                  "\" width=\"920\" height=\"" + num(height) +
                  "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  const double bottom = kTop + kRow * static_cast<double>(rows.size());
  for (double d = kDecadeLo; d <= kDecadeHi; ++d) {
    const double xd = x(std::pow(10.0, d));
    s += "<line x1=\"" + num(xd) + "\" y1=\"" + num(kTop - 6) + "\" x2=\"" + num(xd) + "\" y2=\"" +
         num(bottom) + "\" stroke=\"#ddd\"/>\n<text x=\"" + num(xd) + "\" y=\"" + num(bottom + 16) +
         "\" text-anchor=\"middle\">1e" + std::to_string(int(d)) + "</text>\n";
  }
  s += "<text x=\"" + num(kLeft + kWidth / 2) + "\" y=\"" + num(bottom + 36) +
       "\" text-anchor=\"middle\">environment stiffness k_e (N/m), log scale</text>\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Interval& r = rows[i];
    const double y = kTop + kRow * static_cast<double>(i);
    s += "<text x=\"" + num(kLeft - 8) + "\" y=\"" + num(y + 14) + "\" text-anchor=\"end\">" +
         text(r.label) + "</text>\n";
    if (!r.stable_at_thesis && !r.lower_bounded && !r.upper_bounded) {
      s += "<text x=\"" + num(kLeft + 4) + "\" y=\"" + num(y + 14) +
           "\" fill=\"#b22222\">unstable at the thesis k_e (no stable interval found)</text>\n";
      continue;
    }
    const double x0 = r.lower_bounded ? x(r.lower_N_m) : kLeft;
    const double x1 = r.upper_bounded ? x(r.upper_N_m) : kLeft + kWidth;
    s += "<rect x=\"" + num(x0) + "\" y=\"" + num(y + 4) + "\" width=\"" + num(x1 - x0) +
         "\" height=\"13\" fill=\"" + (r.stable_at_thesis ? "#7fbf7f" : "#e8a0a0") + "\"/>\n";
    if (!r.upper_bounded)
      s += "<text x=\"" + num(x1 - 4) + "\" y=\"" + num(y + 14) +
           "\" text-anchor=\"end\">&#8594; beyond</text>\n";
  }
  const double xt = x(thesis_k_e_N_m);
  s += "<line x1=\"" + num(xt) + "\" y1=\"" + num(kTop - 10) + "\" x2=\"" + num(xt) + "\" y2=\"" +
       num(bottom) + "\" stroke=\"#b22222\" stroke-dasharray=\"5 3\"/>\n<text x=\"" + num(xt) +
       "\" y=\"" + num(kTop - 14) +
       "\" text-anchor=\"middle\" fill=\"#b22222\">thesis k_e = " + number_text(thesis_k_e_N_m) +
       " N/m</text>\n</svg>";
  return s;
}

}  // namespace

std::string stability_boundary(const fs::path& dir) {
  const Json j = read_json_file(dir / "gain_margins" / "gain_margins.json");
  if (j.is_discarded() || !j.is_object()) return "";
  const std::vector<Interval> rows = intervals(j);
  if (rows.empty()) return "";
  const double thesis_k_e = j.value("settings", Json::object()).value("thesis_k_e_N_m", 2000.0);
  return fill("figure_group",
              {{"class", ""},
               {"title", "Force-loop stability boundary: the stable k_e at the thesis gains"},
               {"figures",
                fill("figure_svg", {{"class", "wide"},
                                    {"svg", boundary_svg(rows, thesis_k_e)},
                                    {"caption",
                                     "gain_margins/gain_margins.json, cases[].k_e_stable_interval: "
                                     "the scenario's sensor reading, task point 0, exact model; "
                                     "green: stable at the thesis k_e"}})}});
}

}  // namespace puma::cli::page
