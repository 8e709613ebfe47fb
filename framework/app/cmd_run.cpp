// `hanav run SCENARIO [--pipeline P] [--seed N] [--out DIR [--snapshots T,...]] [--set k=v]... [--json]`: one simulated
// episode. Prints the metrics and the expectation results; with --out writes the run's files.
// Exit 0 when the scenario's `expect:` holds, 1 when it does not, 2 on bad input.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "framework/app/commands.hpp"
#include "framework/app/scenario_runs.hpp"
#include "framework/app/scratch_dir.hpp"
#include "framework/core/log.hpp"
#include "framework/eval/log_io.hpp"
#include "framework/eval/plots.hpp"
#include "framework/eval/summary.hpp"

namespace hanav::framework::app {

int run_run(const GlobalOptions& options, const RunCommandOptions& run) {
  PluginRegistry registry;
  if (!load_plugins(options, registry)) return 2;
  ScratchDir scratch;
  std::optional<LoadedScenario> loaded;
  std::optional<PipelineSpec> pipeline;
  if (!load_run_inputs(run.scenario, run.pipeline, run.sets, registry, scratch.path(), loaded, pipeline)) return 2;
  const std::uint64_t seed = run.seed ? static_cast<std::uint64_t>(*run.seed) : loaded->scenario.run.seed;
  if (!run.snapshots.empty() && run.out.empty()) {
    log::error("--snapshots needs --out DIR (snapshots.svg is written there)");
    return 2;
  }
  RunOutcome outcome;
  if (Status s = run_once(*loaded, *pipeline, registry, seed, outcome); !s) {
    log::error("{}: {}", run.scenario, s.message());
    return 2;
  }
  if (!run.out.empty()) {
    Status s = write_run_files(outcome, loaded->world.map, run.out);
    if (s && !run.snapshots.empty()) {
      eval::TrajectoryOptions figure;
      figure.snapshots = run.snapshots;
      s = eval::write_text_file(std::filesystem::path(run.out) / "snapshots.svg",
                                eval::trajectory_svg(outcome.log, loaded->world.map, figure));
    }
    if (!s) {
      log::error("{}", s.message());
      return 2;
    }
  }
  std::string text = fmt::format("scenario {} | pipeline {} | seed {} | {}\n", loaded->scenario.name, pipeline->name, seed,
                                 outcome.log.end_reason);
  text += eval::episode_metrics_text(outcome.metrics);
  for (const eval::ExpectationResult& e : outcome.expectations)
    text += fmt::format("expect {:<20} {}  {}\n", e.name, e.held ? "holds" : "VIOLATED", e.detail);
  if (!run.out.empty()) text += fmt::format("files in {}\n", run.out);
  if (run.out.empty()) text += "no files written (--out DIR writes the log, metrics and plots)\n";
  fmt::print(run.json ? stderr : stdout, "{}", text);  // the result; with --json the document is it
  if (run.json) {
    nlohmann::json doc;
    doc["scenario"] = loaded->scenario.name;
    doc["scenario_file"] = run.scenario;
    doc["pipeline"] = pipeline->name;
    doc["seed"] = seed;
    doc["end_reason"] = outcome.log.end_reason;
    doc["expectations_held"] = outcome.expectations_held;
    doc["expectations"] = nlohmann::json::array();
    for (const eval::ExpectationResult& e : outcome.expectations)
      doc["expectations"].push_back({{"name", e.name}, {"held", e.held}, {"detail", e.detail}});
    doc["out"] = run.out.empty() ? nlohmann::json() : nlohmann::json(run.out);
    doc["metrics"] = nlohmann::json::parse(eval::episode_metrics_json(outcome.metrics));
    fmt::print("{}\n", doc.dump(2));
  }
  return outcome.expectations_held ? 0 : 1;
}

}  // namespace hanav::framework::app
