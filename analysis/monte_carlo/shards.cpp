// The raw per-draw results and the merge of shards (shards.hpp).
#include "shards.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "program_options.hpp"
#include "puma560/io/data_file.hpp"
#include "puma560/output/number_format.hpp"
#include "puma560/output/printable.hpp"

namespace puma::monte_carlo {
namespace {

using analysis::InputError;
using nlohmann::ordered_json;

constexpr const char* kManifestFormat = "puma560-monte-carlo-shard/1";
constexpr const char* kCsvHeader =
    "experiment,percent,draw,seed,status,end_time_s,free_present,settled_present,"
    "free_max_position_error_m,settled_max_tangential_error_m,settled_rms_force_error_N,"
    "peak_torque_ratio";
constexpr std::uint64_t kMaxShards = 1'000'000;

// The unsigned decimal integer that is all of `text`, or false.
bool read_unsigned(const std::string& text, std::uint64_t& value) {
  if (text.empty() || text.size() > 20) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

bool read_double(const std::string& text, double& value) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

std::string draws_csv_hash(const std::string& csv) { return fmt::format("{:016x}", fnv1a64(csv)); }

// A data file of at most 16 MiB (the --help footer's promise). InputError naming it otherwise.
std::string read_limited(const std::string& path) {
  io::DataFileText t = io::try_read_data_file(path, io::kMaxDataFileBytes, "shard file");
  if (!t.error.empty()) throw InputError(t.error);
  return std::move(t.text);
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) cells.push_back(cell);
  if (!line.empty() && line.back() == sep) cells.emplace_back();
  return cells;
}

std::string flag(bool b) { return b ? "1" : "0"; }

// Row `line_number` of draws.csv.
Draw parse_row(const std::string& line, const std::string& where) {
  const std::vector<std::string> c = split(line, ',');
  if (c.size() != 12) throw InputError(where + ": expected 12 comma-separated fields");
  Draw d;
  d.experiment = c[0];
  std::uint64_t percent = 0;
  bool ok = read_unsigned(c[1], percent) && read_unsigned(c[2], d.index) &&
            read_unsigned(c[3], d.seed) && (c[6] == "0" || c[6] == "1") &&
            (c[7] == "0" || c[7] == "1") && read_double(c[5], d.metrics.end_time_s) &&
            read_double(c[8], d.metrics.free_max_position_error_m) &&
            read_double(c[9], d.metrics.settled_max_tangential_error_m) &&
            read_double(c[10], d.metrics.settled_rms_force_error_N) &&
            read_double(c[11], d.metrics.peak_torque_ratio);
  ok = ok && (c[4] == "completed" || c[4] == "diverged" || c[4] == "failed") && percent <= 1000;
  if (!ok) throw InputError(where + ": a field does not parse");
  d.percent = static_cast<int>(percent);
  d.metrics.status = c[4];
  d.metrics.free_present = c[6] == "1";
  d.metrics.settled_present = c[7] == "1";
  return d;
}

// InputError naming a key of `j` that is not in `known`.
void refuse_unknown_keys(const ordered_json& j, std::initializer_list<const char*> known,
                         const std::string& where) {
  for (const auto& [key, value] : j.items())
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; }))
      throw InputError(where + ": unknown key '" + printable(key) + "'");
}

StudySettings settings_from(const ordered_json& j, const std::string& where) {
  try {
    refuse_unknown_keys(j,
                        {"format", "program", "seed", "samples", "percents", "end_time_s",
                         "experiments", "shard", "draws", "draws_csv_fnv1a64"},
                        where);
    refuse_unknown_keys(j.at("shard"), {"index", "count", "assignment"}, where + ": key 'shard'");
    for (const auto& e : j.at("experiments"))
      refuse_unknown_keys(e, {"name", "fingerprint"}, where + ": key 'experiments'");
    if (j.at("format") != kManifestFormat)
      throw InputError(where + ": key 'format': expected \"" + kManifestFormat + "\"");
    StudySettings s;
    s.program = j.at("program").get<std::string>();
    for (const char* key : {"seed", "samples"})
      if (!j.at(key).is_number_unsigned())
        throw InputError(where + ": key '" + key + "': not an unsigned integer");
    s.seed = j.at("seed").get<std::uint64_t>();
    s.samples = j.at("samples").get<std::uint64_t>();
    if (s.samples < 1 || s.samples > 1'000'000)  // --samples' range
      throw InputError(where + ": key 'samples': not in [1, 1000000]");
    s.percents = j.at("percents").get<std::vector<int>>();
    s.end_time_s = j.at("end_time_s").get<double>();
    for (const auto& e : j.at("experiments"))
      s.experiments.push_back(
          {e.at("name").get<std::string>(), e.at("fingerprint").get<std::string>()});
    s.shard.index = j.at("shard").at("index").get<std::uint64_t>();
    s.shard.count = j.at("shard").at("count").get<std::uint64_t>();
    if (s.shard.count == 0 || s.shard.index >= s.shard.count)
      throw InputError(where + ": key 'shard': index must be below count");
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": " + e.what());
  }
}

// The first setting in which `a` and `b` differ, or "".
std::string difference(const StudySettings& a, const StudySettings& b) {
  if (a.program != b.program) return "program ('" + a.program + "' and '" + b.program + "')";
  if (a.seed != b.seed)
    return "seed (" + std::to_string(a.seed) + " and " + std::to_string(b.seed) + ")";
  if (a.samples != b.samples)
    return "samples (" + std::to_string(a.samples) + " and " + std::to_string(b.samples) + ")";
  if (a.percents != b.percents) return "percents";
  if (a.end_time_s != b.end_time_s) return "end_time_s";
  if (a.experiments.size() != b.experiments.size()) return "experiments";
  for (std::size_t i = 0; i < a.experiments.size(); ++i) {
    if (a.experiments[i].name != b.experiments[i].name) return "experiments";
    if (a.experiments[i].fingerprint != b.experiments[i].fingerprint)
      return "the fingerprint of scenario '" + a.experiments[i].name + "'";
  }
  if (a.shard.count != b.shard.count)
    return "shard count (" + std::to_string(a.shard.count) + " and " +
           std::to_string(b.shard.count) + ")";
  return "";
}

}  // namespace

ShardSpec parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  ShardSpec s;
  const bool ok = slash != std::string::npos && read_unsigned(text.substr(0, slash), s.index) &&
                  read_unsigned(text.substr(slash + 1), s.count);
  if (!ok)
    throw InputError("--shard expects K/N (two integers, 0 <= K < N), got '" + printable(text) +
                     "'");
  if (s.count == 0 || s.count > kMaxShards || s.index >= s.count)
    throw InputError("--shard expects K/N with 0 <= K < N <= " + std::to_string(kMaxShards) +
                     ", got '" + printable(text) + "'");
  return s;
}

std::uint64_t StudySettings::draws_in_shard() const noexcept {
  const std::uint64_t per_level =
      samples / shard.count + (shard.index < samples % shard.count ? 1 : 0);
  return per_level * percents.size() * experiments.size();
}

ordered_json sampling_settings_json(const StudySettings& s, ordered_json experiments) {
  return {{"seed", s.seed},
          {"samples", s.samples},
          {"percents", s.percents},
          {"end_time_s", s.end_time_s},
          {"experiments", std::move(experiments)}};
}

std::string manifest_json(const StudySettings& s, const std::string& csv) {
  ordered_json experiments = ordered_json::array();
  for (const ExperimentFile& e : s.experiments)
    experiments.push_back({{"name", e.name}, {"fingerprint", e.fingerprint}});
  ordered_json j = {{"format", kManifestFormat}, {"program", s.program}};
  j.update(sampling_settings_json(s, std::move(experiments)));
  j["shard"] = {{"index", s.shard.index},
                {"count", s.shard.count},
                {"assignment", "draw i of every (experiment, x) belongs to shard i mod count"}};
  j["draws"] = s.draws_in_shard();
  j["draws_csv_fnv1a64"] = draws_csv_hash(csv);
  return j.dump(2) + "\n";
}

std::string draws_csv(const std::vector<Draw>& draws) {
  std::string out = std::string(kCsvHeader) + "\n";
  for (const Draw& d : draws) {
    const DrawMetrics& m = d.metrics;
    out += d.experiment + "," + std::to_string(d.percent) + "," + std::to_string(d.index) + "," +
           std::to_string(d.seed) + "," + m.status + "," + round_trip(m.end_time_s) + "," +
           flag(m.free_present) + "," + flag(m.settled_present) + "," +
           round_trip(m.free_max_position_error_m) + "," +
           round_trip(m.settled_max_tangential_error_m) + "," +
           round_trip(m.settled_rms_force_error_N) + "," + round_trip(m.peak_torque_ratio) + "\n";
  }
  return out;
}

ShardContents read_shard(const std::filesystem::path& folder) {
  ShardContents c;
  c.folder = folder;
  const std::string manifest = (folder / "shard.json").string();
  if (!std::filesystem::is_regular_file(folder / "shard.json"))
    throw InputError("shard folder '" + printable(folder.string()) + "' has no shard.json");
  ordered_json j;
  try {
    j = ordered_json::parse(read_limited(manifest));
  } catch (const nlohmann::json::exception& e) {
    throw InputError("'" + printable(manifest) + "': not JSON: " + e.what());
  }
  c.settings = settings_from(j, "'" + printable(manifest) + "'");
  const std::string csv_name = (folder / "draws.csv").string();
  const std::string csv_text = read_limited(csv_name);
  try {
    if (j.at("draws").get<std::uint64_t>() != c.settings.draws_in_shard())
      throw InputError("'" + printable(manifest) + "': key 'draws': not the shard's draw count");
    if (j.at("draws_csv_fnv1a64").get<std::string>() != draws_csv_hash(csv_text))
      throw InputError("'" + printable(csv_name) +
                       "': not the file the shard wrote (its FNV-1a 64 differs from "
                       "shard.json's draws_csv_fnv1a64)");
  } catch (const nlohmann::json::exception& e) {
    throw InputError("'" + printable(manifest) + "': " + e.what());
  }
  std::istringstream csv(csv_text);
  std::string line;
  if (!std::getline(csv, line) || line != kCsvHeader)
    throw InputError("'" + printable(csv_name) + "': line 1: not the draws.csv header");
  for (std::size_t n = 2; std::getline(csv, line); ++n) {
    const std::string where = "'" + printable(csv_name) + "': line " + std::to_string(n);
    Draw d = parse_row(line, where);
    const auto& ex = c.settings.experiments;
    const auto& xs = c.settings.percents;
    if (std::none_of(ex.begin(), ex.end(),
                     [&](const ExperimentFile& f) { return f.name == d.experiment; }) ||
        std::find(xs.begin(), xs.end(), d.percent) == xs.end() ||
        d.seed != draw_seed(c.settings.seed, d.experiment, d.percent, d.index))
      throw InputError(where +
                       ": the draw is not one of the study of its shard.json (experiment, "
                       "percent or seed)");
    if (!c.settings.shard.owns(d.index) || d.index >= c.settings.samples)
      throw InputError(where + ": draw " + std::to_string(d.index) + " is not one of shard " +
                       std::to_string(c.settings.shard.index) + "/" +
                       std::to_string(c.settings.shard.count));
    c.draws.push_back(std::move(d));
  }
  if (c.draws.size() != c.settings.draws_in_shard())
    throw InputError("'" + printable(csv_name) + "': " + std::to_string(c.draws.size()) +
                     " draws, the shard has " + std::to_string(c.settings.draws_in_shard()));
  return c;
}

std::pair<StudySettings, std::vector<Draw>> merge_shards(const std::vector<ShardContents>& shards) {
  if (shards.empty()) throw InputError("merge needs at least one shard folder");
  const ShardContents& first = shards.front();
  std::map<std::uint64_t, std::string> seen;
  for (const ShardContents& s : shards) {
    const std::string name = "'" + printable(s.folder.string()) + "'";
    if (const std::string d = difference(first.settings, s.settings); !d.empty())
      throw InputError("shard folders '" + printable(first.folder.string()) + "' and " + name +
                       " differ in " + d + ": they are not shards of one study");
    const auto [it, fresh] = seen.emplace(s.settings.shard.index, name);
    if (!fresh)
      throw InputError("shard " + std::to_string(s.settings.shard.index) + "/" +
                       std::to_string(s.settings.shard.count) + " given twice: " + it->second +
                       " and " + name);
  }
  const std::uint64_t count = first.settings.shard.count;
  for (std::uint64_t k = 0; k < count; ++k)
    if (!seen.contains(k))
      throw InputError("shard " + std::to_string(k) + "/" + std::to_string(count) +
                       " is missing (" + std::to_string(seen.size()) + " of " +
                       std::to_string(count) + " shard folders given)");
  StudySettings settings = first.settings;
  settings.shard = {};
  std::vector<Draw> draws;
  for (const ShardContents& s : shards) draws.insert(draws.end(), s.draws.begin(), s.draws.end());
  std::sort(draws.begin(), draws.end(), draw_before);
  // Every (experiment, x, index) exactly once: the counts match, so a duplicate means a gap.
  for (std::size_t i = 1; i < draws.size(); ++i)
    if (!draw_before(draws[i - 1], draws[i]))
      throw InputError("draw " + std::to_string(draws[i].index) + " of " + draws[i].experiment +
                       " at " + std::to_string(draws[i].percent) + " % appears twice");
  return {settings, draws};
}

}  // namespace puma::monte_carlo
