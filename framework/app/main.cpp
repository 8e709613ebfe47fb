// hanav: one binary, sub-commands (ARCHITECTURE.md §11). `--json` output goes to standard output
// as one JSON document; human-readable text goes to standard error.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "framework/app/commands.hpp"
#include "framework/core/log.hpp"
#include "hanav/abi.hpp"

using hanav::framework::app::GlobalOptions;

namespace {

// CLI numbers checked in our words (issue #12): "--duration: must be a number from 1 to 604800,
// got 'abc'"; CLI11's own checks said "Value abc not in range 1.000000 to 604800.000000".
CLI::Validator number_in(double lo, double hi, bool whole = false) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const char* kind = whole ? "a whole number" : "a number";
        const std::string range = std::isfinite(lo) ? fmt::format(" from {:g} to {:g}", lo, hi) : std::string();
        double value = 0.0;
        bool parsed = false;
        if (whole) {
          long long n = 0;
          const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
          parsed = ec == std::errc() && end == text.data() + text.size();
          value = static_cast<double>(n);
        } else {
          char* end = nullptr;
          value = std::strtod(text.c_str(), &end);
          parsed = !text.empty() && end == text.c_str() + text.size() && std::isfinite(value);
        }
        if (!parsed || value < lo || value > hi) return fmt::format("must be {}{}, got '{}'", kind, range, text);
        return std::string();
      },
      whole ? "INT" : "NUMBER");
}

const double kAny = std::numeric_limits<double>::infinity();

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hanav: human-aware robot navigation (CoHAN re-created as plugins)", "hanav"};
  app.require_subcommand(1);
  app.set_version_flag("--version", fmt::format("hanav {} (plugin ABI {}.{})", HANAV_VERSION_STRING, hanav::kAbiMajor,
                                                hanav::kAbiMinor));
  // Global options are accepted after the sub-command too (`hanav plugins --plugin-path DIR`).
  app.fallthrough();
  app.option_defaults()->always_capture_default();  // --help shows each option's default
  app.footer("Example: hanav run configs/scenarios/narrow_corridor_insisting.yaml --pipeline configs/pipelines/cohan.yaml "
             "--out run1\nDocs: docs/cli.md");
  GlobalOptions global;
  app.add_option("--plugin-path", global.plugin_path,
                 "extra plugin folder or library (repeatable; searched before HANAV_PLUGIN_PATH and the defaults)")
      ->allow_extra_args(false);  // one value per --plugin-path: a positional argument after it is not taken
  app.add_option("--log-level", global.log_level, "debug | info | warn | error")
      ->check(CLI::IsMember({"debug", "info", "warn", "error"}));

  bool json = false;
  std::string plugins_filter;
  auto* plugins = app.add_subcommand("plugins", "list every plugin found: kind, name, library, version, parameters");
  plugins->add_option("filter", plugins_filter, "only plugins of this kind (e.g. term) or with this name (e.g. lm)");
  plugins->add_flag("--json", json, "one JSON document on standard output");

  std::vector<std::string> files, sets;
  auto* validate = app.add_subcommand("validate", "check pipeline files; print every problem with file:line:col");
  validate->add_option("files", files, "pipeline (or scenario) files")->required();
  validate->add_option("--set", sets, "override key.path=value before validation (repeatable)");
  validate->add_flag("--json", json, "problems as one JSON document on standard output");

  hanav::framework::app::PlanOptions plan;
  auto* plan_cmd = app.add_subcommand("plan", "build a pipeline's costmap and global planner, plan one path, draw it");
  plan_cmd->add_option("pipeline", plan.pipeline, "pipeline file")->required();
  plan_cmd->add_option("--start", plan.start, "x y yaw (m, m, rad)")->expected(3)->check(number_in(-kAny, kAny))->required();
  plan_cmd->add_option("--goal", plan.goal, "x y yaw (m, m, rad)")->expected(3)->check(number_in(-kAny, kAny))->required();
  plan_cmd->add_option("--svg", plan.svg, "write the map and the path as an SVG picture");
  plan_cmd->add_option("--set", plan.sets, "override key.path=value (repeatable)");
  plan_cmd->add_flag("--json", plan.json, "metrics as one JSON document on standard output");

  hanav::framework::app::BenchCommandOptions bench;
  auto* bench_cmd = app.add_subcommand("bench", "planning-cycle and solver benchmark on fixed problems");
  bench_cmd->add_option("--solver", bench.solvers, "solver plugin to bench (repeatable; default: every solver)");
  bench_cmd->add_option("--repetitions", bench.repetitions, "cycles per problem and solver")->check(number_in(1, 100000, true));
  bench_cmd->add_option("--problem", bench.problem_filter, "only problems whose name contains this (e.g. l_turn/100)");
  bench_cmd->add_option("--mode", bench.mode, "cycle: one planning cycle (4 outer x 5 inner); converged: solve to convergence")
      ->check(CLI::IsMember({"cycle", "converged"}));
  bench_cmd->add_flag("--json", bench.json, "records as one JSON document on standard output");

  hanav::framework::app::RunCommandOptions run;
  std::string run_seed;  // checked below: CLI11's own number check prints a 309-digit bound
  auto* run_cmd = app.add_subcommand("run", "one simulated episode of a scenario; exit 0 when its expectations hold");
  run_cmd->add_option("scenario", run.scenario, "scenario file (hanav_scenario: 1)")->required();
  run_cmd->add_option("--pipeline", run.pipeline, "pipeline file (default: the scenario's run.pipeline)");
  auto* seed_opt = run_cmd->add_option("--seed", run_seed, "seed, a whole number in [0, 2^63 - 1] (default: the scenario's run.seed)");
  run_cmd->add_option("--out", run.out, "write the log, metrics and plots into this folder");
  run_cmd->add_option("--snapshots", run.snapshots,
                      "T1,T2,...: with --out, also write snapshots.svg: the robot, the humans and the plans at these times (s)")
      ->delimiter(',')
      ->check(number_in(0.0, 1e7));
  run_cmd->add_option("--set", run.sets, "override a scenario key (k=v) or a pipeline key (pipeline.k=v); repeatable");
  run_cmd->add_flag("--json", run.json, "metrics as one JSON document on standard output");

  hanav::framework::app::SoakCommandOptions soak;
  std::string soak_seed;
  auto* soak_cmd = app.add_subcommand(
      "soak", "one long simulated run (the robot shuttles start <-> goal) that samples memory; exit 1 when it grows");
  soak_cmd->add_option("scenario", soak.scenario, "scenario file (e.g. configs/scenarios/crowd_hall.yaml)")->required();
  soak_cmd->add_option("--pipeline", soak.pipeline, "pipeline file (default: the scenario's run.pipeline)");
  auto* soak_seed_opt =
      soak_cmd->add_option("--seed", soak_seed, "seed, a whole number in [0, 2^63 - 1] (default: the scenario's run.seed)");
  soak_cmd->add_option("--set", soak.sets, "override a scenario key (k=v) or a pipeline key (pipeline.k=v); repeatable");
  soak_cmd->add_option("--duration", soak.duration, "simulated seconds (default 3600)")->check(number_in(1.0, 604800.0));
  soak_cmd->add_option("--every", soak.every, "simulated seconds between memory samples (default 60)")->check(number_in(0.1, 86400.0));
  soak_cmd->add_option("--leg", soak.leg, "simulated seconds between the robot's goal changes (default 90)")
      ->check(number_in(1.0, 86400.0));
  soak_cmd->add_option("--warmup", soak.warmup, "simulated seconds before the memory baseline (default 300)")
      ->check(number_in(0.0, 604800.0));
  soak_cmd->add_option("--max-growth-mib", soak.max_growth_mib, "allowed growth after the warm-up, MiB (default 8)")
      ->check(number_in(0.0, 1e6));

  hanav::framework::app::EvalCommandOptions evaluation;
  auto* eval_cmd = app.add_subcommand("eval", "scenarios x pipelines x repetitions: tables, plots, report.html");
  eval_cmd->add_option("scenarios", evaluation.scenarios, "scenario files (none with --merge)");
  eval_cmd->add_option("--pipeline", evaluation.pipelines, "pipeline file (repeatable; default: each scenario's run.pipeline)");
  eval_cmd->add_option("--repetitions", evaluation.repetitions, "runs per scenario and pipeline, seeds seed..seed+N-1")
      ->check(number_in(1, 100000, true));
  eval_cmd->add_option("--out", evaluation.out, "output folder (default: eval)");
  eval_cmd->add_option("--jobs", evaluation.jobs, "parallel runs (default: one per core)")->check(number_in(1, 256, true));
  eval_cmd->add_option("--set", evaluation.sets, "override a scenario key (k=v) or a pipeline key (pipeline.k=v); repeatable");
  eval_cmd->add_option("--variant", evaluation.variants,
                       "NAME:KEY=VALUE[,KEY=VALUE...]: run every pipeline once per variant with these pipeline overrides "
                       "(rows labelled pipeline/NAME); repeatable");
  eval_cmd->add_flag("--json", evaluation.json, "summary.json on standard output");
  eval_cmd->add_option("--shard", evaluation.shard,
                       "K/N: run only the K-th of N deterministic slices of the runs (balanced by timeout) and write "
                       "shard_K_of_N.json; merge the shards with --merge (docs/scaling.md)");
  eval_cmd->add_option("--merge", evaluation.merge,
                       "shard folders (each with shard_K_of_N.json): check they are one evaluation and write its summaries "
                       "and report into --out")
      ->expected(1, -1);
  eval_cmd->add_flag("--resume", evaluation.resume,
                     "skip the runs whose results in --out are complete and of this same evaluation (after a kill)");

  hanav::framework::app::ViewCommandOptions view;
  auto* view_cmd = app.add_subcommand("view", "write the episode player page of a run folder (play, step, seek; no network)");
  view_cmd->add_option("run_dir", view.run_dir, "a run folder (from hanav run --out DIR or hanav eval)")->required();
  view_cmd->add_option("--out", view.out, "the page to write (default: RUN_DIR/player.html)");

  hanav::framework::app::PredictCommandOptions prediction;
  auto* predict_cmd = app.add_subcommand(
      "predict", "human path predictors on ETH/UCY files: ADE / FDE with 8 observed and 12 predicted samples (0.4 s)");
  predict_cmd->add_option("files", prediction.files, "ETH/UCY pedestrian files (frame id x y)")->required();
  predict_cmd->add_option("--predictor", prediction.predictors, "predictor plugin (repeatable; default constant_velocity)");
  predict_cmd->add_option("--set", prediction.sets, "PREDICTOR.param=value: a predictor parameter; repeatable");
  predict_cmd->add_option("--svg", prediction.svg, "write a picture of a few predictions of the first file");
  predict_cmd->add_flag("--json", prediction.json, "records {dataset, predictor, windows, ade_m, fde_m, ms_per_prediction}");

  hanav::framework::app::LiveCommandOptions live;
  auto* live_cmd = app.add_subcommand("live", "run a pipeline on the wall clock with its DDS sources and driver (docs/live.md)");
  live_cmd->add_option("pipeline", live.pipeline, "pipeline file (e.g. configs/pipelines/pepper.yaml)")->required();
  live_cmd->add_option("--set", live.sets, "override key.path=value (repeatable)");
  live_cmd->add_option("--goal", live.goal, "x y yaw (m, m, rad): a goal at start (else from a dds_goal source)")->expected(3)->check(number_in(-kAny, kAny));
  live_cmd->add_option("--start", live.start, "x y yaw (m, m, rad): where a simulated base (sim_base) starts")->expected(3)->check(number_in(-kAny, kAny));
  live_cmd->add_option("--duration", live.duration, "stop after this long (s); default: until SIGINT/SIGTERM")->check(number_in(0.0, 1e7));
  live_cmd->add_flag("--stop-at-goal", live.stop_at_goal, "stop when the goal is reached");
  live_cmd->add_flag("--json", live.json, "the run's statistics as one JSON document on standard output");

  // An example under each sub-command's --help.
  plugins->footer("Example: hanav plugins term");
  validate->footer("Example: hanav validate configs/pipelines/cohan.yaml --set nodes.local_planner.solver.plugin=ceres");
  plan_cmd->footer("Example: hanav plan configs/pipelines/adream_global.yaml --start 2 -4 1.57 --goal 8 20 1.57 --svg path.svg");
  bench_cmd->footer("Example: hanav bench --solver lm --solver ceres --problem straight");
  run_cmd->footer("Example: hanav run configs/scenarios/narrow_corridor_insisting.yaml --pipeline configs/pipelines/cohan.yaml --out run1");
  soak_cmd->footer("Example: hanav soak configs/scenarios/crowd_hall.yaml --set crowd.count=30 --duration 300");
  view_cmd->footer("Example: hanav view run1 && xdg-open run1/player.html");
  eval_cmd->footer("Example: hanav eval configs/scenarios/open_space.yaml configs/scenarios/narrow_corridor.yaml --pipeline configs/pipelines/cohan.yaml --pipeline configs/pipelines/teb_baseline.yaml --repetitions 10 --out eval");
  predict_cmd->footer("Example: hanav predict configs/scenarios/data/eth_ucy/*.txt --predictor constant_velocity --predictor goal_bayes");
  live_cmd->footer("Example: hanav live configs/pipelines/cohan.yaml --start 1.5 2 0 --goal 2.5 2 0 --stop-at-goal");
  // "unknown subcommand 'x'" rather than CLI11's "A subcommand is required".
  if (argc > 1 && argv[1][0] != '-') {
    const std::string first = argv[1];
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), first) == names.end()) {
      fmt::print(stderr, "hanav: unknown subcommand '{}' (commands: {})\nRun with --help for more information.\n", first,
                 fmt::join(names, ", "));
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  hanav::LogLevel level = hanav::LogLevel::kInfo;
  hanav::framework::log::parse_level(global.log_level, level);
  hanav::framework::log::set_level(level);

  if (plugins->parsed()) return hanav::framework::app::run_plugins(global, plugins_filter, json);
  if (validate->parsed()) return hanav::framework::app::run_validate(global, files, sets, json);
  if (plan_cmd->parsed()) return hanav::framework::app::run_plan(global, plan);
  if (bench_cmd->parsed()) return hanav::framework::app::run_bench(global, bench);
  // The range of run.seed in a scenario file; a repetition k uses seed + k.
  const auto parse_seed = [](const std::string& text, std::optional<long>& out) {
    std::int64_t seed = -1;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
    if (ec != std::errc() || end != text.data() + text.size() || seed < 0) {
      fmt::print(stderr, "--seed: must be a whole number from 0 to {}, got '{}'\n", std::numeric_limits<std::int64_t>::max(), text);
      return false;
    }
    out = static_cast<long>(seed);
    return true;
  };
  if (run_cmd->parsed()) {
    if (seed_opt->count() > 0 && !parse_seed(run_seed, run.seed)) return 2;
    return hanav::framework::app::run_run(global, run);
  }
  if (soak_cmd->parsed()) {
    if (soak_seed_opt->count() > 0 && !parse_seed(soak_seed, soak.seed)) return 2;
    return hanav::framework::app::run_soak(global, soak);
  }
  if (eval_cmd->parsed()) return hanav::framework::app::run_eval(global, evaluation);
  if (view_cmd->parsed()) return hanav::framework::app::run_view(view);
  if (predict_cmd->parsed()) return hanav::framework::app::run_predict(global, prediction);
  if (live_cmd->parsed()) return hanav::framework::app::run_live(global, live);
  return 2;
}
