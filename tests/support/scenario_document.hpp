// Scenarios compared as their documents (scenario_to_json writes every key but `origin`): the
// same keys, strings, booleans and integers, numbers equal within a relative 1e-13 (the degree
// conversion of angles is not bit-exact). Used by the unit tests and the scenario fuzzer.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "puma560/scenario/scenario.hpp"

namespace puma::testing {

// "" when a and b are the same document, else the first difference: its key path and both
// values.
inline std::string document_difference(const nlohmann::json& a, const nlohmann::json& b,
                                       const std::string& path = "") {
  const std::string differ =
      (path.empty() ? "(top level)" : path) + ": " + a.dump() + " != " + b.dump();
  if (a.is_number() && b.is_number() && (a.is_number_float() || b.is_number_float())) {
    const double x = a.get<double>(), y = b.get<double>();
    const double scale = std::max({std::abs(x), std::abs(y), 1e-300});
    return x == y || std::abs(x - y) <= 1e-13 * scale ? "" : differ;
  }
  if (a.type() != b.type() || a.size() != b.size()) return differ;
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!b.contains(it.key())) return differ;
      const std::string d = document_difference(it.value(), b.at(it.key()),
                                                path.empty() ? it.key() : path + "." + it.key());
      if (!d.empty()) return d;
    }
    return "";
  }
  if (a.is_array()) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string d =
          document_difference(a.at(i), b.at(i), path + "[" + std::to_string(i) + "]");
      if (!d.empty()) return d;
    }
    return "";
  }
  return a == b ? "" : differ;
}

// "" when a and b are the same scenario, else the first difference of their documents.
inline std::string scenario_difference(const Scenario& a, const Scenario& b) {
  return document_difference(nlohmann::json::parse(scenario_to_json(a)),
                             nlohmann::json::parse(scenario_to_json(b)));
}

}  // namespace puma::testing
