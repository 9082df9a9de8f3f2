// The study's settings and its raw per-draw results, as one run or one shard writes them and
// `monte_carlo merge` reads them back: OUT/shard.json (format puma560-monte-carlo-shard/1:
// the settings, the program that ran, the shard) and OUT/draws.csv (one row per draw, numbers
// %.17g so they read back bit for bit). Shard K of N (0 <= K < N) runs draw i of every
// (experiment, x) with i mod N == K; the quantiles are computed only from the complete,
// merged set, so a merge writes exactly the files of a one-machine run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "draws.hpp"

namespace puma::monte_carlo {

struct ShardSpec {
  std::uint64_t index = 0;  // K
  std::uint64_t count = 1;  // N
  bool owns(std::uint64_t draw) const noexcept { return draw % count == index; }
};

// "K/N" with 0 <= K < N <= 1e6, decimal integers; InputError naming --shard otherwise.
ShardSpec parse_shard(const std::string& text);

struct ExperimentFile {
  std::string name;         // scenario name (the file is <name>.json)
  std::string fingerprint;  // FNV-1a 64 of the file's bytes, 16 hex digits
};

struct StudySettings {
  std::string program;  // "monte_carlo <version> <commit>": shards of another build do not merge
  std::uint64_t seed = 1;
  std::uint64_t samples = 1000;  // draws per experiment and x
  std::vector<int> percents = {50, 100};
  double end_time_s = 0;                    // 0: each scenario's own end time
  std::vector<ExperimentFile> experiments;  // sorted by name
  ShardSpec shard;
  // The number of draws this shard runs.
  std::uint64_t draws_in_shard() const noexcept;
};

// The sampling settings as shard.json and monte_carlo.json both record them, in this order:
// seed, samples, percents, end_time_s, then `experiments` (their names, or names and
// fingerprints).
nlohmann::ordered_json sampling_settings_json(const StudySettings& s,
                                              nlohmann::ordered_json experiments);

// shard.json text (2-space indented, keys in a fixed order), with the FNV-1a 64 of `draws_csv`
// (the shard's draws.csv text) that merge checks.
std::string manifest_json(const StudySettings& s, const std::string& draws_csv);
// draws.csv text: header, then one row per draw in draw_before order.
std::string draws_csv(const std::vector<Draw>& draws);

// What merge reads back from one shard folder. InputError naming the folder and the file
// or key on any problem (missing file, bad format, a row that does not parse or does not
// belong to the shard).
struct ShardContents {
  std::filesystem::path folder;
  StudySettings settings;
  std::vector<Draw> draws;
};
ShardContents read_shard(const std::filesystem::path& folder);

// The shards combined: the same settings (program, seed, samples, x, end time, experiments
// and their fingerprints) in every one, every K of one N exactly once, every draw once.
// Returns the settings with shard 0/1 and the draws sorted. InputError (exit 2) naming the
// folders and what differs, what overlaps or which shard is missing.
std::pair<StudySettings, std::vector<Draw>> merge_shards(const std::vector<ShardContents>& shards);

}  // namespace puma::monte_carlo
