// The one JSON parser of the project's data files (model data, scenarios, check-dh's
// reading, the golden manifest, the variants manifest): nlohmann::json::parse made strict
// where it is silently lenient, so that a file has exactly one meaning.
//   - A key repeated in one object is an error (nlohmann keeps the last one: a scenario with
//     two end_time_s would run with whichever came second).
//   - A NUL byte anywhere is an error (nlohmann's lexer takes NUL for the end of the input
//     and ignores every byte after it).
//   - Nesting deeper than kMaxJsonDepth levels is an error (no data file nests more than 6;
//     a pathological "[[[[..." would otherwise cost memory and make recursive readers such
//     as json::flatten overflow the stack).
//   - As with nlohmann's strict parse: syntax errors, trailing garbage and numbers beyond
//     the range of a double (1e999) are errors.
// Internal to lib/ and the programs (nlohmann_json is a private dependency of the library).
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace puma::io {

// Objects and arrays nested in one another, at most.
inline constexpr int kMaxJsonDepth = 64;

namespace detail {

// Where the parser is: the key path (joints[2].dh.a_prev_m) and each open object's keys.
struct JsonFrame {
  bool array = false;
  long long index = -1;          // arrays: the element being read
  std::string key{};             // objects: the key being read
  std::set<std::string> keys{};  // objects: the keys seen so far
};

inline std::string json_path(const std::vector<JsonFrame>& frames) {
  std::string p;
  for (const JsonFrame& f : frames) {
    if (f.array)
      p += "[" + std::to_string(f.index) + "]";
    else
      p += (p.empty() ? "" : ".") + f.key;
  }
  return p;
}

}  // namespace detail

// Parses `text` as one JSON document. Throws Error (ModelError, ScenarioError, ...) with a
// message that starts with `origin`:
//   ORIGIN: not valid JSON: <the parser's message>   (syntax, trailing garbage, overflow)
//   ORIGIN: not valid JSON: a NUL byte at byte N
//   ORIGIN: not valid JSON: nested deeper than 64 levels
//   ORIGIN: key 'simulation.end_time_s': duplicate key
// Json is nlohmann::json or nlohmann::ordered_json.
template <class Error, class Json = nlohmann::json>
Json parse_strict_json(std::string_view text, const std::string& origin) {
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos)
    throw Error(origin + ": not valid JSON: a NUL byte at byte " + std::to_string(nul));
  std::vector<detail::JsonFrame> frames;
  const auto next_element = [&frames] {
    if (!frames.empty() && frames.back().array) ++frames.back().index;
  };
  const typename Json::parser_callback_t callback =
      [&](int depth, typename Json::parse_event_t event, Json& parsed) {
        using Event = typename Json::parse_event_t;
        // `depth` of a start event counts the objects and arrays around it.
        if ((event == Event::object_start || event == Event::array_start) && depth >= kMaxJsonDepth)
          throw Error(origin + ": not valid JSON: nested deeper than " +
                      std::to_string(kMaxJsonDepth) + " levels");
        switch (event) {
          case Event::object_start:
            next_element();
            frames.push_back({});
            break;
          case Event::array_start:
            next_element();
            frames.push_back({.array = true});
            break;
          case Event::object_end:
          case Event::array_end:
            if (!frames.empty()) frames.pop_back();
            break;
          case Event::key: {
            detail::JsonFrame& f = frames.back();
            f.key = parsed.template get<std::string>();
            if (!f.keys.insert(f.key).second)
              throw Error(origin + ": key '" + detail::json_path(frames) + "': duplicate key");
            break;
          }
          case Event::value: next_element(); break;
        }
        return true;
      };
  try {
    return Json::parse(text, callback);
  } catch (const typename Json::exception& e) {  // syntax errors, numbers overflowing a double
    throw Error(origin + ": not valid JSON: " + e.what());
  }
}

}  // namespace puma::io
