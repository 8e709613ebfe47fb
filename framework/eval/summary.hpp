// Aggregates over repeated runs and the writers of `hanav run` / `hanav eval`.
//
// What it is for: `hanav eval` runs every (scenario, pipeline) pair over seeds; `aggregate` turns
// the runs into one row per pair (first-seen order) and the writers print that as the paper's
// Table I (Markdown), as CSV and as JSON.
//
// Aggregation rules:
//   - success_rate = successful runs / repetitions; collisions = total contact events;
//     collision_rate = runs with at least one contact / repetitions.
//   - Every numeric metric (numeric_metrics, metrics.hpp) gets a mean and a sample standard
//     deviation (n - 1; 0 for one value) over the runs where it is finite; `count` says how many
//     were. So time_to_goal is the mean over successful runs, and min_human_distance ignores runs
//     without any human (+inf). With no finite value, mean and std are NaN.
//
// JSON shape (summary_json; non-finite numbers are null):
//   [{"scenario": "...", "pipeline": "...", "repetitions": 10, "success_rate": 0.9,
//     "collisions": 0, "collision_rate": 0.0, "expectations_held": 9,
//     "path_length": {"mean": 9.23, "std": 0.12, "count": 10}, ...}, ...]
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "framework/eval/metrics.hpp"

namespace hanav::framework::eval {

struct RunRecord {
  std::string scenario;
  std::string pipeline;                 // "name", or "name/variant" for a --variant run
  std::vector<std::string> overrides;   // the variant's KEY=VALUE pipeline overrides (empty: none)
  std::uint64_t seed = 0;
  EpisodeMetrics metrics;
  bool expectations_held = false;
  std::string end;  // sim::to_string(EpisodeEnd)
};

struct MetricStats {
  std::string name;  // numeric_metrics key
  double mean = kNaN;
  double std = kNaN;
  int count = 0;  // runs where the metric was finite
};

struct GroupSummary {
  std::string scenario;
  std::string pipeline;
  std::vector<std::string> overrides;  // of the group's runs (one variant: the same for all)
  int repetitions = 0;
  int successes = 0;
  double success_rate = 0.0;
  int collisions = 0;                // total contact events
  double collision_rate = 0.0;       // fraction of runs with a contact
  int expectations_held = 0;         // runs whose expectations all held
  std::vector<MetricStats> metrics;  // numeric_metric_names() order
};

std::vector<GroupSummary> aggregate(const std::vector<RunRecord>& records);

// The named metric of a group; null when there is no such metric.
const MetricStats* find_metric(const GroupSummary& group, const std::string& name);

// "9.233 ± 0.120", "9.233 ± 0.120 (n=8)" when fewer runs than repetitions counted, "–" when none.
std::string format_mean_std(const MetricStats& stats, int repetitions, int precision = 3);

// Table I (Scenario | Pipeline | Success | Collisions | Path Length (m) | Total Time (s) |
// Min HRDist (m)), then a table of the other metrics.
std::string summary_markdown(const std::vector<GroupSummary>& groups);
// One row per (scenario, pipeline): counts and rates, then <metric>_mean,<metric>_std per metric
// (an empty cell when the metric was never finite).
std::string summary_csv(const std::vector<GroupSummary>& groups);
std::string summary_json(const std::vector<GroupSummary>& groups);

// One run as a JSON object: every metrics.md key (nested ones as objects, human_delay_per_human
// and modes as lists); non-finite numbers are null.
std::string episode_metrics_json(const EpisodeMetrics& metrics);
// A few human-readable lines for the terminal.
std::string episode_metrics_text(const EpisodeMetrics& metrics);

// The Table I columns and the other-metrics columns (metric key, column title).
struct MetricColumn {
  const char* key;
  const char* title;
};
const std::vector<MetricColumn>& table_one_columns();
const std::vector<MetricColumn>& other_metric_columns();

}  // namespace hanav::framework::eval
