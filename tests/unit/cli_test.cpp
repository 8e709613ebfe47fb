// The `hanav` binary as a user runs it: exit codes and messages of plugins / validate / pending
// sub-commands.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace fs = std::filesystem;

namespace {

using Result = hanav::testing::CliResult;
Result run(const std::string& args) { return hanav::testing::run_hanav(args); }

Result run_stdout(const std::string& args) {
  return run(args + " 2>/dev/null");
}

const std::string kFixtures = HANAV_FIXTURE_PLUGIN_DIR;
const std::string kSource = HANAV_SOURCE_DIR;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::path(::testing::TempDir()) / name;
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(Cli, PluginsJsonListsTheRealPlugins) {
  const Result r = run_stdout("plugins --json");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  for (const char* name : {"\"static_map\"", "\"inflation\"", "\"astar\"", "\"run_log\""}) {
    EXPECT_NE(r.out.find(name), std::string::npos) << name << " missing from\n" << r.out;
  }
  EXPECT_NE(r.out.find("\"inflation_radius\""), std::string::npos);
  EXPECT_EQ(r.out.front(), '[');
}

TEST(Cli, PluginPathAddsLibrariesAndRefusalsExitNonZero) {
  Result r = run_stdout("--plugin-path " + kFixtures + "/good plugins --json");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("\"fixture_sink\""), std::string::npos);
  r = run("--plugin-path " + kFixtures + "/wrong_abi plugins");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("libfixture_wrong_abi.so: plugin ABI version 99.0 is incompatible"), std::string::npos) << r.out;
  r = run("--plugin-path " + kFixtures + "/not_a_plugin/libfixture_not_a_plugin.so plugins");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("is not a hanav plugin library"), std::string::npos) << r.out;
  // The same plugin in two search-path entries: the earlier shadows the later, with a warning.
  r = run("--plugin-path " + kFixtures + "/good --plugin-path " + kFixtures + "/duplicate plugins fixture_sink");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("libfixture_duplicate.so: sink 'fixture_sink' is shadowed by"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1.2.3"), std::string::npos) << "the earlier one's version: " << r.out;
}

TEST(Cli, ValidateAcceptsTheShippedPipelines) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kSource + "/configs/pipelines")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const Result r = run("validate " + entry.path().string());
    EXPECT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.out;
  }
  EXPECT_GE(files, 2);
}

TEST(Cli, ValidateRefusesAConstraintRoleForALeastSquaresSolver) {
  const std::string file = kSource + "/configs/pipelines/teb_local.yaml";
  Result r = run("validate " + file + " --set nodes.local_planner.terms.0.role=constraint");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("solver 'lm' cannot handle constraints"), std::string::npos) << r.out;
  r = run("validate " + file + " --set nodes.local_planner.terms.0.role=constraint --set nodes.local_planner.solver.plugin=ipopt");
  EXPECT_EQ(r.exit_code, 0) << r.out;
}

TEST(Cli, ValidatePrintsEveryProblemWithFileLineColumn) {
  const fs::path p = write("cli_bad.yaml", R"(hanav_pipeline: 1
name: bad
robot: {profile: pr2}
nodes:
  costmap:
    kind: costmap
    layers:
      - {plugin: static_map, params: {map: nowhere.yaml, colour: red}}
      - {plugin: inflation, params: {inflation_radius: wide}}
  planner: {plugin: astar, inputs: {costmap: costmapp}}
)");
  const Result r = run("validate " + p.string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find(p.string() + ":8:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unknown parameter 'colour'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(p.string() + ":9:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'inflation_radius' must be a finite number"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(p.string() + ":10:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("names no node 'costmapp'"), std::string::npos) << r.out;
}

TEST(Cli, ValidateWithSetOverride) {
  const std::string file = kSource + "/configs/pipelines/adream_global.yaml";
  Result r = run("validate " + file + " --set nodes.global_planner.params.cost_factor=-5");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("--set nodes.global_planner.params.cost_factor=-5"), std::string::npos) << r.out;
  r = run("validate " + file + " --set nodes.global_planner.params.cost_factor=5");
  EXPECT_EQ(r.exit_code, 0) << r.out;
}

TEST(Cli, MalformedYamlAndMissingFile) {
  const fs::path p = write("cli_malformed.yaml", "hanav_pipeline: 1\nname: [x\n");
  Result r = run("validate " + p.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find(p.string() + ":"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("YAML syntax error"), std::string::npos) << r.out;
  r = run("validate /nonexistent/pipeline.yaml");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("/nonexistent/pipeline.yaml: error: cannot open file"), std::string::npos) << r.out;
}

TEST(Cli, MissingMapFileIsReportedWhenBuilding) {
  const fs::path p = write("cli_nomap.yaml", R"(hanav_pipeline: 1
name: nomap
robot: {profile: pr2}
nodes:
  costmap: {kind: costmap, layers: [{plugin: static_map, params: {map: /nonexistent/map.yaml}}]}
  planner: {plugin: astar, inputs: {costmap: costmap}}
)");
  const Result r = run("plan " + p.string() + " --start 0 0 0 --goal 1 1 0");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("/nonexistent/map.yaml"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(p.string() + ":5:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("nodes.costmap.layers.0 (plugin layer 'static_map')"), std::string::npos) << r.out;
}

// `hanav live` on the wall clock with the simulated base (cohan.yaml's sim_base, no DDS): it gets
// to the goal and stops there; a missing file is an error.
TEST(Cli, LiveDrivesASimulatedBaseOnTheWallClock) {
  const Result r = run("live " + std::string(HANAV_SOURCE_DIR) +
                       "/configs/pipelines/cohan.yaml --start 1.5 2.0 0 --goal 2.5 2.0 0 --stop-at-goal --duration 30 --json");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("\"end\":\"goal reached\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"overruns\":"), std::string::npos) << r.out;
  const Result missing = run("live missing_pipeline.yaml");
  EXPECT_EQ(missing.exit_code, 1) << missing.out;
  EXPECT_NE(missing.out.find("missing_pipeline.yaml"), std::string::npos) << missing.out;
}

// A failing cycle in `hanav live` is logged with its reason, at most about once a second with the
// repeats counted (a goal in a wall fails every cycle: 25 cycles in 2.5 s give 3 lines, not 25).
TEST(Cli, LiveLogsFailedCyclesWithTheirReasonRateLimited) {
  const Result r = run("live " + std::string(HANAV_SOURCE_DIR) +
                       "/configs/pipelines/cohan.yaml --start 1.5 2.0 0 --goal 3.975 0.025 0 --duration 2.5");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  const std::string line = "cycle failed";
  std::size_t lines = 0;
  for (std::size_t at = r.out.find(line); at != std::string::npos; at = r.out.find(line, at + 1)) ++lines;
  EXPECT_GE(lines, 2u) << r.out;
  EXPECT_LE(lines, 4u) << r.out;
  EXPECT_NE(r.out.find("is in an obstacle"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("since the last report)"), std::string::npos) << r.out;
}

TEST(Cli, PlanFindsAPathOnTheAdreamMap) {
  const fs::path svg = fs::path(::testing::TempDir()) / "cli_adream.svg";
  const fs::path csv = fs::path(::testing::TempDir()) / "cli_adream.csv";
  const Result r = run_stdout("plan " + kSource + "/configs/pipelines/adream_global.yaml --start 2.0 -4.0 1.57 "
                              "--goal 8.0 20.0 1.57 --json --svg " + svg.string() + " --set nodes.log.params.path=" +
                              csv.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("\"status\": \"ok\""), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(svg));
  EXPECT_GT(fs::file_size(svg), 1000u);
  std::ifstream in(csv);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_NE(header.find("global_path_length"), std::string::npos) << header;
  EXPECT_FALSE(row.empty());
}

TEST(Cli, BenchJsonHasOneRecordPerProblemAndSolver) {
  const Result r = run_stdout("bench --solver lm --repetitions 2 --problem straight/50 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* key : {"\"problem\"", "\"solver\"", "\"poses\"", "\"humans\"", "\"human_bands\"", "\"median_ms\"", "\"p95_ms\"",
                          "\"max_ms\"", "\"iterations\"", "\"final_cost\"", "\"max_violation\""}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  }
  // straight/50/0, /2, /5 (robot only) and straight/50/hb1, /hb2, /hb3, /hb5 (human bands) with lm, all planned.
  std::size_t records = 0;
  for (std::size_t at = r.out.find("\"solver\": \"lm\""); at != std::string::npos; at = r.out.find("\"solver\": \"lm\"", at + 1)) ++records;
  EXPECT_EQ(records, 7u) << r.out;
  EXPECT_NE(r.out.find("\"human_bands\": 5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"human_bands\": 0"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("\"status\": \"ok\""), r.out.find("\"status\""));
  const auto unknown = run("bench --solver no_such_solver");
  EXPECT_EQ(unknown.exit_code, 2) << "bad usage";
  EXPECT_NE(unknown.out.find("no solver 'no_such_solver' (solvers: "), std::string::npos) << unknown.out;
}

// Shell conventions (issue #13): results on standard output, logs on standard error; --version;
// unknown sub-commands, filters and problems that match nothing exit 2 naming what exists; global
// options after the sub-command; a missing --plugin-path folder is warned about.
TEST(Cli, ResultsGoToStandardOutputAndMistakesAreNamed) {
  const Result version = run_stdout("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("hanav 0.1.0 (plugin ABI ", 0), 0u) << version.out;

  const Result unknown = run("frobnicate");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.out.find("unknown subcommand 'frobnicate' (commands: plugins, validate,"), std::string::npos) << unknown.out;

  const Result solvers = run_stdout("plugins solver");
  EXPECT_EQ(solvers.exit_code, 0);
  EXPECT_NE(solvers.out.find("solver          lm "), std::string::npos) << "the listing is on stdout: " << solvers.out;
  EXPECT_EQ(solvers.out.find("term "), std::string::npos) << "only solvers: " << solvers.out;
  const Result lm = run_stdout("plugins lm");
  EXPECT_EQ(lm.out.find("solver          ceres"), std::string::npos) << lm.out;
  EXPECT_NE(lm.out.find("solver          lm "), std::string::npos) << lm.out;
  const Result node = run_stdout("plugins band_planner");
  EXPECT_NE(node.out.find("node            band_planner"), std::string::npos) << "built-in node parameters: " << node.out;
  EXPECT_NE(node.out.find("dt_ref"), std::string::npos) << node.out;
  const Result none = run("plugins no_such_thing");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.out.find("(kinds: driver, global_planner,"), std::string::npos) << none.out;

  const Result after = run("plugins --plugin-path /nonexistent_hanav_dir solver 2>&1 >/dev/null");
  EXPECT_EQ(after.exit_code, 0) << after.out;
  EXPECT_NE(after.out.find("--plugin-path /nonexistent_hanav_dir: no such file or folder"), std::string::npos) << after.out;

  const Result problem = run("bench --problem no_such_problem");
  EXPECT_EQ(problem.exit_code, 2);
  EXPECT_NE(problem.out.find("(problems: straight/50/0,"), std::string::npos) << problem.out;

  const Result help = run_stdout("soak --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--duration FLOAT:NUMBER=3600"), std::string::npos) << "defaults shown: " << help.out;
  EXPECT_NE(help.out.find("Example: hanav soak configs/scenarios/crowd_hall.yaml"), std::string::npos) << help.out;

  const Result valid = run_stdout("validate " + kSource + "/configs/pipelines/cohan.yaml");
  EXPECT_EQ(valid.exit_code, 0);
  EXPECT_NE(valid.out.find("cohan.yaml: ok"), std::string::npos) << valid.out;
}

TEST(Cli, RunSaysWhatItWroteAndItsJsonCarriesTheOutcome) {
  const std::string scenario = kSource + "/configs/scenarios/open_space.yaml";
  const Result text = run_stdout("run " + scenario);
  EXPECT_EQ(text.exit_code, 0) << text.out;
  EXPECT_NE(text.out.find("scenario open_space | pipeline teb_baseline | seed 1 | goal reached"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("no files written (--out DIR"), std::string::npos) << text.out;
  const Result json = run_stdout("run " + scenario + " --json --seed 3");
  ASSERT_EQ(json.exit_code, 0) << json.out;
  const auto doc = nlohmann::json::parse(json.out);
  EXPECT_EQ(doc["scenario"], "open_space");
  EXPECT_EQ(doc["pipeline"], "teb_baseline");
  EXPECT_EQ(doc["seed"], 3);
  EXPECT_EQ(doc["end_reason"].get<std::string>().rfind("goal reached", 0), 0u) << doc["end_reason"];
  EXPECT_TRUE(doc["expectations_held"].get<bool>());
  EXPECT_FALSE(doc["expectations"].empty());
  EXPECT_TRUE(doc["out"].is_null());
  EXPECT_TRUE(doc["metrics"].contains("success")) << json.out;
}

TEST(Cli, EvalIntoAFolderOfAnEarlierEvaluationReplacesItsRuns) {
  const fs::path out = fs::path(::testing::TempDir()) / "cli_eval_again";
  fs::remove_all(out);
  const std::string args = "eval " + kSource + "/configs/scenarios/open_space.yaml --repetitions 1 --out " + out.string();
  ASSERT_EQ(run(args).exit_code, 0);
  fs::create_directories(out / "runs" / "stale_scenario");  // as if an earlier eval had run another scenario
  const Result again = run(args);
  EXPECT_EQ(again.exit_code, 0) << again.out;
  EXPECT_NE(again.out.find("holds an earlier evaluation; it is replaced"), std::string::npos) << again.out;
  EXPECT_FALSE(fs::exists(out / "runs" / "stale_scenario"));
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "runs" / "open_space" / "teb_baseline" / "seed_1" / "steps.csv")) << "this evaluation's run stays";
  // A folder of someone else's (no marker): only warned about, nothing of theirs removed.
  const fs::path theirs = fs::path(::testing::TempDir()) / "cli_eval_theirs";
  fs::remove_all(theirs);
  fs::create_directories(theirs / "runs" / "their_results");
  std::ofstream(theirs / "summary.json") << "[]";
  const Result foreign = run("eval " + kSource + "/configs/scenarios/open_space.yaml --repetitions 1 --out " + theirs.string());
  EXPECT_EQ(foreign.exit_code, 0) << foreign.out;
  EXPECT_NE(foreign.out.find("holds no hanav evaluation"), std::string::npos) << foreign.out;
  EXPECT_TRUE(fs::exists(theirs / "runs" / "their_results"));
}

// Issue #13: `validate` knows every file hanav reads (robot profiles, map_server maps), and a
// pipeline given where a scenario is expected (or the reverse) is said in one line.
TEST(Cli, ValidateKnowsRobotProfilesAndMapsAndTheWrongKindOfFileIsOneLine) {
  const Result known = run_stdout("validate " + kSource + "/configs/robots/pepper.yaml " + kSource + "/configs/maps/laas_adream.yaml");
  EXPECT_EQ(known.exit_code, 0) << known.out;
  EXPECT_NE(known.out.find("pepper.yaml: ok"), std::string::npos) << known.out;
  EXPECT_NE(known.out.find("laas_adream.yaml: ok"), std::string::npos) << known.out;
  const fs::path dir = fs::path(::testing::TempDir()) / "cli_validate_kinds";
  fs::create_directories(dir);
  std::ofstream(dir / "robot.yaml") << "hanav_robot: 1\nname: x\nmodel: {max_vel_x: -3}\n";
  std::ofstream(dir / "map.yaml")
      << "image: nothere.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const Result bad = run("validate " + (dir / "robot.yaml").string() + " " + (dir / "map.yaml").string());
  EXPECT_EQ(bad.exit_code, 1) << bad.out;
  EXPECT_NE(bad.out.find("robot.yaml:3:"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("'max_vel_x' = -3 is out of range"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("nothere.pgm: cannot open image file"), std::string::npos) << bad.out;

  const Result missing_map = run("validate " + kSource +
                                  "/configs/pipelines/cohan.yaml --set nodes.global_costmap.layers.0.params.map=/nowhere/map.yaml");
  EXPECT_EQ(missing_map.exit_code, 1) << missing_map.out;
  EXPECT_NE(missing_map.out.find("cohan.yaml:19:"), std::string::npos) << "located: " << missing_map.out;
  EXPECT_NE(missing_map.out.find("parameter 'map' names /nowhere/map.yaml, which does not exist (key "
                                 "'nodes.global_costmap.layers.0.params.map')"),
            std::string::npos)
      << missing_map.out;

  const Result pipeline_as_scenario = run("run " + kSource + "/configs/pipelines/cohan.yaml");
  EXPECT_EQ(pipeline_as_scenario.exit_code, 2);
  EXPECT_NE(pipeline_as_scenario.out.find("this is a pipeline file (hanav_pipeline: 1), not a scenario"), std::string::npos)
      << pipeline_as_scenario.out;
  EXPECT_EQ(pipeline_as_scenario.out.find("unknown key"), std::string::npos) << "one line: " << pipeline_as_scenario.out;
  const Result scenario_as_pipeline = run("live " + kSource + "/configs/scenarios/open_space.yaml");
  EXPECT_NE(scenario_as_pipeline.exit_code, 0);
  EXPECT_NE(scenario_as_pipeline.out.find("this is a scenario file (hanav_scenario: 1), not a pipeline"), std::string::npos)
      << scenario_as_pipeline.out;
}

// human_delay's companion run (the humans without the robot) builds no sinks: a run_log file holds
// the robot's run (it was re-created by the companion and left with its header alone).
TEST(Cli, ARunLogSinkKeepsTheRobotsRun) {
  const fs::path csv = fs::path(::testing::TempDir()) / "cli_run_log.csv";
  fs::remove(csv);
  const Result r = run("run " + kSource + "/configs/scenarios/open_space.yaml --set 'pipeline.nodes.log={kind: sink, plugin: "
                       "run_log, params: {path: " + csv.string() + "}}'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(csv);
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_GT(lines, 100) << "one row per planning cycle of the 15 s run";
}
