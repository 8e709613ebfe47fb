// `hanav run` and `hanav eval` as a user runs them: exit codes (0 expectations hold, 1 they do not,
// 2 bad input), the files they write, byte-for-byte determinism of the run log, the JSON records.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_support.hpp"

namespace fs = std::filesystem;

namespace {

using hanav::testing::run_hanav;
const std::string kSource = HANAV_SOURCE_DIR;
const std::string kOpenSpace = kSource + "/configs/scenarios/open_space.yaml";

using hanav::testing::read_text;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("cli_run_" + name);
  fs::remove_all(p);
  return p;
}

TEST(RunCommand, HoldsTheOpenSpaceExpectationsAndWritesItsFiles) {
  const fs::path out = scratch("open");
  const auto r = run_hanav("run " + kOpenSpace + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("success            yes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("expect collisions"), std::string::npos) << r.out;
  for (const char* f : {"steps.csv", "humans.csv", "events.csv", "timing.csv", "plans.csv", "global_plan.csv", "costmaps.csv",
                        "metrics.json", "run.json", "map.png", "player.html", "timeseries.svg", "trajectory.svg"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const nlohmann::json run = nlohmann::json::parse(read_text(out / "run.json"));
  EXPECT_EQ(run["scenario"], "open_space");
  EXPECT_EQ(run["end"], "goal_reached");
  EXPECT_GT(run["map"]["size_x"].get<int>(), 0);
  // `hanav view` writes the same page again; a folder that is not a run is refused (exit 2).
  const auto view = run_hanav("view " + out.string() + " --out " + (out / "again.html").string());
  EXPECT_EQ(view.exit_code, 0) << view.out;
  EXPECT_EQ(read_text(out / "again.html"), read_text(out / "player.html"));
  const fs::path not_a_run = scratch("not_a_run");
  fs::create_directories(not_a_run);
  const auto refused = run_hanav("view " + not_a_run.string() + " 2>&1");
  EXPECT_EQ(refused.exit_code, 2) << refused.out;
  EXPECT_NE(refused.out.find("not a run folder"), std::string::npos) << refused.out;
  // --snapshots writes snapshots.svg beside the others, and needs --out.
  const auto snap = run_hanav("run " + kOpenSpace + " --out " + out.string() + " --snapshots 1,2.5");
  EXPECT_EQ(snap.exit_code, 0) << snap.out;
  EXPECT_NE(read_text(out / "snapshots.svg").find(">2.5 s</text>"), std::string::npos);
  const auto no_out = run_hanav("run " + kOpenSpace + " --snapshots 1 2>&1");
  EXPECT_EQ(no_out.exit_code, 2) << no_out.out;
  EXPECT_NE(no_out.out.find("--snapshots needs --out"), std::string::npos) << no_out.out;
  const nlohmann::json m = nlohmann::json::parse(read_text(out / "metrics.json"));
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_GT(m["path_length"].get<double>(), 8.0);
}

TEST(RunCommand, SameSeedGivesTheSameLogByteForByte) {
  const fs::path a = scratch("det_a"), b = scratch("det_b"), c = scratch("det_c");
  ASSERT_EQ(run_hanav("run " + kOpenSpace + " --seed 4 --out " + a.string()).exit_code, 0);
  ASSERT_EQ(run_hanav("run " + kOpenSpace + " --seed 4 --out " + b.string()).exit_code, 0);
  ASSERT_EQ(run_hanav("run " + kOpenSpace + " --seed 5 --out " + c.string()).exit_code, 0);
  for (const char* f : {"steps.csv", "humans.csv", "events.csv", "plans.csv", "global_plan.csv", "costmaps.csv", "run.json"}) {
    EXPECT_EQ(read_text(a / f), read_text(b / f)) << f;
    EXPECT_FALSE(read_text(a / f).empty()) << f;
  }
  EXPECT_NE(read_text(a / "steps.csv"), read_text(c / "steps.csv"));  // the tracker noise differs per seed
}

TEST(RunCommand, ExitsOneWhenAnExpectationFails) {
  const auto r = run_hanav("run " + kOpenSpace + " --set expect.max_time=2.0");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("max_time"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("VIOLATED"), std::string::npos) << r.out;
}

TEST(RunCommand, ExitsTwoOnBadInputNamingFileAndKey) {
  auto r = run_hanav("run " + kOpenSpace + " --set run.sim_dtt=0.1");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("sim_dtt"), std::string::npos) << r.out;
  r = run_hanav("run /nonexistent/scenario.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("/nonexistent/scenario.yaml"), std::string::npos) << r.out;
  r = run_hanav("run " + kOpenSpace + " --pipeline /nonexistent/pipeline.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("/nonexistent/pipeline.yaml"), std::string::npos) << r.out;
  // A pipeline key goes to the pipeline and is validated there.
  r = run_hanav("run " + kOpenSpace + " --set pipeline.nodes.local_planner.solver.plugin=no_such_solver");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("no_such_solver"), std::string::npos) << r.out;
}

TEST(EvalCommand, RepetitionsAndPipelinesMakeOneRecordEachWithTheMetricKeys) {
  const fs::path out = scratch("eval");
  // The crossing: in open_space the InHuS-like human walks round a blind robot (its detours).
  const std::string crossing = kSource + "/configs/scenarios/open_space_crossing.yaml";
  const auto r = run_hanav("eval " + crossing + " --pipeline " + kSource + "/configs/pipelines/teb_baseline.yaml --pipeline " +
                           kSource + "/configs/pipelines/teb_blind.yaml --repetitions 2 --jobs 2 --json --out " + out.string() +
                           " 2>/dev/null");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json records = nlohmann::json::parse(r.out);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0]["scenario"], "open_space_crossing");
  EXPECT_EQ(records[0]["pipeline"], "teb_baseline");
  EXPECT_EQ(records[1]["pipeline"], "teb_blind");
  for (const auto& rec : records) {
    EXPECT_EQ(rec["repetitions"], 2);
    for (const char* key : {"success_rate", "collisions", "path_length", "time_to_goal", "min_human_distance", "min_ttc",
                            "mean_jerk", "cycle_ms_median"})
      EXPECT_TRUE(rec.contains(key)) << key;
    EXPECT_TRUE(rec["path_length"].contains("mean"));
    EXPECT_TRUE(rec["path_length"].contains("std"));
  }
  EXPECT_EQ(records[0]["success_rate"], 1.0);    // the baseline gives way
  EXPECT_GT(records[1]["collisions"].get<int>(), 0);  // the blind planner walks into the human
  for (const char* f : {"summary.md", "summary.csv", "summary.json", "report.html"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_TRUE(fs::exists(out / "runs/open_space_crossing/teb_baseline/seed_1/timeseries.svg"));
  EXPECT_TRUE(fs::exists(out / "runs/open_space_crossing/teb_blind/seed_2/trajectory.svg"));
  EXPECT_TRUE(fs::exists(out / "runs/open_space_crossing/teb_blind/seed_2/player.html"));
  const std::string html = read_text(out / "report.html");
  EXPECT_NE(html.find("runs/open_space_crossing/teb_baseline/seed_1/timeseries.svg"), std::string::npos);
  EXPECT_NE(html.find("href=\"runs/open_space_crossing/teb_baseline/seed_1/player.html\""), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);  // opens with no network
  EXPECT_EQ(html.find("https://"), std::string::npos);
  const std::string summary = read_text(out / "summary.md");
  EXPECT_NE(summary.find("| Scenario | Pipeline | Success | Collisions | Path Length (m)"), std::string::npos);
  // Beside the table: the humans it was measured against, model and parameters (defaults filled in).
  const std::size_t humans = summary.find("## Simulated humans");
  ASSERT_NE(humans, std::string::npos) << summary;
  EXPECT_NE(summary.find("### open_space_crossing", humans), std::string::npos) << summary;
  EXPECT_NE(summary.find("| 1 | scripted |", humans), std::string::npos) << summary;
  EXPECT_NE(summary.find("Tracker: field of view", humans), std::string::npos) << summary;
}

}  // namespace
