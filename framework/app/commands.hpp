// The `hanav` sub-commands (ARCHITECTURE.md §11). Each returns the process exit code:
// 0 success, 1 the input has problems (listed on standard error), 2 bad usage or not available yet.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "framework/plugin_host/plugin_registry.hpp"

namespace hanav::framework::app {

struct GlobalOptions {
  std::vector<std::string> plugin_path;
  std::string log_level = "info";
};

// Loads every plugin on the standard search path; prints load problems to standard error.
// Returns false when any library was refused.
bool load_plugins(const GlobalOptions& options, PluginRegistry& registry);

// `filter`: only plugins of that kind or with that name (empty: all); nothing matching exits 2,
// naming the kinds and names that exist.
int run_plugins(const GlobalOptions& options, const std::string& filter, bool json);
int run_validate(const GlobalOptions& options, const std::vector<std::string>& files, const std::vector<std::string>& sets,
                 bool json);

struct PlanOptions {
  std::string pipeline;
  std::vector<double> start;  // x, y, yaw
  std::vector<double> goal;
  std::string svg;            // output picture, optional
  std::vector<std::string> sets;
  bool json = false;
};
int run_plan(const GlobalOptions& options, const PlanOptions& plan);

struct BenchCommandOptions {
  std::vector<std::string> solvers;  // empty: every registered solver
  int repetitions = 20;
  std::string problem_filter;        // substring of problem names; empty: all
  std::string mode = "cycle";        // cycle | converged
  bool json = false;
};
int run_bench(const GlobalOptions& options, const BenchCommandOptions& bench);

struct RunCommandOptions {
  std::string scenario;
  std::string pipeline;               // empty: the scenario's run.pipeline
  std::optional<long> seed;           // empty: the scenario's run.seed
  std::string out;                    // empty: no files
  std::vector<double> snapshots;      // s: also write snapshots.svg (the poses and plans at these times)
  std::vector<std::string> sets;      // pipeline.<key>=v for the pipeline, others for the scenario
  bool json = false;
};
int run_run(const GlobalOptions& options, const RunCommandOptions& run);

struct SoakCommandOptions {
  std::string scenario;
  std::string pipeline;               // empty: the scenario's run.pipeline
  std::optional<long> seed;           // empty: the scenario's run.seed
  std::vector<std::string> sets;
  double duration = 3600.0;           // s of simulated time
  double every = 60.0;                // s between memory samples
  double leg = 90.0;                  // s between the robot's goal changes (start <-> goal)
  double warmup = 300.0;              // s before the memory baseline
  double max_growth_mib = 8.0;        // resident memory may grow this much after the warm-up
};
int run_soak(const GlobalOptions& options, const SoakCommandOptions& soak);

struct ViewCommandOptions {
  std::string run_dir;
  std::string out;  // empty: RUN_DIR/player.html
};
// Writes the episode player page of a run folder (framework/eval/player.hpp); exit 2 when the
// folder is not a run folder.
int run_view(const ViewCommandOptions& view);

struct EvalCommandOptions {
  std::vector<std::string> scenarios;
  std::vector<std::string> pipelines;  // empty: each scenario's run.pipeline
  int repetitions = 10;
  std::string out = "eval";
  int jobs = 0;                        // 0: one per core
  std::vector<std::string> sets;
  std::vector<std::string> variants;   // NAME:KEY=VALUE[,KEY=VALUE...]
  bool json = false;
  std::string shard;                   // "K/N": run only the K-th of N slices (docs/scaling.md)
  std::vector<std::string> merge;      // shard folders to merge into `out` (no scenarios then)
  bool resume = false;                 // skip runs whose record.json is complete and of this evaluation
};
int run_eval(const GlobalOptions& options, const EvalCommandOptions& eval);

struct PredictCommandOptions {
  std::vector<std::string> files;       // ETH/UCY pedestrian files
  std::vector<std::string> predictors;  // predictor plugin names; empty: constant_velocity
  std::vector<std::string> sets;        // PREDICTOR.param=value
  std::string svg;                      // picture of a few predictions of the first file; empty: none
  bool json = false;
};
int run_predict(const GlobalOptions& options, const PredictCommandOptions& predict);

struct LiveCommandOptions {
  std::string pipeline;
  std::vector<std::string> sets;  // key.path=value overrides of the pipeline
  std::vector<double> goal;       // x y yaw; empty: the goal comes from a source (dds_goal)
  std::vector<double> start;      // x y yaw of a simulated base (sim_base); a real one is where it is
  double duration = 0.0;          // s; 0: until SIGINT/SIGTERM
  bool stop_at_goal = false;      // end when the goal is reached
  bool json = false;
};
int run_live(const GlobalOptions& options, const LiveCommandOptions& live);


}  // namespace hanav::framework::app
