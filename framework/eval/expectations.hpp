// A scenario's `expect:` block (docs/spec/scenario.md) checked against one run.
//
// What it is for: `hanav run` exits 0 only when every result holds; reports list each result with
// a one-line detail such as "min_human_distance 0.52 >= 0.4". Only the keys the scenario sets
// produce a result, in this order:
//   success             metrics.success equals the expected value
//   collisions          at most this many contact events
//   min_human_distance  the run's minimum centre distance is at least this (no human: holds)
//   max_time            the robot reached its goal within this many seconds (a failed run: violated)
//   modes_visited       the listed modes appear, in order, as a subsequence of the visited modes
//                       (consecutive repeats collapsed: SingleBand, DualBand, SingleBand, ...)
//   modes_not_visited   none of the listed modes was visited
//   human_reached_goal  each listed human id reached its goal (log.human_outcomes)
#pragma once

#include <string>
#include <vector>

#include "framework/eval/metrics.hpp"
#include "framework/scenario/scenario.hpp"
#include "framework/sim/episode_log.hpp"

namespace hanav::framework::eval {

struct ExpectationResult {
  std::string name;  // the `expect:` key
  bool held = false;
  std::string detail;  // one line, e.g. "min_human_distance 0.52 >= 0.4"
};

std::vector<ExpectationResult> check_expectations(const scenario::Expectations& expect, const EpisodeMetrics& metrics,
                                                  const sim::EpisodeLog& log);

// True when every result holds (also for an empty list).
bool all_held(const std::vector<ExpectationResult>& results);

// The visited mode names in order, consecutive repeats collapsed.
std::vector<std::string> visited_modes(const EpisodeMetrics& metrics);

}  // namespace hanav::framework::eval
