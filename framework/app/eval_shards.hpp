// What `hanav eval --shard K/N`, `--merge` and `--resume` share (docs/scaling.md): the shard
// syntax, the assignment of runs to shards by expected cost, the shard manifest, the evaluation's
// id (a hash of everything that decides its results), and the hard-linking of run folders.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hanav/status.hpp"

namespace hanav::framework::app {

struct ShardSpec {
  int index = 1;  // K, 1-based
  int count = 1;  // N
};
// "K/N" with 1 <= K <= N <= 100000; false and a message otherwise.
bool parse_shard(const std::string& text, ShardSpec& out, std::string& error);

// The shard (0-based) of every job: longest expected cost first, each to the shard with the least
// cost so far (ties: the lower job index first, the lower shard) — the same on every machine.
std::vector<int> assign_shards(const std::vector<double>& costs, int shards);

// FNV-1a, 64 bit, as 16 hex digits: a content hash to tell inputs apart (not tamper-proof).
std::string content_hash(std::string_view bytes);

struct ManifestInput {
  std::string what;  // "scenario", "pipeline", "map"
  std::string name;  // the file's name as given (or the scenario's name for its map)
  std::string hash;  // content_hash of the file (or of the map's cells)
};

struct ManifestRun {
  std::size_t job = 0;  // index in the whole evaluation's run list
  std::string folder;   // runs/<scenario>/<pipeline>/seed_<n>, relative to the output folder
};

struct ShardManifest {
  std::string hanav_version;
  std::string eval_id;  // content_hash of the inputs, arguments, plugins and version
  int shard = 1;
  int shards = 1;
  std::size_t total_runs = 0;  // of the whole evaluation
  std::vector<ManifestInput> inputs;
  std::vector<std::string> arguments;  // repetitions, --set, --variant
  std::vector<std::string> plugins;    // "kind name version", sorted
  std::vector<std::uint64_t> seeds;    // of this shard's runs, in order
  std::vector<ManifestRun> runs;       // this shard's
  std::string humans_markdown;         // summary.md's "Simulated humans" section
};

// "shard_K_of_N.json".
std::string manifest_name(int shard, int shards);
std::string manifest_json(const ShardManifest& manifest);
Status parse_manifest(const std::string& text, ShardManifest& out);
// The manifests in `dir` (files shard_*_of_*.json), each parsed; a message naming the file when one
// does not parse.
Status read_manifests(const std::filesystem::path& dir, std::vector<ShardManifest>& out,
                      std::vector<std::filesystem::path>& files);

// Makes `to` a copy of the run folder `from` by hard links (a copy where links cannot be made).
Status link_run_folder(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace hanav::framework::app
