#include "framework/app/scenario_runs.hpp"

#include <fmt/format.h>


#include "framework/eval/log_io.hpp"
#include "framework/eval/player.hpp"
#include "framework/eval/plots.hpp"
#include "framework/eval/summary.hpp"
#include "framework/render/map_svg.hpp"
#include "hanav/solver.hpp"

namespace hanav::framework::app {

bool split_overrides(const std::vector<std::string>& sets, SplitOverrides& out, Diagnostics& diagnostics) {
  bool ok = true;
  for (const std::string& text : sets) {
    Override o;
    if (!parse_override(text, o, diagnostics)) {
      ok = false;
      continue;
    }
    constexpr std::string_view kPipeline = "pipeline.";
    if (o.key.rfind(kPipeline, 0) == 0) {
      o.key = o.key.substr(kPipeline.size());
      out.pipeline.push_back(std::move(o));
    } else {
      out.scenario.push_back(std::move(o));
    }
  }
  return ok;
}

std::optional<LoadedScenario> load_scenario_for_run(const std::filesystem::path& file, const std::vector<Override>& overrides,
                                                    const PluginRegistry& registry, const std::filesystem::path& work_dir,
                                                    Diagnostics& diagnostics) {
  std::optional<scenario::Scenario> sc = scenario::load_scenario(file, overrides, registry, diagnostics);
  if (!sc) return std::nullopt;
  LoadedScenario loaded;
  loaded.scenario = std::move(*sc);
  if (Status s = sim::prepare_world(loaded.scenario, work_dir, loaded.world); !s) {
    diagnostics.add({file.string(), 0, 0}, "world", s.message());
    return std::nullopt;
  }
  return loaded;
}

std::optional<PipelineSpec> load_pipeline_for(const LoadedScenario& loaded, const std::filesystem::path& pipeline_file,
                                              const std::vector<Override>& overrides, const PluginRegistry& registry,
                                              Diagnostics& diagnostics) {
  const std::filesystem::path file = pipeline_file.empty() ? loaded.scenario.run.pipeline : pipeline_file;
  if (file.empty()) {
    diagnostics.add({loaded.scenario.file.string(), 0, 0}, "run.pipeline",
                    "the scenario names no pipeline (run.pipeline) and none was given with --pipeline");
    return std::nullopt;
  }
  std::optional<PipelineSpec> spec = load_pipeline(file, overrides, registry, diagnostics);
  if (spec) sim::fit_pipeline(*spec, loaded.scenario, loaded.world);
  return spec;
}

bool load_run_inputs(const std::string& scenario_file, const std::string& pipeline_file, const std::vector<std::string>& sets,
                     const PluginRegistry& registry, const std::filesystem::path& work_dir,
                     std::optional<LoadedScenario>& loaded, std::optional<PipelineSpec>& pipeline) {
  Diagnostics diagnostics;
  SplitOverrides overrides;
  split_overrides(sets, overrides, diagnostics);
  if (diagnostics.empty()) loaded = load_scenario_for_run(scenario_file, overrides.scenario, registry, work_dir, diagnostics);
  if (loaded) pipeline = load_pipeline_for(*loaded, pipeline_file, overrides.pipeline, registry, diagnostics);
  if (loaded && pipeline) return true;
  fmt::print(stderr, "{}", diagnostics.format());
  return false;
}

bool runs_in_threads(const PipelineSpec& pipeline, const PluginRegistry& registry) {
  for (const NodeSpec& node : pipeline.nodes) {
    if (!node.solver) continue;
    PluginPtr<Solver> solver;
    if (!registry.create<Solver>(node.solver->plugin, solver)) return false;  // unknown: assume the worst
    if (!solver->capabilities().thread_safe) return false;
  }
  return true;
}

Status run_once(const LoadedScenario& loaded, const PipelineSpec& pipeline, const PluginRegistry& registry, std::uint64_t seed,
                RunOutcome& out) {
  sim::EpisodeRequest request;
  request.scenario = &loaded.scenario;
  request.pipeline = &pipeline;
  request.world = &loaded.world;
  request.registry = &registry;
  request.seed = seed;
  if (Status s = sim::run_episode(request, out.log); !s) return s;
  bool humans_with_goals = false;
  for (const sim::HumanOutcome& h : out.log.human_outcomes) humans_with_goals = humans_with_goals || h.has_goal;
  std::optional<sim::EpisodeLog> alone;
  if (humans_with_goals) {
    request.robot_present = false;
    alone.emplace();
    if (Status s = sim::run_episode(request, *alone); !s) return s;
  }
  out.metrics = eval::compute_metrics(out.log, alone ? &*alone : nullptr);
  out.expectations = eval::check_expectations(loaded.scenario.expect, out.metrics, out.log);
  out.expectations_held = eval::all_held(out.expectations);
  return Status::ok();
}

Status write_run_files(const RunOutcome& outcome, const Costmap& map, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Status::invalid(fmt::format("{}: cannot create the folder: {}", dir.string(), ec.message()));
  if (Status s = eval::write_log_files(outcome.log, dir); !s) return s;
  if (Status s = eval::write_text_file(dir / "metrics.json", eval::episode_metrics_json(outcome.metrics)); !s) return s;
  if (Status s = eval::write_text_file(dir / "timeseries.svg", eval::timeseries_svg(outcome.log)); !s) return s;
  if (!outcome.log.beliefs.empty()) {
    if (Status s = eval::write_text_file(dir / "beliefs.svg", eval::beliefs_svg(outcome.log)); !s) return s;
  }
  if (Status s = eval::write_text_file(dir / "trajectory.svg", eval::trajectory_svg(outcome.log, map)); !s) return s;
  if (Status s = eval::write_text_file(dir / "run.json", eval::run_json(outcome.log, map)); !s) return s;
  if (map.size_x() > 0 && map.size_y() > 0) {
    const std::vector<std::uint8_t> png = render::costmap_png(map);
    if (Status s = eval::write_text_file(dir / "map.png", std::string(png.begin(), png.end())); !s) return s;
  }
  std::string player;
  if (Status s = eval::player_html(dir, player); !s) return s;
  return eval::write_text_file(dir / "player.html", player);
}

}  // namespace hanav::framework::app
