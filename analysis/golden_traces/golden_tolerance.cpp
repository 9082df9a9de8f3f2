#include "golden_tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace puma::golden {

SetTolerances derive_tolerances(const GoldenSet& reference, const std::vector<GoldenSet>& variants,
                                const ToleranceRule& rule) {
  SetTolerances t;
  t.name = reference.name;
  const int windows = window_count(reference, rule.window_s);
  for (std::size_t c = 0; c < reference.signals.size(); ++c) {
    SignalTolerance st;
    st.spread.assign(windows, 0.0);
    double scale = 1;
    for (const auto& row : reference.rows) scale = std::max(scale, std::abs(row[c]));
    for (const GoldenSet& v : variants) {
      if (v.signals != reference.signals)
        throw std::invalid_argument(reference.name +
                                    ": a variant has other signals than the reference");
      const std::size_t n = std::min(v.rows.size(), reference.rows.size());
      for (std::size_t r = 0; r < n; ++r) {
        const int w = window_of(reference, r, rule.window_s);
        st.spread[w] = std::max(st.spread[w], std::abs(v.rows[r][c] - reference.rows[r][c]));
      }
    }
    st.tolerance.resize(windows);
    for (int w = 0; w < windows; ++w)
      st.tolerance[w] = std::max(rule.safety * st.spread[w], rule.relative_floor * scale);
    t.signals[reference.signals[c]] = std::move(st);
  }
  double end_spread = 0;
  for (const GoldenSet& v : variants) {
    end_spread = std::max(end_spread, std::abs(v.end_time_s - reference.end_time_s));
    t.status_agrees = t.status_agrees && v.status == reference.status;
  }
  t.end_time_tolerance_s = std::max(rule.safety * end_spread, 1e-9);
  return t;
}

double tolerance_at(const SetTolerances& t, const GoldenSet& golden, const std::string& signal,
                    std::size_t row, const ToleranceRule& rule) {
  const auto it = t.signals.find(signal);
  if (it == t.signals.end())
    throw std::invalid_argument(t.name + ": no tolerance for '" + signal + "'");
  const std::vector<double>& tol = it->second.tolerance;
  const int w = std::min(window_of(golden, row, rule.window_s), static_cast<int>(tol.size()) - 1);
  return tol[w];
}

std::string manifest_json(const Manifest& m) {
  nlohmann::ordered_json j;
  j["format"] = "puma560-golden/1";
  j["generated"] = m.generated;
  j["rule"] = {{"safety", m.rule.safety},
               {"relative_floor", m.rule.relative_floor},
               {"window_s", m.rule.window_s}};
  j["variants"] = m.variants;
  nlohmann::ordered_json sets = nlohmann::ordered_json::object();
  for (const SetTolerances& s : m.sets) {
    nlohmann::ordered_json sj;
    sj["file"] = s.name + ".csv";
    sj["end_time_tolerance_s"] = s.end_time_tolerance_s;
    sj["status_agrees"] = s.status_agrees;
    nlohmann::ordered_json sig = nlohmann::ordered_json::object();
    for (const auto& [name, st] : s.signals)
      sig[name] = {{"tolerance", st.tolerance}, {"spread", st.spread}};
    sj["signals"] = sig;
    sets[s.name] = sj;
  }
  j["sets"] = sets;
  return j.dump(1) + "\n";
}

Manifest parse_manifest(const std::string& text, const std::string& origin) {
  Manifest m;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.at("format") != "puma560-golden/1")
      throw std::invalid_argument(origin + ": format is not puma560-golden/1");
    m.generated = j.at("generated").get<std::map<std::string, std::string>>();
    m.rule.safety = j.at("rule").at("safety").get<double>();
    m.rule.relative_floor = j.at("rule").at("relative_floor").get<double>();
    m.rule.window_s = j.at("rule").at("window_s").get<double>();
    m.variants = j.at("variants").get<std::vector<std::string>>();
    for (const auto& [name, sj] : j.at("sets").items()) {
      SetTolerances s;
      s.name = name;
      s.end_time_tolerance_s = sj.at("end_time_tolerance_s").get<double>();
      s.status_agrees = sj.at("status_agrees").get<bool>();
      for (const auto& [sig, v] : sj.at("signals").items()) {
        SignalTolerance st;
        st.tolerance = v.at("tolerance").get<std::vector<double>>();
        st.spread = v.at("spread").get<std::vector<double>>();
        if (st.tolerance.empty() || st.tolerance.size() != st.spread.size()) {
          std::string what = origin;
          what += ": set ";
          what += name;
          what += " signal ";
          what += sig;
          what += ": tolerance and spread must be non-empty and of equal length";
          throw std::invalid_argument(what);
        }
        s.signals[sig] = std::move(st);
      }
      m.sets.push_back(std::move(s));
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(origin + ": malformed manifest: " + e.what());
  }
  return m;
}

const SetTolerances& find_set(const Manifest& m, const std::string& name) {
  for (const SetTolerances& s : m.sets)
    if (s.name == name) return s;
  throw std::invalid_argument("the golden manifest has no set '" + name + "'");
}

}  // namespace puma::golden
