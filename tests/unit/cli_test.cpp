// The `hanav` binary as a user runs it: exit codes and messages of plugins / validate / pending
// sub-commands.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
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
  r = run("--plugin-path " + kFixtures + "/good --plugin-path " + kFixtures + "/duplicate plugins");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("duplicate plugin sink 'fixture_sink'"), std::string::npos) << r.out;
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
  EXPECT_EQ(run("bench --solver no_such_solver").exit_code, 1);
}
