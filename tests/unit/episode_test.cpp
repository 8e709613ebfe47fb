// Whole episodes: a geometry scenario, the teb_baseline pipeline, simulated humans; success,
// timeouts kept and counted, contacts, and determinism (same seed, same log, bit for bit).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "framework/app/scenario_runs.hpp"
#include "framework/app/scratch_dir.hpp"
#include "framework/plugin_host/plugin_registry.hpp"

namespace hanav::framework {
namespace {

namespace fs = std::filesystem;
const std::string kSource = HANAV_SOURCE_DIR;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::path(::testing::TempDir()) / name;
  std::ofstream(p) << text;
  return p;
}

// A 12 m x 4 m hall; the robot crosses it; `humans` and `extra` are appended as YAML.
std::string hall(const std::string& name, const std::string& humans, const std::string& walls = "",
                 double timeout = 40.0) {
  return "hanav_scenario: 1\nname: " + name + R"(
world:
  geometry:
    bounds: [[0, 0], [12, 4]]
    resolution: 0.05
)" + walls + R"(
robot:
  profile: pr2_diff
  start: [1.0, 2.0, 0.0]
  goal: [10.0, 2.0, 0.0]
)" + humans + R"(
run:
  pipeline: )" + kSource + R"(/configs/pipelines/teb_baseline.yaml
  sim_dt: 0.05
  timeout: )" + std::to_string(timeout) + R"(
  seed: 3
expect:
  success: true
  collisions: 0
)";
}

class EpisodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const Status& s : registry_.load_search_path(PluginSearchPath{{HANAV_PLUGIN_DIR}})) ADD_FAILURE() << s.message();
  }
  app::RunOutcome run(const fs::path& file, std::uint64_t seed) {
    Diagnostics d;
    loaded_ = app::load_scenario_for_run(file, {}, registry_, scratch_.path(), d);
    EXPECT_TRUE(loaded_) << d.format();
    auto spec = app::load_pipeline_for(*loaded_, {}, {}, registry_, d);
    EXPECT_TRUE(spec) << d.format();
    app::RunOutcome outcome;
    const Status s = app::run_once(*loaded_, *spec, registry_, seed, outcome);
    EXPECT_TRUE(s) << s.message();
    return outcome;
  }
  PluginRegistry registry_;
  app::ScratchDir scratch_;
  std::optional<app::LoadedScenario> loaded_;
};

TEST_F(EpisodeTest, RobotCrossesTheHallPastAStandingHuman) {
  const fs::path file = write("episode_hall.yaml", hall("hall", R"(humans:
  - {id: 4, model: static, start: [5.5, 3.3, -1.57]}
)"));
  const app::RunOutcome out = run(file, 3);
  EXPECT_EQ(out.log.end, sim::EpisodeEnd::kGoalReached) << out.log.end_reason;
  EXPECT_TRUE(out.metrics.success);
  EXPECT_EQ(out.metrics.collisions, 0);
  EXPECT_TRUE(out.expectations_held);
  EXPECT_GT(out.metrics.path_length, 8.5);
  EXPECT_LT(out.metrics.path_length, 11.0);
  EXPECT_LT(out.metrics.min_human_distance, 2.0);  // it passed by the human
  EXPECT_GT(out.metrics.min_human_distance, 0.64);  // without touching
  ASSERT_FALSE(out.log.cycles.empty());
  // 10 Hz planning on 20 Hz simulation.
  EXPECT_NEAR(static_cast<double>(out.log.steps.size()) / out.log.cycles.size(), 2.0, 0.1);
  // What the player shows besides the plans: the global path from the first cycle on, re-logged
  // only when it changed, and each costmap node once a second when it changed (the static global
  // costmap once), as PNG pictures of the node's grid.
  ASSERT_FALSE(out.log.global_paths.empty());
  EXPECT_EQ(out.log.global_paths.front().t, out.log.cycles.front().t);
  EXPECT_LT(out.log.global_paths.size(), out.log.cycles.size());
  const sim::GlobalPathSample& g = out.log.global_paths.front();
  ASSERT_GT(g.count, 10u);
  EXPECT_NEAR(out.log.global_path_points[g.begin + g.count - 1].x, 10.0, 0.1);
  std::map<std::string, int> per_node;
  double last_t = -1.0;
  for (const sim::CostmapSample& c : out.log.costmaps) {
    ++per_node[c.name];
    EXPECT_GE(c.t, last_t);
    last_t = c.t;
    ASSERT_GT(c.png.size(), 8u);
    EXPECT_EQ(std::string(c.png.begin() + 1, c.png.begin() + 4), "PNG");
    EXPECT_GT(c.geometry.size_x, 0u);
  }
  ASSERT_EQ(per_node.size(), 2u);  // teb_baseline: global_costmap and local_costmap
  EXPECT_EQ(per_node["global_costmap"], 1);  // static: logged once
  EXPECT_GT(per_node["local_costmap"], 1);   // rolling with the robot
  EXPECT_LE(per_node["local_costmap"], static_cast<int>(out.log.end_time / sim::kCostmapLogPeriod) + 1);
}

TEST_F(EpisodeTest, SameSeedSameLogBitForBit) {
  const fs::path file = write("episode_det.yaml", hall("det", R"(humans:
  - {id: 1, model: scripted, start: [11.0, 3.5, 3.14], waypoints: [[6, 3.5], [6, 0.5]], speed: 0.8}
)"));
  const app::RunOutcome a = run(file, 5);
  const app::RunOutcome b = run(file, 5);
  ASSERT_EQ(a.log.steps.size(), b.log.steps.size());
  for (std::size_t i = 0; i < a.log.steps.size(); ++i) {
    ASSERT_EQ(a.log.steps[i].robot.x, b.log.steps[i].robot.x) << i;
    ASSERT_EQ(a.log.steps[i].robot.y, b.log.steps[i].robot.y) << i;
    ASSERT_EQ(a.log.steps[i].robot.theta, b.log.steps[i].robot.theta) << i;
    ASSERT_EQ(a.log.steps[i].command.vx, b.log.steps[i].command.vx) << i;
  }
  ASSERT_EQ(a.log.humans.size(), b.log.humans.size());
  for (std::size_t i = 0; i < a.log.humans.size(); ++i) ASSERT_EQ(a.log.humans[i].x, b.log.humans[i].x) << i;
  // The scripted human reached its last waypoint and the outcome says when.
  ASSERT_EQ(a.log.human_outcomes.size(), 1u);
  EXPECT_FALSE(std::isnan(a.log.human_outcomes[0].reached_time));
}

TEST_F(EpisodeTest, ABlockedRunTimesOutAndIsStillLoggedAndMeasured) {
  // A wall across the hall: no path. The run is not dropped: it ends at the timeout with a log.
  const fs::path file = write("episode_blocked.yaml", hall("blocked", "", R"(    walls:
      - {from: [6, 0], to: [6, 4], thickness: 0.2}
)", 5.0));
  const app::RunOutcome out = run(file, 3);
  EXPECT_EQ(out.log.end, sim::EpisodeEnd::kTimeout);
  EXPECT_FALSE(out.metrics.success);
  EXPECT_FALSE(out.expectations_held);
  EXPECT_NEAR(out.log.steps.back().t, 5.0, 1e-9);
  ASSERT_FALSE(out.log.cycles.empty());
  EXPECT_NE(out.log.cycles.front().status, StatusCode::kOk);  // the global planner finds no path
  EXPECT_EQ(out.log.steps.back().command.vx, 0.0);            // and the robot gets a zero command
}

TEST_F(EpisodeTest, AHumanWalkingIntoTheRobotIsCountedAsOneContact) {
  // The scripted human ignores the robot and walks through its start; the robot cannot escape in time.
  const fs::path file = write("episode_contact.yaml", hall("contact", R"(humans:
  - {id: 2, model: scripted, start: [3.0, 2.0, 3.14], waypoints: [[0.5, 2.0]], speed: 1.5}
)", "", 6.0));
  const app::RunOutcome out = run(file, 3);
  EXPECT_GE(out.metrics.collisions, 1);
  ASSERT_FALSE(out.log.contacts.empty());
  EXPECT_EQ(out.log.contacts.front().object, 2);
  EXPECT_FALSE(out.metrics.success);
}

}  // namespace
}  // namespace hanav::framework
