// Shared reader for the project's JSON data files (model data, scenarios): typed,
// range-checked values with errors that name the file, the key path and what was expected.
// Internal to lib/ (nlohmann_json is a private dependency of the library).
#pragma once

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "puma560/output/number_format.hpp"
#include "puma560/output/printable.hpp"

namespace puma::io {

// Reads typed, range-checked values out of a JSON tree, naming the file and the key (as a
// path such as joints[2].link.mass_kg or controller.gains.Kp[1]) in every error, which is
// thrown as `Error` (ModelError, ScenarioError, ...).
template <typename Error>
class JsonReader {
 public:
  using json = nlohmann::json;

  explicit JsonReader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error(origin_ + ": key '" + key + "': " + what);
  }

  void object(const json& v, const std::string& key) const {
    if (!v.is_object()) fail(key, "expected an object, got " + type_name(v));
  }

  // Rejects every key of `obj` not in `allowed`.
  void only(const json& obj, const std::string& key,
            std::initializer_list<std::string_view> allowed) const {
    object(obj, key);
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool ok = false;
      for (auto a : allowed) ok = ok || it.key() == a;
      if (!ok) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(join(key, it.key()), "unknown key (expected one of: " + list + ")");
      }
    }
  }

  const json& child(const json& parent, const std::string& parent_key,
                    const std::string& name) const {
    const std::string key = join(parent_key, name);
    if (!parent.is_object())
      fail(parent_key.empty() ? "(top level)" : parent_key, "expected an object");
    auto it = parent.find(name);
    if (it == parent.end()) fail(key, "missing");
    return *it;
  }

  double number(const json& parent, const std::string& parent_key, const std::string& name,
                double lo, double hi) const {
    return number_value(child(parent, parent_key, name), join(parent_key, name), lo, hi);
  }

  double number_value(const json& v, const std::string& key, double lo, double hi) const {
    if (!v.is_number())
      fail(key, "expected a number in [" + significant(lo, 10) + ", " + significant(hi, 10) +
                    "], got " + type_name(v));
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(key, "expected a finite number, got " + significant(x, 10));
    if (x < lo || x > hi)
      fail(key, "expected a number in [" + significant(lo, 10) + ", " + significant(hi, 10) +
                    "], got " + significant(x, 10));
    return x;
  }

  bool boolean(const json& parent, const std::string& parent_key, const std::string& name) const {
    const json& v = child(parent, parent_key, name);
    if (!v.is_boolean())
      fail(join(parent_key, name), "expected true or false, got " + type_name(v));
    return v.get<bool>();
  }

  // A number in (0, hi].
  double positive(const json& parent, const std::string& parent_key, const std::string& name,
                  double hi) const {
    const double x = number(parent, parent_key, name, 0.0, hi);
    if (!(x > 0))
      fail(join(parent_key, name), "expected a positive number, got " + significant(x, 10));
    return x;
  }

  std::string text(const json& parent, const std::string& parent_key,
                   const std::string& name) const {
    const json& v = child(parent, parent_key, name);
    if (!v.is_string()) fail(join(parent_key, name), "expected a string, got " + type_name(v));
    std::string s = v.get<std::string>();
    // No data file needs one, and echoed in a message a line break forges a line and a NUL
    // ("\u0000") cuts the message short.
    for (const char c : s)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        fail(join(parent_key, name),
             "expected a string without control characters, got \"" + puma::printable(s) + "\"");
    return s;
  }

  std::uint64_t unsigned_integer(const json& parent, const std::string& parent_key,
                                 const std::string& name) const {
    const json& v = child(parent, parent_key, name);
    if (!v.is_number_integer() ||
        (v.is_number_integer() && !v.is_number_unsigned() && v.get<std::int64_t>() < 0))
      fail(join(parent_key, name), "expected a non-negative integer, got " + type_name(v));
    return v.get<std::uint64_t>();
  }

  Eigen::Vector3d vector3(const json& parent, const std::string& parent_key,
                          const std::string& name, double lo, double hi) const {
    const std::string key = join(parent_key, name);
    const json& v = child(parent, parent_key, name);
    if (!v.is_array() || v.size() != 3)
      fail(key, "expected an array of 3 numbers, got " + type_name(v));
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i)
      out[i] =
          number_value(v[static_cast<std::size_t>(i)], key + "[" + std::to_string(i) + "]", lo, hi);
    return out;
  }

  // A diagonal gain: `n` positive numbers, each at most `hi`.
  std::vector<double> diagonal(const json& parent, const std::string& parent_key,
                               const std::string& name, int n, double hi) const {
    const std::string key = join(parent_key, name);
    const json& v = child(parent, parent_key, name);
    if (!v.is_array() || static_cast<int>(v.size()) != n)
      fail(key, "expected an array of " + std::to_string(n) +
                    " positive numbers (the diagonal, one per task coordinate), got " +
                    type_name(v));
    std::vector<double> out;
    for (int i = 0; i < n; ++i) {
      const std::string k = key + "[" + std::to_string(i) + "]";
      const double x = number_value(v[static_cast<std::size_t>(i)], k, 0.0, hi);
      if (!(x > 0)) fail(k, "expected a positive number, got " + significant(x, 10));
      out.push_back(x);
    }
    return out;
  }

  static std::string join(const std::string& parent, const std::string& name) {
    return parent.empty() ? name : parent + "." + name;
  }

 private:
  static std::string type_name(const json& v) {
    if (v.is_array()) return "an array of " + std::to_string(v.size());
    if (v.is_number()) return "the number " + significant(v.get<double>(), 10);
    if (v.is_string()) return "the string \"" + v.get<std::string>() + "\"";
    return std::string("a ") + v.type_name();
  }

  std::string origin_;
};

}  // namespace puma::io
