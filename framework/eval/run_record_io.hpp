// A run's result as `hanav eval` writes it into the run folder (record.json), read back by
// `--resume` and `--merge` (docs/scaling.md): everything the summaries and the report need, with
// every number exact (non-finite ones as "inf", "-inf", "nan"), so that merged shards give the
// tables of one unsharded evaluation. Written last, through a temporary file and a rename: a run
// folder without record.json is not complete.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "framework/eval/expectations.hpp"
#include "framework/eval/summary.hpp"
#include "hanav/status.hpp"

namespace hanav::framework::eval {

struct RunFileSize {
  std::string name;  // a file of the run folder
  std::uintmax_t bytes = 0;
};

struct StoredRun {
  std::string eval_id;  // the evaluation it belongs to (the manifest's)
  RunRecord record;
  std::string end_reason;
  std::vector<ExpectationResult> expectations;
  double wall_s = 0.0;
  double simulated_s = 0.0;
  std::vector<RunFileSize> files;  // the folder's other files when it was written (a truncated one is found)
};

std::string stored_run_json(const StoredRun& run);
Status parse_stored_run(const std::string& text, StoredRun& out);

// Writes record.json into `folder` (temporary file, then rename), listing the folder's files.
Status write_stored_run(const std::filesystem::path& folder, StoredRun run);
// Reads and checks record.json of `folder`: it parses, and every listed file is there with its size.
// The message names the folder and what is wrong.
Status read_stored_run(const std::filesystem::path& folder, StoredRun& out);

inline constexpr const char* kRunRecordFile = "record.json";

}  // namespace hanav::framework::eval
