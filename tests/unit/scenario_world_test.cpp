// The scenario's world and humans: geometry rasterisation, map files written and read back,
// humans expanded for a seed (crowd placement, replayed people), the shipped scenario files, and
// `hanav validate` on scenario files.
#include <gtest/gtest.h>

#include "cli_support.hpp"
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <numbers>
#include <set>

#include "../fixtures/scenarios/scenario_fixtures.hpp"
#include "../../plugins/testing/fake_host.hpp"
#include "framework/scenario/scenario.hpp"
#include "hanav/layer.hpp"
#include "hanav/sdk/map_io.hpp"

namespace hf = hanav::framework;
namespace sc = hanav::framework::scenario;
namespace fs = std::filesystem;
using hanav::cost::kFree;
using hanav::cost::kLethal;

namespace {

const fs::path kSource = HANAV_SOURCE_DIR;
const fs::path kPluginDir = fs::path(HANAV_FIXTURE_PLUGIN_DIR).parent_path() / "plugins";  // <build>/plugins

sc::World geometry_world(sc::Geometry g) {
  sc::World w;
  w.geometry = std::move(g);
  return w;
}

// 4 m x 2 m at 0.1 m; a wall up from (1, 0), a box turned by 90 degrees, a pillar.
sc::Geometry known_geometry() {
  sc::Geometry g;
  g.min = {0.0, 0.0};
  g.max = {4.0, 2.0};
  g.resolution = 0.1;
  g.walls.push_back({{1.0, 0.0}, {1.0, 1.0}, 0.2});
  g.boxes.push_back({{3.0, 1.0}, {0.6, 0.2}, std::numbers::pi / 2.0});
  g.circles.push_back({{2.0, 1.5}, 0.25});
  return g;
}

TEST(WorldCostmap, RasterisesWallsBoxesCirclesAndTheEnclosure) {
  hanav::Costmap map;
  ASSERT_TRUE(sc::world_costmap(geometry_world(known_geometry()), map));
  // The floor is exactly the bounds: a ring of wall cells 1 m thick outside them.
  EXPECT_EQ(map.size_x(), 60u);
  EXPECT_EQ(map.size_y(), 40u);
  EXPECT_DOUBLE_EQ(map.geometry().origin_x, -1.0);
  EXPECT_EQ(map.cost_at(-0.05, 1.0), kLethal);
  EXPECT_EQ(map.cost_at(-0.95, 1.0), kLethal);
  EXPECT_EQ(map.cost_at(4.95, 2.95), kLethal);
  EXPECT_EQ(map.cost_at(0.05, 1.0), kFree);
  EXPECT_EQ(map.cost_at(3.95, 0.35), kFree);
  EXPECT_EQ(map.cost_at(4.05, 0.35), kLethal);
  EXPECT_EQ(map.cost_at(0.5, 2.05), kLethal);
  // Wall: centres within thickness / 2 = 0.1 m of the segment, round end cap.
  EXPECT_EQ(map.cost_at(0.95, 0.5), kLethal);
  EXPECT_EQ(map.cost_at(1.05, 0.5), kLethal);
  EXPECT_EQ(map.cost_at(0.85, 0.5), kFree);
  EXPECT_EQ(map.cost_at(1.15, 0.5), kFree);
  EXPECT_EQ(map.cost_at(1.05, 1.05), kLethal);
  EXPECT_EQ(map.cost_at(1.05, 1.15), kFree);
  // Box turned by 90 degrees: 0.2 m wide in x, 0.6 m tall in y.
  EXPECT_EQ(map.cost_at(2.95, 0.75), kLethal);
  EXPECT_EQ(map.cost_at(3.05, 1.25), kLethal);
  EXPECT_EQ(map.cost_at(3.15, 1.0), kFree);
  EXPECT_EQ(map.cost_at(2.95, 1.35), kFree);
  EXPECT_EQ(map.cost_at(2.75, 1.05), kFree);  // would be inside the unturned box
  // Pillar of radius 0.25 at (2, 1.5).
  EXPECT_EQ(map.cost_at(2.05, 1.55), kLethal);
  EXPECT_EQ(map.cost_at(2.15, 1.65), kLethal);
  EXPECT_EQ(map.cost_at(2.25, 1.55), kFree);  // 0.255 m from the centre
  for (const std::uint8_t c : map.cells()) ASSERT_TRUE(c == kFree || c == kLethal);
  // A disc touching the wall's cells, and one just clear of them.
  EXPECT_TRUE(sc::disc_hits_lethal(map, 1.35, 0.5, 0.31));
  EXPECT_FALSE(sc::disc_hits_lethal(map, 1.35, 0.5, 0.29));
}

TEST(WorldCostmap, BoundsThatAreNoMultipleOfTheResolution) {
  sc::Geometry g;
  g.max = {1.03, 1.0};
  g.resolution = 0.1;
  hanav::Costmap map;
  ASSERT_TRUE(sc::world_costmap(geometry_world(g), map));
  EXPECT_EQ(map.size_x(), 31u);  // 11 cells of floor and a 10-cell ring on either side
  EXPECT_EQ(map.cost_at(0.95, 0.5), kFree);
  EXPECT_EQ(map.cost_at(1.05, 0.5), kLethal);  // centre beyond max.x
}

TEST(WorldCostmap, RefusesHugeGridsAndEmptyWorlds) {
  sc::Geometry g;
  g.max = {10000.0, 10000.0};
  g.resolution = 0.01;
  hanav::Costmap map;
  const hanav::Status s = sc::world_costmap(geometry_world(g), map);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("too large"), std::string::npos) << s.message();
  EXPECT_FALSE(sc::world_costmap(sc::World{}, map));
}

TEST(WriteMapFiles, TrinaryRoundTripThroughLoadMap) {
  const fs::path dir = scenario_fixtures::scratch_copy("map_files");
  hanav::Costmap grid;
  ASSERT_TRUE(sc::world_costmap(geometry_world(known_geometry()), grid));
  grid.set(5, 5, hanav::cost::kUnknown);
  ASSERT_TRUE(sc::write_map_files(grid, dir / "world.yaml"));
  EXPECT_TRUE(fs::exists(dir / "world.pgm"));
  const hanav::sdk::MapLoadResult back = hanav::sdk::load_map((dir / "world.yaml").string());
  ASSERT_TRUE(back.status) << back.status.message();
  EXPECT_EQ(back.meta.mode, hanav::sdk::MapMode::kTrinary);
  EXPECT_EQ(back.grid.geometry(), grid.geometry());  // size, resolution and origin exactly
  EXPECT_EQ(back.grid.cells(), grid.cells());
}

TEST(WriteMapFiles, GradedCostsRoundTripInRawMode) {
  const fs::path dir = scenario_fixtures::scratch_copy("map_files_raw");
  hanav::GridGeometry geometry;
  geometry.size_x = 17;
  geometry.size_y = 16;
  geometry.resolution = 0.07;
  geometry.origin_x = -3.3;
  geometry.origin_y = 12.1;
  hanav::Costmap grid(geometry);
  for (unsigned i = 0; i < grid.cells().size(); ++i) grid.cells()[i] = static_cast<std::uint8_t>(i % 256);
  ASSERT_TRUE(sc::write_map_files(grid, dir / "graded map.yaml"));
  const hanav::sdk::MapLoadResult back = hanav::sdk::load_map((dir / "graded map.yaml").string());
  ASSERT_TRUE(back.status) << back.status.message();
  EXPECT_EQ(back.meta.mode, hanav::sdk::MapMode::kRaw);
  EXPECT_EQ(back.grid.geometry(), grid.geometry());
  EXPECT_EQ(back.grid.cells(), grid.cells());

  EXPECT_FALSE(sc::write_map_files(hanav::Costmap{}, dir / "empty.yaml"));
  EXPECT_FALSE(sc::write_map_files(grid, dir / "no_such_folder" / "m.yaml"));
}

TEST(WriteMapFiles, TheStaticMapLayerReadsTheWrittenWorld) {
  const fs::path library = kPluginDir / "libhanav_static_map.so";
  if (!fs::exists(library)) GTEST_SKIP() << "build hanav_static_map for this test";
  hf::PluginRegistry registry;
  ASSERT_TRUE(registry.load_library(library));
  const fs::path dir = scenario_fixtures::scratch_copy("map_files_layer");
  hanav::Costmap grid;
  ASSERT_TRUE(sc::world_costmap(geometry_world(known_geometry()), grid));
  grid.set(3, 4, hanav::cost::kUnknown);
  ASSERT_TRUE(sc::write_map_files(grid, dir / "world.yaml"));

  hf::PluginPtr<hanav::Layer> layer;
  ASSERT_TRUE(registry.create<hanav::Layer>("static_map", layer));
  hanav::Params params;
  params.set("map", (dir / "world.yaml").string());
  params.set("use_unknown", true);
  hanav::testing::FakeHost host;
  ASSERT_TRUE(layer->configure(params, host));
  ASSERT_TRUE(layer->preferred_geometry());
  EXPECT_EQ(*layer->preferred_geometry(), grid.geometry());
  hanav::Costmap master(grid.geometry(), 7);
  ASSERT_TRUE(layer->on_geometry(master.geometry()));
  hanav::LayerContext context;
  context.first_update = true;
  hanav::WorldBounds bounds;
  layer->update_bounds(context, bounds);
  layer->update_costs(context, master, master.to_cells(bounds));
  EXPECT_EQ(master.cells(), grid.cells());
}

// ---- humans for a seed ------------------------------------------------------------------------

class ExpandHumans : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_fixtures::add_fixture_human_models(registry_);
    dir_ = scenario_fixtures::scratch_copy("expand");
  }
  sc::Scenario load(const std::string& extra) {
    const std::string text = R"(hanav_scenario: 1
name: expand
world: {geometry: {bounds: [[0, 0], [20, 10]], boxes: [{center: [10, 5], size: [2, 2]}]}}
robot: {profile: pr2_diff, start: [1, 5, 0], goal: [19, 5, 0]}
humans:
  - {id: 4, model: static, start: [3, 5, 0]}
  - {id: 9, model: scripted, start: [15, 2, 0], waypoints: [[15, 8]]}
)" + extra;
    hf::Diagnostics d;
    auto s = sc::load_scenario(scenario_fixtures::write_file(dir_ / "e.yaml", text), {}, registry_, d);
    EXPECT_TRUE(s) << d.format();
    return s ? *s : sc::Scenario{};
  }
  hf::PluginRegistry registry_;
  fs::path dir_;
};

const std::string kCrowd = R"(crowd:
  count: 12
  model: social_force
  region: [[1, 1], [19, 9]]
  goal_region: [[12, 1], [19, 9]]
  params: {relaxation_time: 0.7}
)";

TEST_F(ExpandHumans, SameSeedSameCrowdOtherSeedOtherCrowd) {
  const sc::Scenario s = load(kCrowd);
  std::vector<sc::Human> a, b, c;
  ASSERT_TRUE(sc::expand_humans(s, 11, a));
  ASSERT_TRUE(sc::expand_humans(s, 11, b));
  ASSERT_TRUE(sc::expand_humans(s, 12, c));
  ASSERT_EQ(a.size(), 14u);
  ASSERT_EQ(b.size(), a.size());
  int moved = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].agent.id, b[i].agent.id);
    EXPECT_EQ(a[i].agent.start.x, b[i].agent.start.x);
    EXPECT_EQ(a[i].agent.start.y, b[i].agent.start.y);
    EXPECT_EQ(a[i].agent.goal->x, b[i].agent.goal->x);
    EXPECT_EQ(a[i].agent.speed, b[i].agent.speed);
    if (a[i].agent.start.x != c[i].agent.start.x) ++moved;
  }
  EXPECT_EQ(moved, 12);  // every crowd human, none of the listed ones
}

TEST_F(ExpandHumans, CrowdHumansAreSpacedOnFreeFloorWithTheirOwnIds) {
  const sc::Scenario s = load(kCrowd);
  hanav::Costmap map;
  ASSERT_TRUE(sc::world_costmap(s.world, map));
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    std::vector<sc::Human> humans;
    ASSERT_TRUE(sc::expand_humans(s, seed, humans));
    EXPECT_EQ(humans[0].agent.id, 4);  // listed ones first, as written
    EXPECT_EQ(humans[1].agent.id, 9);
    std::set<double> speeds;
    for (std::size_t i = 2; i < humans.size(); ++i) {
      const sc::Human& h = humans[i];
      EXPECT_EQ(h.agent.id, 10 + static_cast<int>(i) - 2);  // after the largest listed id
      EXPECT_EQ(h.model, "social_force");
      EXPECT_DOUBLE_EQ(h.params.real("relaxation_time"), 0.7);
      EXPECT_FALSE(sc::disc_hits_lethal(map, h.agent.start.x, h.agent.start.y, h.agent.radius));
      ASSERT_TRUE(h.agent.goal);
      EXPECT_GE(h.agent.goal->x, 12.0);  // in goal_region
      EXPECT_FALSE(sc::disc_hits_lethal(map, h.agent.goal->x, h.agent.goal->y, h.agent.radius));
      EXPECT_GE(h.agent.speed, 0.3);
      EXPECT_LE(h.agent.speed, 2.0);
      speeds.insert(h.agent.speed);
      const double to_robot = hanav::planar_norm(h.agent.start.x - 1.0, h.agent.start.y - 5.0);
      EXPECT_GE(to_robot, h.agent.radius + 0.34 + 2.0 * h.agent.radius);
      for (std::size_t j = 0; j < i; ++j) {
        const double gap =
            hanav::distance(h.agent.start, humans[j].agent.start) - h.agent.radius - humans[j].agent.radius;
        EXPECT_GE(gap, 2.0 * h.agent.radius) << "humans " << h.agent.id << " and " << humans[j].agent.id;
      }
    }
    EXPECT_GT(speeds.size(), 6u);  // drawn, not one constant
  }
}

TEST_F(ExpandHumans, SpeedsAreClampedAndEmptyCrowdsAddNobody) {
  const sc::Scenario wide = load(kCrowd + "  speed: {mean: 1.0, std: 5.0}\n");
  std::vector<sc::Human> humans;
  ASSERT_TRUE(sc::expand_humans(wide, 3, humans));
  int at_bounds = 0;
  for (std::size_t i = 2; i < humans.size(); ++i) {
    EXPECT_GE(humans[i].agent.speed, 0.3);
    EXPECT_LE(humans[i].agent.speed, 2.0);
    at_bounds += humans[i].agent.speed == 0.3 || humans[i].agent.speed == 2.0;
  }
  EXPECT_GT(at_bounds, 0);
  std::string none = kCrowd;
  none.replace(none.find("count: 12"), 9, "count: 0");
  ASSERT_TRUE(sc::expand_humans(load(none), 3, humans));
  EXPECT_EQ(humans.size(), 2u);
}

TEST_F(ExpandHumans, ReplayedPeopleFollowTheFileAfterTheCrowd) {
  // replay/good.txt: person 1 from frame 10, person 2 from 20, person 3 before 10, person 4 at 30.
  const sc::Scenario s = load(kCrowd + R"(replay:
  file: replay/good.txt
  start_frame: 10
  transform: {translate: [1, 1], rotate: 1.5707963267948966}
)");
  std::vector<sc::Human> humans;
  ASSERT_TRUE(sc::expand_humans(s, 1, humans));
  ASSERT_EQ(humans.size(), 2u + 12u + 3u);
  const sc::Human& first = humans[14];
  EXPECT_EQ(first.agent.id, 22);  // after the crowd's 10..21
  EXPECT_EQ(first.model, "replay");
  EXPECT_NEAR(first.agent.start.x, 0.0, 1e-12);  // (1, 1) turned by 90 degrees, then moved by (1, 1)
  EXPECT_NEAR(first.agent.start.y, 2.0, 1e-12);
  EXPECT_NEAR(first.agent.start.theta, std::numbers::pi / 2.0, 1e-12);  // it walks along +x in the file
  EXPECT_DOUBLE_EQ(first.agent.start_time, 0.0);
  ASSERT_TRUE(first.end_time);
  EXPECT_NEAR(*first.end_time, 0.8, 1e-12);     // (30 - 10) x 0.04 s
  EXPECT_NEAR(first.agent.speed, 1.25, 1e-12);  // 1 m in 0.8 s
  EXPECT_FALSE(first.agent.goal);
  EXPECT_EQ(first.params.string("file"), (dir_ / "replay" / "good.txt").string());
  EXPECT_EQ(first.params.integer("person_id"), 1);
  EXPECT_EQ(first.params.integer("start_frame"), 10);
  EXPECT_DOUBLE_EQ(first.params.real("frame_period"), 0.04);
  EXPECT_EQ(first.params.real_list("translate"), (std::vector<double>{1.0, 1.0}));
  EXPECT_DOUBLE_EQ(first.params.real("rotate"), std::numbers::pi / 2.0);
  EXPECT_EQ(humans[15].params.integer("person_id"), 2);
  EXPECT_NEAR(humans[15].agent.start_time, 0.4, 1e-12);
  EXPECT_EQ(humans[16].params.integer("person_id"), 4);  // person 3 appeared before start_frame
  EXPECT_NEAR(humans[16].agent.start_time, 0.8, 1e-12);
  EXPECT_NEAR(*humans[16].end_time, 0.8, 1e-12);

  sc::Scenario capped = s;
  capped.replay->max_humans = 2;
  ASSERT_TRUE(sc::expand_humans(capped, 1, humans));
  EXPECT_EQ(humans.size(), 16u);
  EXPECT_EQ(humans.back().params.integer("person_id"), 2);
}

// ---- the shipped scenarios ----------------------------------------------------------------------

std::vector<fs::path> shipped_scenarios() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kSource / "configs" / "scenarios"))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ShippedScenarios, AllLoadWithoutProblemsAndExpand) {
  // The real human_model plugins when they are built in this tree; stand-ins for the others.
  hf::PluginRegistry registry;
  if (fs::is_directory(kPluginDir)) registry.load_search_path(hf::PluginSearchPath{{kPluginDir}});
  std::vector<std::string> stand_ins;
  for (const char* m : {"static", "scripted", "social_force", "conflict_aware", "ideal", "replay"})
    if (registry.find(hanav::PluginKind::kHumanModel, m) == nullptr) stand_ins.emplace_back(m);
  scenario_fixtures::add_fixture_human_models(registry, true);
  for (const std::string& m : stand_ins) std::printf("[ note ] human_model '%s': fixture stand-in\n", m.c_str());

  const std::vector<fs::path> files = shipped_scenarios();
  for (const char* name : {"open_space", "narrow_passage", "pillar_corridor", "narrow_corridor", "wide_corridor",
                           "door_crossing_facing", "door_crossing_away", "crowd_hall", "eth_replay", "adream"}) {
    EXPECT_TRUE(
        std::count(files.begin(), files.end(), kSource / "configs" / "scenarios" / (std::string(name) + ".yaml")))
        << name;
  }
  for (const fs::path& file : files) {
    hf::Diagnostics d;
    const auto s = sc::load_scenario(file, {}, registry, d);
    ASSERT_TRUE(s) << file << "\n" << d.format();
    EXPECT_EQ(s->name, file.stem().string());
    EXPECT_FALSE(s->run.pipeline.empty()) << file;
    // Table I and the door crossing with the standing human run on CoHAN's holonomic PR2 (a
    // differential-drive robot meets the walking human late at that door and, before the A* of
    // 2026-12-24, did not clear his line: the scripted human walked into it), the other scenarios on
    // the differential-drive one.
    const bool holonomic = s->name == "open_space" || s->name == "narrow_passage" || s->name == "pillar_corridor" ||
                           s->name.starts_with("narrow_corridor") ||  // and its variants
                           s->name == "door_crossing_facing" || s->name == "door_crossing_away";
    EXPECT_EQ(s->robot.profile, holonomic ? "pr2" : "pr2_diff") << file;
    EXPECT_DOUBLE_EQ(s->run.sim_dt, 0.05) << file;
    EXPECT_EQ(s->run.seed, 1u) << file;
    std::vector<sc::Human> humans;
    ASSERT_TRUE(sc::expand_humans(*s, s->run.seed, humans)) << file;
    EXPECT_FALSE(humans.empty()) << file;
    if (s->replay) {  // the transform puts the replayed people on the floor
      ASSERT_TRUE(s->world.geometry) << file;
      for (const sc::Human& h : humans) {
        EXPECT_GE(h.agent.start.x, s->world.geometry->min.x) << file << " human " << h.agent.id;
        EXPECT_LE(h.agent.start.x, s->world.geometry->max.x) << file << " human " << h.agent.id;
        EXPECT_GE(h.agent.start.y, s->world.geometry->min.y) << file << " human " << h.agent.id;
        EXPECT_LE(h.agent.start.y, s->world.geometry->max.y) << file << " human " << h.agent.id;
      }
    }
  }
}

// ---- `hanav validate` ---------------------------------------------------------------------------

using Cli = hanav::testing::CliResult;
Cli hanav(const std::string& args) { return hanav::testing::run_hanav(args); }

const std::string kHumanFree = R"(hanav_scenario: 1
name: cli_scenario
world: {geometry: {bounds: [[0, 0], [10, 3]], circles: [{center: [5, 1.5], radius: 0.3}]}}
robot: {profile: pr2_diff, start: [1, 1.5, 0], goal: [9, 1.5, 0]}
run: {pipeline: pipeline.yaml, timeout: 40}
)";

TEST(ValidateCommand, AcceptsAValidScenarioFile) {
  const fs::path dir = scenario_fixtures::scratch_copy("cli");
  const fs::path file = scenario_fixtures::write_file(dir / "ok.yaml", kHumanFree);
  const Cli r = hanav("validate " + file.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find(file.string() + ": ok"), std::string::npos) << r.out;
}

TEST(ValidateCommand, PrintsEveryProblemWithFileLineAndColumn) {
  const fs::path dir = scenario_fixtures::scratch_copy("cli_bad");
  std::string text = kHumanFree;
  text.replace(text.find("start: [1, 1.5, 0]"), 18, "start: [1, 1.5]");
  text += "speed_limit: 3\n";
  const fs::path file = scenario_fixtures::write_file(dir / "bad.yaml", text);
  Cli r = hanav("validate " + file.string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find(file.string() + ":4:35: error: robot.start must be a pose [x, y, yaw] of exactly 3 numbers"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(file.string() + ":6:1: error: unknown key 'speed_limit' in a scenario file"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("2 problems found"), std::string::npos) << r.out;

  const fs::path ok = scenario_fixtures::write_file(dir / "ok.yaml", kHumanFree);
  r = hanav("validate " + ok.string() + " --set run.timeout=-5");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("--set run.timeout=-5 (applied to " + ok.string() + "): error: run.timeout must be in (0, 604800]"),
            std::string::npos)
      << r.out;
  r = hanav("validate " + ok.string() + " --set run.timeout=30");
  EXPECT_EQ(r.exit_code, 0) << r.out;
}

TEST(ValidateCommand, AcceptsTheShippedScenarios) {
  for (const char* m : {"static", "scripted", "social_force", "conflict_aware", "replay"}) {
    if (!fs::exists(kPluginDir / (std::string("libhanav_") + m + ".so"))) {
      GTEST_SKIP() << "human_model plugin '" << m << "' is not built in " << kPluginDir << " (build hanav_" << m
                   << "); ShippedScenarios checks the files with stand-ins";
    }
  }
  for (const fs::path& file : shipped_scenarios()) {
    const Cli r = hanav("validate " + file.string());
    EXPECT_EQ(r.exit_code, 0) << file << "\n" << r.out;
  }
}

}  // namespace
