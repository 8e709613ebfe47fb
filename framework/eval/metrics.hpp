// Episode metrics (docs/spec/metrics.md) computed from one run log.
//
// What it is for: `hanav run` prints them, `hanav eval` aggregates them over seeds and pipelines,
// scenario expectations are checked against them. Everything is a pure function of the log, so
// the same log always gives the same numbers.
//
// Conventions (where metrics.md leaves a choice, this is the one made here):
//   - Each step sample stands for one `sim_dt` of time: `time_not_moving` counts sim_dt per
//     still step, mode segments run from their first sample to the next segment's first sample
//     (the last one to the last sample + sim_dt).
//   - Percentages (`intimate_pct`, `personal_pct`, `social_pct`, `ttc_below_5s_pct`) are over all
//     steps, with or without humans; an overlap (d_t < 0) is in none of the proxemic bands.
//   - `mean_clearance` averages d_t over the steps where some human's centre is within 5 m of the
//     robot's centre.
//   - TTC uses the robot's body velocity rotated to the map frame; as metrics.md says, a TTC that
//     is not real or negative (diverging, or already overlapping) is +inf.
//   - `time_to_goal` is `log.end_time` (the simulated clock starts at 0) of a successful run.
//   - Values that do not exist are NaN (time_to_goal of a failed run, mean_clearance without a
//     near human, mean_jerk of fewer than 4 samples, human_delay without the no-robot run, cycle
//     statistics without cycles); minima over nothing are +inf.
//
// Worked example: a robot driving at 0.5 m/s along x for 10 s, sampled at 0.1 s, has path_length
// 5.0, heading_changes 0, time_not_moving 0, mean_jerk 0, and with log.reference_length = 5.0 a
// path_efficiency of 1.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "framework/sim/episode_log.hpp"
#include "hanav/status.hpp"

namespace hanav::framework::eval {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct ModeSegment {
  PlanningMode mode = PlanningMode::kSingleBand;
  double start = 0.0;     // s
  double duration = 0.0;  // s
};

// Which modes a run visited and for how long in all: "DualBand 12.3 s, VelObs 2.0 s" in the order
// of first visit ("–" for no segments).
std::string mode_time_totals(const std::vector<ModeSegment>& segments);

// One human that reached its goal both with and without the robot.
struct HumanDelay {
  int id = 0;
  double with_robot = 0.0;     // s from its start to its goal, robot present
  double without_robot = 0.0;  // s, robot absent (same seed)
  double delay = 0.0;          // with_robot - without_robot
};

struct CycleTimeStats {
  double median = kNaN;  // ms
  double p95 = kNaN;
  double p99 = kNaN;
  double max = kNaN;
};

struct IterationStats {
  double median = kNaN;
  double max = kNaN;
};

struct EpisodeMetrics {
  bool success = false;
  int collisions = 0;
  double time_to_goal = kNaN;        // s
  double path_length = 0.0;          // m
  double path_efficiency = kNaN;     // reference_length / path_length
  double min_human_distance = kInf;  // m, centre to centre
  double min_clearance = kInf;       // m, surface to surface
  double mean_clearance = kNaN;      // m
  double intimate_pct = 0.0;         // % of steps
  double personal_pct = 0.0;
  double social_pct = 0.0;
  double min_ttc = kInf;          // s
  double ttc_below_5s_pct = 0.0;  // % of steps
  double time_not_moving = 0.0;   // s
  double mean_jerk = kNaN;        // m/s^3
  double heading_changes = 0.0;   // rad
  double human_delay = kNaN;      // s, mean over `human_delays`
  std::vector<HumanDelay> human_delays;
  std::vector<ModeSegment> modes;
  CycleTimeStats cycle_ms;
  IterationStats solver_iterations;
};

// Problems that make a log unusable (non-positive sim_dt, time going backwards, a step's human
// slice outside `humans`, non-finite robot poses), all listed in one message.
// compute_metrics does not need it to be called first: it skips what it cannot read.
Status check_episode_log(const sim::EpisodeLog& log);

// `without_robot`: the same scenario and seed run without the robot (for human_delay), or null.
EpisodeMetrics compute_metrics(const sim::EpisodeLog& log, const sim::EpisodeLog* without_robot);

// The run's outcome in one line, for headers: "success (goal reached at 14.95 s)", or "failure:
// 1 contact; goal reached at 12.30 s", "failure: timeout after 60.0 s" (issue #13: a run that
// reached its goal through a contact said "goal reached").
std::string outcome_text(bool success, int collisions, const std::string& end_reason);
std::string outcome_text(const sim::EpisodeLog& log);

// Every numeric metric in a fixed order, under its metrics.md key; nested ones flattened:
//   time_to_goal, path_length, path_efficiency, min_human_distance, min_clearance, mean_clearance,
//   intimate_pct, personal_pct, social_pct, min_ttc, ttc_below_5s_pct, time_not_moving, mean_jerk,
//   heading_changes, human_delay (the mean over humans), cycle_ms_median, cycle_ms_p95,
//   cycle_ms_p99, cycle_ms_max, solver_iterations_median, solver_iterations_max.
// `success` and `collisions` are not in it: aggregates report them as rates and totals.
std::vector<std::pair<std::string, double>> numeric_metrics(const EpisodeMetrics& metrics);

// The key names numeric_metrics returns, in the same order.
const std::vector<std::string>& numeric_metric_names();

// Disc time-to-collision of two discs at relative position (rx, ry) = p - q with relative velocity
// (vx, vy) = v_p - v_q and summed radius R (metrics.md `min_ttc`): +inf when never, or when the
// discs already overlap. hanav::sdk::disc_time_to_collision (hanav/sdk/social.hpp) with
// DiscOverlap::kInfinite: the formula the planner's ttc terms use too.
double disc_time_to_collision(double rx, double ry, double vx, double vy, double combined_radius);

}  // namespace hanav::framework::eval
