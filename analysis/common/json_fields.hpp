// A record's JSON object declared once, by its member names: the key of each member is its own
// name (units and frames are in the names), in the order listed. This is nlohmann 3.11.3's
// NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE, which also serves `ordered_json`, built from nlohmann's own
// macros: Debian 12 ships 3.11.2, whose macro defines `to_json` for the sorted `nlohmann::json`
// only, and most analysis programs write `ordered_json` so that a file reads in the order of its
// record. Only `to_json` is defined: the programs read none of these records back.
//
//   struct Settings { double sample_period_s; int seed; int threads; };
//   PUMA_JSON_FIELDS(Settings, sample_period_s, seed)  // at Settings' namespace scope (ADL)
//   ordered_json j; j["settings"] = settings;          // {"sample_period_s": ..., "seed": ...}
//
// A member left out of the list (`threads` above) is not written.
//
// Each value is converted as `j["name"] = record.name` converts it, so a record written by hand
// as {{"name", record.name}, ...} gives the same bytes. Header-only.
#pragma once

#include <nlohmann/json.hpp>

#define PUMA_JSON_FIELDS(Type, ...)                                                           \
  inline void to_json(nlohmann::ordered_json& nlohmann_json_j, const Type& nlohmann_json_t) { \
    NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(NLOHMANN_JSON_TO, __VA_ARGS__))                  \
  }                                                                                           \
  inline void to_json(nlohmann::json& nlohmann_json_j, const Type& nlohmann_json_t) {         \
    NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(NLOHMANN_JSON_TO, __VA_ARGS__))                  \
  }
