// hanav: one binary, sub-commands (ARCHITECTURE.md §11). `--json` output goes to standard output
// as one JSON document; human-readable text goes to standard error.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "framework/app/commands.hpp"
#include "framework/core/log.hpp"

using hanav::framework::app::GlobalOptions;

int main(int argc, char** argv) {
  CLI::App app{"hanav: human-aware robot navigation (CoHAN re-created as plugins)", "hanav"};
  app.require_subcommand(1);
  GlobalOptions global;
  app.add_option("--plugin-path", global.plugin_path,
                 "extra plugin folder or library (repeatable; searched before HANAV_PLUGIN_PATH and the defaults)");
  app.add_option("--log-level", global.log_level, "debug | info | warn | error")
      ->check(CLI::IsMember({"debug", "info", "warn", "error"}));

  bool json = false;
  auto* plugins = app.add_subcommand("plugins", "list every plugin found: kind, name, library, version, parameters");
  plugins->add_flag("--json", json, "one JSON document on standard output");

  std::vector<std::string> files, sets;
  auto* validate = app.add_subcommand("validate", "check pipeline files; print every problem with file:line:col");
  validate->add_option("files", files, "pipeline (or scenario) files")->required();
  validate->add_option("--set", sets, "override key.path=value before validation (repeatable)");
  validate->add_flag("--json", json, "problems as one JSON document on standard output");

  hanav::framework::app::PlanOptions plan;
  auto* plan_cmd = app.add_subcommand("plan", "build a pipeline's costmap and global planner, plan one path, draw it");
  plan_cmd->add_option("pipeline", plan.pipeline, "pipeline file")->required();
  plan_cmd->add_option("--start", plan.start, "x y yaw (m, m, rad)")->expected(3)->required();
  plan_cmd->add_option("--goal", plan.goal, "x y yaw (m, m, rad)")->expected(3)->required();
  plan_cmd->add_option("--svg", plan.svg, "write the map and the path as an SVG picture");
  plan_cmd->add_option("--set", plan.sets, "override key.path=value (repeatable)");
  plan_cmd->add_flag("--json", plan.json, "metrics as one JSON document on standard output");

  hanav::framework::app::BenchCommandOptions bench;
  auto* bench_cmd = app.add_subcommand("bench", "planning-cycle and solver benchmark on fixed problems");
  bench_cmd->add_option("--solver", bench.solvers, "solver plugin to bench (repeatable; default: every solver)");
  bench_cmd->add_option("--repetitions", bench.repetitions, "cycles per problem and solver")->check(CLI::Range(1, 100000));
  bench_cmd->add_option("--problem", bench.problem_filter, "only problems whose name contains this (e.g. l_turn/100)");
  bench_cmd->add_option("--mode", bench.mode, "cycle: one planning cycle (4 outer x 5 inner); converged: solve to convergence")
      ->check(CLI::IsMember({"cycle", "converged"}));
  bench_cmd->add_flag("--json", bench.json, "records as one JSON document on standard output");

  // Later issues: the commands exist now and say honestly what they wait for.
  std::vector<std::string> rest;
  struct Pending {
    const char* name;
    const char* help;
    const char* arrives_with;
  };
  const Pending pending[] = {
      {"run", "one simulated episode of a scenario", "the simulator (issue #4)"},
      {"eval", "repeated runs, metrics table, plots, report", "the simulator (issue #4)"},
      {"live", "real-time operation with DDS sources and a driver", "the DDS and driver work (a later issue)"},
  };
  std::vector<CLI::App*> pending_cmds;
  for (const auto& p : pending) {
    auto* cmd = app.add_subcommand(p.name, p.help);
    cmd->allow_extras();
    pending_cmds.push_back(cmd);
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

  if (plugins->parsed()) return hanav::framework::app::run_plugins(global, json);
  if (validate->parsed()) return hanav::framework::app::run_validate(global, files, sets, json);
  if (plan_cmd->parsed()) return hanav::framework::app::run_plan(global, plan);
  if (bench_cmd->parsed()) return hanav::framework::app::run_bench(global, bench);
  for (std::size_t i = 0; i < pending_cmds.size(); ++i) {
    if (pending_cmds[i]->parsed()) return hanav::framework::app::run_not_yet(pending[i].name, pending[i].arrives_with);
  }
  return 2;
}
