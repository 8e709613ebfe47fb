// What `hanav run` and `hanav eval` share: loading a scenario and a pipeline for it, running one
// repetition (with the no-robot companion run for human_delay), and writing a run's files.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "framework/config/pipeline.hpp"
#include "framework/eval/expectations.hpp"
#include "framework/eval/metrics.hpp"
#include "framework/scenario/scenario.hpp"
#include "framework/sim/episode.hpp"

namespace hanav::framework::app {

// `--set` arguments: `pipeline.<key>=v` goes to the pipeline, anything else to the scenario.
struct SplitOverrides {
  std::vector<Override> scenario;
  std::vector<Override> pipeline;
};
bool split_overrides(const std::vector<std::string>& sets, SplitOverrides& out, Diagnostics& diagnostics);

struct LoadedScenario {
  scenario::Scenario scenario;
  sim::PreparedWorld world;
};
// Loads and validates a scenario and prepares its world in `work_dir`; problems go to `diagnostics`.
std::optional<LoadedScenario> load_scenario_for_run(const std::filesystem::path& file, const std::vector<Override>& overrides,
                                                    const PluginRegistry& registry, const std::filesystem::path& work_dir,
                                                    Diagnostics& diagnostics);
// Loads the pipeline (`pipeline_file`, or the scenario's `run.pipeline` when empty) fitted to the scenario.
std::optional<PipelineSpec> load_pipeline_for(const LoadedScenario& loaded, const std::filesystem::path& pipeline_file,
                                              const std::vector<Override>& overrides, const PluginRegistry& registry,
                                              Diagnostics& diagnostics);

// What `run` and `soak` start with: the scenario (its world prepared in `work_dir`) and its pipeline
// (`pipeline_file`, or the scenario's), with the --set arguments `sets`. Problems are printed to
// standard error; false when there were any.
bool load_run_inputs(const std::string& scenario_file, const std::string& pipeline_file, const std::vector<std::string>& sets,
                     const PluginRegistry& registry, const std::filesystem::path& work_dir,
                     std::optional<LoadedScenario>& loaded, std::optional<PipelineSpec>& pipeline);

// False when a plugin of the pipeline may not run in several threads of one process (a solver whose
// capabilities say thread_safe = false).
bool runs_in_threads(const PipelineSpec& pipeline, const PluginRegistry& registry);

struct RunOutcome {
  sim::EpisodeLog log;
  eval::EpisodeMetrics metrics;
  std::vector<eval::ExpectationResult> expectations;
  bool expectations_held = true;
};
// One repetition with `seed`. Humans with goals also run without the robot (same seed) for
// human_delay. A non-ok status: the episode could not be set up.
Status run_once(const LoadedScenario& loaded, const PipelineSpec& pipeline, const PluginRegistry& registry, std::uint64_t seed,
                RunOutcome& out);

// The run's files in `dir`: steps.csv, humans.csv, events.csv, timing.csv, metrics.json,
// timeseries.svg, trajectory.svg.
Status write_run_files(const RunOutcome& outcome, const Costmap& map, const std::filesystem::path& dir);

}  // namespace hanav::framework::app
