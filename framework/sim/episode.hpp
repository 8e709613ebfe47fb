// One simulated episode (ARCHITECTURE.md §9): the scenario's world, the robot moved by a driver
// plugin (the pipeline's `driver` node, else `sim_base` with its defaults), humans moved by their
// models, the pipeline run at its rate on simulated time, simulated perception, swept contact
// checks, and the run log. Same request and seed, same log, bit for bit (the planner's wall-clock
// solve budget is lifted in simulation: simulated time does not pass while planning).
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "framework/config/pipeline.hpp"
#include "framework/scenario/scenario.hpp"
#include "framework/sim/episode_log.hpp"
#include "hanav/costmap.hpp"

namespace hanav::framework::sim {

// The world of a scenario, ready for episodes: the simulator's map and a map_server file of it
// for the pipeline's `static_map` layers (written into `work_dir` for `geometry:` worlds).
struct PreparedWorld {
  Costmap map;
  std::filesystem::path map_file;
};
Status prepare_world(const scenario::Scenario& scenario, const std::filesystem::path& work_dir, PreparedWorld& out);

// Fits a validated pipeline to a scenario: the scenario's robot replaces the pipeline's, every
// `static_map` layer reads the world's map file, the band planner's solve budget is lifted.
void fit_pipeline(PipelineSpec& spec, const scenario::Scenario& scenario, const PreparedWorld& world);

struct EpisodeRequest {
  const scenario::Scenario* scenario = nullptr;
  const PipelineSpec* pipeline = nullptr;   // fitted with fit_pipeline
  const PreparedWorld* world = nullptr;
  const PluginRegistry* registry = nullptr;
  std::uint64_t seed = 1;
  bool robot_present = true;                // false: the humans alone (for human_delay)
  // Called after the steps at 0, sample_every_s, 2 sample_every_s, ... of simulated time with the
  // log so far (`hanav soak` samples memory there and drops the rows of the window: the episode only
  // appends to steps, humans, cycles, plan_knots, beliefs, global_paths, global_path_points
  // and costmaps). Empty: not called.
  std::function<void(double t, EpisodeLog& log)> on_sample;
  double sample_every_s = 60.0;
  // False: the log gets no global paths and no costmap pictures (what the episode player shows
  // besides the plans). `hanav soak` drops its log anyway, and encoding a picture every second
  // would only churn the allocator it watches.
  bool log_plan_context = true;
};

// Runs the episode to its end (goal, timeout, or a fault) and fills `log`. A non-ok status means
// the episode could not be set up (a plugin missing or refusing its parameters); faults during the
// run end it with `log.end` set and are not errors.
Status run_episode(const EpisodeRequest& request, EpisodeLog& log);

}  // namespace hanav::framework::sim
