#include "golden_tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "puma560/io/json_reader.hpp"
#include "puma560/io/strict_json.hpp"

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

namespace {

using Reader = io::JsonReader<std::invalid_argument>;

// A non-empty array of finite numbers in [0, hi] at parent.name.
std::vector<double> numbers(const Reader& r, const nlohmann::json& parent, const std::string& key,
                            const std::string& name, double hi) {
  const std::string k = Reader::join(key, name);
  const nlohmann::json& v = r.child(parent, key, name);
  if (!v.is_array() || v.empty()) r.fail(k, "expected a non-empty array of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i)
    out.push_back(r.number_value(v[i], k + "[" + std::to_string(i) + "]", 0.0, hi));
  return out;
}

SetTolerances read_set(const Reader& r, const std::string& name, const nlohmann::json& sj) {
  const std::string key = "sets." + name;
  r.only(sj, key, {"file", "end_time_tolerance_s", "status_agrees", "signals"});
  SetTolerances s;
  s.name = name;
  // The compare mode reads <name>.csv: a manifest naming another file would mislead.
  if (r.text(sj, key, "file") != name + ".csv")
    r.fail(key + ".file", "expected \"" + name + ".csv\" (the set's CSV file)");
  s.end_time_tolerance_s = r.number(sj, key, "end_time_tolerance_s", 0.0, 1e5);
  s.status_agrees = r.boolean(sj, key, "status_agrees");
  const nlohmann::json& signals = r.child(sj, key, "signals");
  r.object(signals, key + ".signals");
  for (const auto& [sig, v] : signals.items()) {
    const std::string sk = key + ".signals." + sig;
    r.only(v, sk, {"tolerance", "spread"});
    SignalTolerance st;
    st.tolerance = numbers(r, v, sk, "tolerance", 1e300);
    st.spread = numbers(r, v, sk, "spread", 1e300);
    if (st.tolerance.size() != st.spread.size())
      r.fail(sk, "expected tolerance and spread of equal length (one entry per window)");
    s.signals[sig] = std::move(st);
  }
  return s;
}

}  // namespace

Manifest parse_manifest(const std::string& text, const std::string& origin) {
  // Duplicate keys, NUL bytes and deep nesting are errors; every key is known.
  const nlohmann::json j = io::parse_strict_json<std::invalid_argument>(text, origin);
  const Reader r(origin);
  if (!j.is_object()) r.fail("(top level)", "expected a JSON object");
  r.only(j, "", {"format", "generated", "rule", "variants", "sets"});
  const std::string format = r.text(j, "", "format");
  if (format != "puma560-golden/1")
    r.fail("format", "expected \"puma560-golden/1\", got \"" + format + "\"");
  Manifest m;
  const nlohmann::json& generated = r.child(j, "", "generated");
  r.only(generated, "generated", {"commit", "compiler", "flags", "date", "reason"});
  for (const auto& [k, v] : generated.items()) m.generated[k] = r.text(generated, "generated", k);
  const nlohmann::json& rule = r.child(j, "", "rule");
  r.only(rule, "rule", {"safety", "relative_floor", "window_s"});
  m.rule.safety = r.positive(rule, "rule", "safety", 1e6);
  m.rule.relative_floor = r.number(rule, "rule", "relative_floor", 0.0, 1.0);
  m.rule.window_s = r.positive(rule, "rule", "window_s", 1e5);
  const nlohmann::json& variants = r.child(j, "", "variants");
  if (!variants.is_array()) r.fail("variants", "expected an array of strings");
  for (std::size_t i = 0; i < variants.size(); ++i) {
    if (!variants[i].is_string())
      r.fail("variants[" + std::to_string(i) + "]", "expected a string");
    m.variants.push_back(variants[i].get<std::string>());
  }
  const nlohmann::json& sets = r.child(j, "", "sets");
  r.object(sets, "sets");
  for (const auto& [name, sj] : sets.items()) m.sets.push_back(read_set(r, name, sj));
  return m;
}

void check_tolerances_fit(const SetTolerances& t, const GoldenSet& golden,
                          const ToleranceRule& rule, const std::string& origin) {
  const std::string key = origin + ": key 'sets." + t.name + ".signals";
  for (const std::string& signal : golden.signals)
    if (!t.signals.contains(signal))
      throw std::invalid_argument(key + "." + signal + "': missing (a column of the golden CSV)");
  const std::size_t windows = static_cast<std::size_t>(window_count(golden, rule.window_s));
  for (const auto& [signal, st] : t.signals) {
    if (std::find(golden.signals.begin(), golden.signals.end(), signal) == golden.signals.end())
      throw std::invalid_argument(key + "." + signal +
                                  "': unknown signal (not a column of the golden CSV)");
    if (st.tolerance.size() != windows)
      throw std::invalid_argument(
          key + "." + signal + ".tolerance': expected " + std::to_string(windows) +
          " entries, one a " + std::to_string(rule.window_s) + " s window of the golden run, got " +
          std::to_string(st.tolerance.size()));
  }
}

const SetTolerances& find_set(const Manifest& m, const std::string& name) {
  for (const SetTolerances& s : m.sets)
    if (s.name == name) return s;
  throw std::invalid_argument("the golden manifest has no set '" + name + "'");
}

}  // namespace puma::golden
