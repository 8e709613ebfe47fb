// Scenario validation (spec/scenario.md): every key is read as written, and every kind of bad input
// is reported with the file, the line and the dotted key, all problems at once.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../fixtures/scenarios/scenario_fixtures.hpp"
#include "framework/scenario/scenario.hpp"

namespace hf = hanav::framework;
namespace sc = hanav::framework::scenario;
namespace fs = std::filesystem;
using scenario_fixtures::line_of;

namespace {

// Valid, and uses every key of the schema except crowd / replay / world.map (tested separately).
const std::string kBase = R"(hanav_scenario: 1
name: loader_base
description: Every key of the schema, valid.
world:
  geometry:
    bounds: [[0, 0], [20, 4]]
    resolution: 0.05
    walls:
      - {from: [10, 0], to: [10, 1.5], thickness: 0.2}
    boxes:
      - {center: [5, 3.2], size: [1.0, 0.6], yaw: 0.3}
    circles:
      - {center: [14, 2.0], radius: 0.4}
robot:
  profile: pr2_diff
  start: [1.0, 2.0, 0.0]
  goal: [18.0, 2.0, 0.0]
  goal_changes:
    - {at: 30.0, goal: [2.0, 1.0, 3.14]}
    - {at: 12.5, goal: [17.0, 3.0, 7.0]}
humans:
  - id: 7
    start: [18.0, 1.0, 3.14]
    model: conflict_aware
    goal: [1.0, 1.0, 3.14]
    speed: 1.1
    params: {attitude: non_stop}
  - id: 2
    start: [12.0, 3.0, 3.14]
    radius: 0.25
    model: scripted
    waypoints: [[8, 3], [2, 3]]
    start_time: 2.0
    pauses: [{at: 8.0, duration: 3.0}]
  - {id: 3, model: static, start: [8.0, 3.5, -1.57]}
run:
  pipeline: pipeline.yaml
  sim_dt: 0.05
  timeout: 60.0
  seed: 4
  perception: {field_of_view: 3.14, range: 8.0, occlusion: false, position_noise: 0.05, velocity_noise: 0.1, rate_hz: 5}
expect:
  success: true
  collisions: 0
  min_human_distance: 0.4
  max_time: 50.0
  modes_visited: [DualBand, SingleBand]
  modes_not_visited: [Backoff]
  human_reached_goal: [7, 2]
)";

// `text` with `from` replaced by `to` (fails the test when `from` is not there).
std::string edit(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the scenario text";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

class ScenarioLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_fixtures::add_fixture_human_models(registry_);
    dir_ = scenario_fixtures::scratch_copy("scenario_loader");
  }

  std::optional<sc::Scenario> load(const std::string& text, const std::vector<std::string>& sets = {}) {
    text_ = text;
    path_ = scenario_fixtures::write_file(dir_ / "s.yaml", text);
    diagnostics_ = {};
    std::vector<hf::Override> overrides;
    for (const auto& s : sets) {
      hf::Override o;
      EXPECT_TRUE(hf::parse_override(s, o, diagnostics_));
      overrides.push_back(o);
    }
    return sc::load_scenario(path_, overrides, registry_, diagnostics_);
  }

  // The problem whose message contains `part`; fails the test when there is none.
  hf::Diagnostic problem(const std::string& part) {
    for (const auto& d : diagnostics_.items())
      if (d.message.find(part) != std::string::npos) return d;
    ADD_FAILURE() << "no problem mentions '" << part << "'; got:\n" << diagnostics_.format();
    return {};
  }
  // A problem mentioning `part`, located in the scenario file on the line holding `line_marker`.
  void expect_problem(const std::string& part, const std::string& line_marker, const std::string& key) {
    const hf::Diagnostic d = problem(part);
    EXPECT_EQ(d.where.file, path_.string()) << d.format();
    EXPECT_EQ(d.where.line, line_of(text_, line_marker)) << d.format();
    EXPECT_GT(d.where.column, 0) << d.format();
    EXPECT_EQ(d.key, key) << d.format();
  }

  hf::PluginRegistry registry_;
  fs::path dir_;
  fs::path path_;
  std::string text_;
  hf::Diagnostics diagnostics_;
};

TEST_F(ScenarioLoader, ReadsEveryKeyAsWritten) {
  const auto s = load(kBase);
  ASSERT_TRUE(s) << diagnostics_.format();
  EXPECT_EQ(s->name, "loader_base");
  EXPECT_EQ(s->description, "Every key of the schema, valid.");
  EXPECT_EQ(s->file, path_);
  ASSERT_TRUE(s->world.geometry);
  const sc::Geometry& g = *s->world.geometry;
  EXPECT_DOUBLE_EQ(g.max.x, 20.0);
  EXPECT_DOUBLE_EQ(g.max.y, 4.0);
  ASSERT_EQ(g.walls.size(), 1u);
  EXPECT_DOUBLE_EQ(g.walls[0].thickness, 0.2);
  ASSERT_EQ(g.boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(g.boxes[0].yaw, 0.3);
  EXPECT_DOUBLE_EQ(g.boxes[0].size.y, 0.6);
  ASSERT_EQ(g.circles.size(), 1u);
  EXPECT_DOUBLE_EQ(g.circles[0].radius, 0.4);

  EXPECT_EQ(s->robot.profile, "pr2_diff");
  EXPECT_DOUBLE_EQ(s->robot.limits.max_vel_x_backwards, 0.4);  // from configs/robots/pr2_diff.yaml
  EXPECT_DOUBLE_EQ(s->robot.limits.footprint_radius, 0.34);
  EXPECT_DOUBLE_EQ(s->robot.goal.x, 18.0);
  ASSERT_EQ(s->robot.goal_changes.size(), 2u);
  EXPECT_DOUBLE_EQ(s->robot.goal_changes[0].at, 12.5);                                    // sorted by time
  EXPECT_NEAR(s->robot.goal_changes[0].goal.theta, 7.0 - 2.0 * std::numbers::pi, 1e-12);  // normalised

  ASSERT_EQ(s->humans.size(), 3u);
  const sc::Human& h7 = s->humans[0];
  EXPECT_EQ(h7.agent.id, 7);
  EXPECT_EQ(h7.model, "conflict_aware");
  ASSERT_TRUE(h7.agent.goal);
  EXPECT_DOUBLE_EQ(h7.agent.goal->x, 1.0);
  EXPECT_DOUBLE_EQ(h7.agent.speed, 1.1);
  EXPECT_EQ(h7.params.string("attitude"), "non_stop");
  EXPECT_EQ(h7.where.line, line_of(kBase, "  - id: 7"));
  const sc::Human& h2 = s->humans[1];
  EXPECT_DOUBLE_EQ(h2.agent.radius, 0.25);
  ASSERT_EQ(h2.agent.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(h2.agent.waypoints[1].x, 2.0);
  EXPECT_DOUBLE_EQ(h2.agent.start_time, 2.0);
  ASSERT_EQ(h2.agent.pauses.size(), 1u);
  EXPECT_DOUBLE_EQ(h2.agent.pauses[0].duration, 3.0);
  EXPECT_FALSE(h2.params.boolean("loop"));           // the model's default filled in
  EXPECT_DOUBLE_EQ(s->humans[2].agent.radius, 0.3);  // default

  EXPECT_EQ(s->run.pipeline, dir_ / "pipeline.yaml");
  EXPECT_TRUE(s->run.pipeline.is_absolute());
  EXPECT_DOUBLE_EQ(s->run.timeout, 60.0);
  EXPECT_EQ(s->run.seed, 4u);
  EXPECT_DOUBLE_EQ(s->run.perception.field_of_view, 3.14);
  EXPECT_FALSE(s->run.perception.occlusion);
  EXPECT_DOUBLE_EQ(s->run.perception.velocity_noise, 0.1);
  EXPECT_DOUBLE_EQ(s->run.perception.rate_hz, 5.0);

  EXPECT_EQ(s->expect.success, true);
  EXPECT_EQ(s->expect.collisions, 0);
  EXPECT_EQ(s->expect.max_time, 50.0);
  EXPECT_EQ(s->expect.modes_visited, (std::vector<std::string>{"DualBand", "SingleBand"}));
  EXPECT_EQ(s->expect.human_reached_goal, (std::vector<int>{7, 2}));
  EXPECT_FALSE(s->crowd);
  EXPECT_FALSE(s->replay);
}

TEST_F(ScenarioLoader, OptionalBlocksTakeTheirDefaults) {
  const auto s = load(R"(hanav_scenario: 1
name: minimal
world: {geometry: {bounds: [[0, 0], [5, 5]]}}
robot: {model: {footprint_radius: 0.25}, start: [1, 1, 0], goal: [4, 4, 0]}
)");
  ASSERT_TRUE(s) << diagnostics_.format();
  EXPECT_DOUBLE_EQ(s->world.geometry->resolution, 0.05);
  EXPECT_TRUE(s->robot.profile.empty());
  EXPECT_DOUBLE_EQ(s->robot.limits.footprint_radius, 0.25);
  EXPECT_DOUBLE_EQ(s->robot.limits.max_vel_x, 0.7);  // schema default
  EXPECT_TRUE(s->humans.empty());
  EXPECT_TRUE(s->run.pipeline.empty());
  EXPECT_DOUBLE_EQ(s->run.sim_dt, 0.05);
  EXPECT_DOUBLE_EQ(s->run.timeout, 120.0);
  EXPECT_EQ(s->run.seed, 1u);
  EXPECT_DOUBLE_EQ(s->run.perception.field_of_view, 6.283);
  EXPECT_TRUE(s->run.perception.occlusion);
  EXPECT_FALSE(s->expect.success);
  EXPECT_TRUE(s->expect.modes_visited.empty());
}

TEST_F(ScenarioLoader, UnknownKeysAtEveryLevelAreReportedTogether) {
  std::string text = edit(kBase, "description: Every key of the schema, valid.\n",
                          "description: Every key of the schema, valid.\ncolour: red\n");
  text = edit(text, "  profile: pr2_diff\n", "  profile: pr2_diff\n  speed_limit: 2\n");
  text = edit(text, "thickness: 0.2}", "thickness: 0.2, height: 2}");
  text = edit(text, "    speed: 1.1\n", "    speed: 1.1\n    nickname: bob\n");
  text = edit(text, "rate_hz: 5}", "rate_hz: 5, fov: 2}");
  text = edit(text, "{attitude: non_stop}", "{attitude: non_stop, mood: 1}");
  EXPECT_FALSE(load(text));
  expect_problem("unknown key 'colour' in a scenario file", "colour: red", "colour");
  expect_problem("unknown key 'speed_limit' in the robot block", "speed_limit: 2", "robot.speed_limit");
  expect_problem("unknown key 'height' in a wall", "height: 2", "world.geometry.walls.0.height");
  expect_problem("unknown key 'nickname' in the human at humans.0", "nickname: bob", "humans.0.nickname");
  expect_problem("unknown key 'fov' in the perception block", "fov: 2", "run.perception.fov");
  expect_problem("human_model 'conflict_aware': unknown parameter 'mood' (known: attitude)", "mood: 1",
                 "humans.0.params.mood");
  EXPECT_EQ(diagnostics_.size(), 6u) << diagnostics_.format();
}

TEST_F(ScenarioLoader, MissingRequiredKeys) {
  std::string text = edit(kBase, "  goal: [18.0, 2.0, 0.0]\n", "");
  text = edit(text, "name: loader_base\n", "");
  text = edit(text, "  - {id: 3, model: static,", "  - {model: static,");
  text = edit(text, "    start: [12.0, 3.0, 3.14]\n", "");
  EXPECT_FALSE(load(text));
  expect_problem("a scenario file is missing the required key 'name'", "hanav_scenario: 1", "name");
  expect_problem("the robot block is missing the required key 'goal'", "  profile: pr2_diff", "robot.goal");
  expect_problem("the human at humans.2 is missing the required key 'id'", "  - {model: static", "humans.2.id");
  expect_problem("the human at humans.1 is missing the required key 'start'", "  - id: 2", "humans.1.start");

  EXPECT_FALSE(load("hanav_scenario: 1\nname: x\nrobot: {profile: pr2_diff, start: [1, 1, 0], goal: [2, 2, 0]}\n"));
  expect_problem("a scenario file is missing the required key 'world'", "hanav_scenario", "world");
  EXPECT_FALSE(
      load("name: x\nworld: {geometry: {bounds: [[0, 0], [5, 5]]}}\n"
           "robot: {profile: pr2_diff, start: [1, 1, 0], goal: [2, 2, 0]}\n"));
  expect_problem("missing the required key 'hanav_scenario'", "name: x", "hanav_scenario");
  EXPECT_FALSE(load(edit(kBase, "    bounds: [[0, 0], [20, 4]]\n", "")));
  expect_problem("the geometry block is missing the required key 'bounds'", "    resolution: 0.05",
                 "world.geometry.bounds");
}

TEST_F(ScenarioLoader, PosesAndPointsMustHaveTheRightLength) {
  std::string text = edit(kBase, "  start: [1.0, 2.0, 0.0]", "  start: [1.0, 2.0]");
  text = edit(text, "    goal: [1.0, 1.0, 3.14]", "    goal: [1.0, 1.0, 3.14, 0]");
  text = edit(text, "waypoints: [[8, 3], [2, 3]]", "waypoints: [[8, 3, 1], [2, 3]]");
  text = edit(text, "{center: [14, 2.0], radius: 0.4}", "{center: [14, two], radius: 0.4}");
  text = edit(text, "bounds: [[0, 0], [20, 4]]", "bounds: [[20, 4], [0, 0]]");
  EXPECT_FALSE(load(text));
  expect_problem("robot.start must be a pose [x, y, yaw] of exactly 3 numbers, got a list of 2", "  start: [1.0, 2.0]",
                 "robot.start");
  expect_problem("humans.0.goal must be a pose [x, y, yaw] of exactly 3 numbers, got a list of 4",
                 "goal: [1.0, 1.0, 3.14, 0]", "humans.0.goal");
  expect_problem("humans.1.waypoints.0 must be a point [x, y] of exactly 2 numbers, got a list of 3",
                 "waypoints:", "humans.1.waypoints.0");
  expect_problem("world.geometry.circles.0.center must be a point", "two", "world.geometry.circles.0.center");
  expect_problem("min < max on both axes", "bounds:", "world.geometry.bounds");
}

TEST_F(ScenarioLoader, StartsInsideWallsAreRefused) {
  std::string text = edit(kBase, "  start: [1.0, 2.0, 0.0]", "  start: [5.0, 3.2, 0.0]");  // in the box
  text = edit(text, "    start: [18.0, 1.0, 3.14]", "    start: [10.3, 1.0, 3.14]");       // 0.2 m from the wall
  text = edit(text, "start: [8.0, 3.5, -1.57]", "start: [8.0, 3.8, -1.57]");               // against the border
  EXPECT_FALSE(load(text));
  expect_problem("the robot's start (5, 3.2) is inside an obstacle: a lethal cell lies within its radius 0.34 m",
                 "  start: [5.0, 3.2, 0.0]", "robot.start");
  expect_problem("human 7's start (10.3, 1) is inside an obstacle", "start: [10.3", "humans.0.start");
  expect_problem("human 3's start (8, 3.8) is inside an obstacle", "start: [8.0, 3.8", "humans.2.start");
  EXPECT_EQ(diagnostics_.size(), 3u) << diagnostics_.format();
  // 0.45 m from the wall's face is enough room for the 0.3 m human.
  EXPECT_TRUE(load(edit(kBase, "    start: [18.0, 1.0, 3.14]", "    start: [10.55, 1.0, 3.14]")))
      << diagnostics_.format();
}

TEST_F(ScenarioLoader, GoalsOutsideTheMapAreRefused) {
  std::string text = edit(kBase, "  goal: [18.0, 2.0, 0.0]", "  goal: [25.0, 2.0, 0.0]");
  text = edit(text, "[[8, 3], [2, 3]]", "[[8, 3], [2, -3]]");
  text = edit(text, "goal: [2.0, 1.0, 3.14]", "goal: [2.0, 4.5, 3.14]");
  EXPECT_FALSE(load(text));
  expect_problem("the robot's goal (25, 2) is outside the map, which spans [[0, 0], [20, 4]]", "  goal: [25.0",
                 "robot.goal");
  expect_problem("human 2's waypoint (2, -3) is outside the map", "[2, -3]", "humans.1.waypoints.1");
  expect_problem("the robot's goal (2, 4.5) is outside the map", "goal: [2.0, 4.5", "robot.goal_changes.0.goal");
}

TEST_F(ScenarioLoader, MapFileWorldIsCheckedOnTheLoadedMap) {
  // tests/fixtures/scenarios/maps/room.yaml: 4 m x 2 m from (-1, -1), a block at x 0.8..1.2, y < 0.
  const std::string room = R"(hanav_scenario: 1
name: room
world: {map: maps/room.yaml}
robot:
  model: {footprint_radius: 0.3, max_vel_x: 0.5}
  start: [0.0, 0.4, 0.0]
  goal: [2.2, 0.4, 0.0]
)";
  const auto s = load(room);
  ASSERT_TRUE(s) << diagnostics_.format();
  EXPECT_EQ(s->world.map, dir_ / "maps" / "room.yaml");
  EXPECT_FALSE(s->world.geometry);
  EXPECT_DOUBLE_EQ(s->robot.limits.max_vel_x, 0.5);

  EXPECT_FALSE(load(edit(edit(room, "start: [0.0, 0.4, 0.0]", "start: [1.0, -0.5, 0.0]"), "goal: [2.2, 0.4, 0.0]",
                         "goal: [5.0, 0.0, 0.0]")));
  expect_problem("the robot's start (1, -0.5) is inside an obstacle", "start: [1.0, -0.5", "robot.start");
  expect_problem("the robot's goal (5, 0) is outside the map, which spans [[-1, -1], [3, 1]]", "goal: [5.0",
                 "robot.goal");

  EXPECT_FALSE(load(edit(room, "maps/room.yaml", "maps/none.yaml")));
  expect_problem("world.map: the map file 'maps/none.yaml' not found", "world:", "world.map");
  EXPECT_FALSE(load(edit(room, "maps/room.yaml", "pipeline.yaml")));  // exists, but is no map
  expect_problem("pipeline.yaml", "world:", "world.map");
}

TEST_F(ScenarioLoader, UnknownHumanModelNamesTheKnownOnes) {
  EXPECT_FALSE(load(edit(kBase, "model: static", "model: teleporter")));
  expect_problem(
      "unknown human model 'teleporter' (known: conflict_aware, ideal, replay, scripted, social_force, static",
      "model: teleporter", "humans.2.model");
  EXPECT_EQ(diagnostics_.size(), 1u) << diagnostics_.format();
}

TEST_F(ScenarioLoader, HumanIdsArePositiveAndUnique) {
  EXPECT_FALSE(load(edit(kBase, "{id: 3, model: static", "{id: 7, model: static")));
  expect_problem("duplicate human id 7 (already used by humans.0)", "{id: 7, model", "humans.2.id");
  EXPECT_FALSE(load(edit(kBase, "{id: 3, model: static", "{id: 0, model: static")));
  expect_problem("humans.2.id must be in [1, 1000000000], got 0", "{id: 0", "humans.2.id");
  EXPECT_FALSE(load(edit(kBase, "{id: 3, model: static", "{id: 2.5, model: static")));
  expect_problem("humans.2.id must be a whole number, got '2.5'", "{id: 2.5", "humans.2.id");
}

TEST_F(ScenarioLoader, ModelsGetTheFieldsTheyNeed) {
  std::string text = edit(kBase, "    waypoints: [[8, 3], [2, 3]]\n", "");
  text = edit(text, "    goal: [1.0, 1.0, 3.14]\n", "");
  text = edit(text, "{attitude: non_stop}", "{attitude: rude}");
  EXPECT_FALSE(load(text));
  expect_problem("model 'scripted' needs `waypoints: [[x, y], ...]` or `goal: [x, y, yaw]`", "  - id: 2",
                 "humans.1.waypoints");
  expect_problem("model 'conflict_aware' walks to a goal and needs `goal: [x, y, yaw]`", "  - id: 7", "humans.0.goal");
  expect_problem("parameter 'attitude' = 'rude' is not one of: cooperative, non_stop, stop_look, harass", "rude",
                 "humans.0.params.attitude");
  for (const std::string model : {"social_force", "ideal"}) {
    std::string goalless = edit(kBase, "    goal: [1.0, 1.0, 3.14]\n", "");
    goalless = edit(goalless, "    params: {attitude: non_stop}\n", "");
    EXPECT_FALSE(load(edit(goalless, "model: conflict_aware", "model: " + model)));
    expect_problem("model '" + model + "' walks to a goal", "  - id: 7", "humans.0.goal");
  }
  // A scripted human with a goal and no waypoints is fine.
  EXPECT_TRUE(load(edit(kBase, "    waypoints: [[8, 3], [2, 3]]\n", "    goal: [2, 3, 0]\n"))) << diagnostics_.format();
}

TEST_F(ScenarioLoader, RangesAreChecked) {
  std::string text = edit(kBase, "    resolution: 0.05", "    resolution: 0");
  text = edit(text, "radius: 0.4}", "radius: -1}");
  text = edit(text, "field_of_view: 3.14", "field_of_view: 7");
  text = edit(text, "  timeout: 60.0", "  timeout: 0");
  text = edit(text, "  sim_dt: 0.05", "  sim_dt: -0.1");
  text = edit(text, "rate_hz: 5}", "rate_hz: 0}");
  text = edit(text, "    speed: 1.1", "    speed: 0");
  text = edit(text, "    radius: 0.25", "    radius: 0");
  text = edit(text, "size: [1.0, 0.6]", "size: [0.0, 0.6]");
  text = edit(text, "position_noise: 0.05", "position_noise: -1");
  text = edit(text, "  collisions: 0", "  collisions: -2");
  text = edit(text, "  seed: 4", "  seed: -4");
  EXPECT_FALSE(load(text));
  expect_problem("world.geometry.resolution must be > 0, got 0", "resolution: 0", "world.geometry.resolution");
  expect_problem("world.geometry.circles.0.radius must be in (0, 1000000], got -1", "radius: -1",
                 "world.geometry.circles.0.radius");
  expect_problem("run.perception.field_of_view must be in (0, 6.28", "field_of_view: 7",
                 "run.perception.field_of_view");
  expect_problem("run.timeout must be in (0, 604800], got 0", "timeout: 0", "run.timeout");
  expect_problem("run.sim_dt must be in [0.0001, 10], got -0.1", "sim_dt: -0.1", "run.sim_dt");
  expect_problem("run.perception.rate_hz must be > 0", "rate_hz: 0", "run.perception.rate_hz");
  expect_problem("humans.0.speed must be > 0, got 0", "speed: 0", "humans.0.speed");
  expect_problem("humans.1.radius must be > 0, got 0", "    radius: 0", "humans.1.radius");
  expect_problem("world.geometry.boxes.0.size must be positive on both axes", "size: [0.0",
                 "world.geometry.boxes.0.size");
  expect_problem("run.perception.position_noise must be >= 0, got -1", "position_noise: -1",
                 "run.perception.position_noise");
  expect_problem("expect.collisions must be in [0, 1000000], got -2", "collisions: -2", "expect.collisions");
  expect_problem("run.seed must be in [0, ", "seed: -4", "run.seed");
}

TEST_F(ScenarioLoader, VersionNameWorldAndRobotChoices) {
  std::string text = edit(kBase, "hanav_scenario: 1", "hanav_scenario: 2");
  text = edit(text, "name: loader_base", "name: Loader-Base");
  text = edit(text, "world:\n", "world:\n  map: maps/room.yaml\n");
  text = edit(text, "  profile: pr2_diff\n", "  profile: pr2_diff\n  model: {max_vel_x: 1.0}\n");
  EXPECT_FALSE(load(text));
  expect_problem("unsupported scenario format version", "hanav_scenario: 2", "hanav_scenario");
  expect_problem("scenario name 'Loader-Base' must match [a-z0-9_]+", "name: Loader-Base", "name");
  expect_problem("the world block takes exactly one of `map:` and `geometry:`, not both", "  map: maps/room.yaml",
                 "world");
  expect_problem("the robot block takes exactly one of `profile:` and `model:`, not both", "  profile: pr2_diff",
                 "robot");

  EXPECT_FALSE(load(edit(kBase, "  profile: pr2_diff\n", "")));
  expect_problem("the robot block needs `profile: <name>` (configs/robots/) or `model: {...}`", "  start: [1.0, 2.0",
                 "robot");
  EXPECT_FALSE(load(edit(kBase, "  profile: pr2_diff\n", "  profile: wall_e\n")));
  expect_problem("robot profile 'wall_e' not found", "profile: wall_e", "robot.profile");
  EXPECT_FALSE(load(edit(kBase, "  profile: pr2_diff\n", "  model: {max_vel_x: -1}\n")));
  expect_problem("robot model: parameter 'max_vel_x' = -1 is out of range", "max_vel_x: -1", "robot.model.max_vel_x");
  EXPECT_FALSE(load(edit(kBase, "world:\n  geometry:", "world:\n  geo:")));
  expect_problem("unknown key 'geo' in the world block", "  geo:", "world.geo");
}

TEST_F(ScenarioLoader, PipelineMustExistAndExpectationsMustBeMeaningful) {
  std::string text = edit(kBase, "pipeline: pipeline.yaml", "pipeline: ../nowhere.yaml");
  text = edit(text, "modes_visited: [DualBand, SingleBand]", "modes_visited: [DualBand, Flying, Backoff]");
  text = edit(text, "human_reached_goal: [7, 2]", "human_reached_goal: [7, 99]");
  EXPECT_FALSE(load(text));
  expect_problem("run.pipeline: the pipeline file '../nowhere.yaml' not found", "pipeline: ../nowhere", "run.pipeline");
  expect_problem("unknown planning mode 'Flying' (modes: SingleBand, DualBand, VelObs, Backoff)",
                 "modes_visited:", "expect.modes_visited.1");
  expect_problem("mode 'Backoff' is both expected and excluded", "modes_not_visited:", "expect.modes_not_visited");
  expect_problem("no human has id 99 (listed: 2, 3, 7", "human_reached_goal:", "expect.human_reached_goal");
  EXPECT_FALSE(load(edit(kBase, "human_reached_goal: [7, 2]", "human_reached_goal: [3]")));
  expect_problem("human 3 has neither `goal:` nor `waypoints:`", "human_reached_goal: [3]",
                 "expect.human_reached_goal");
}

TEST_F(ScenarioLoader, ReplayFileMissingOrMalformed) {
  const std::string replay = kBase + "replay:\n  file: replay/good.txt\n  start_frame: 10\n";
  const auto s = load(replay);
  ASSERT_TRUE(s) << diagnostics_.format();
  ASSERT_TRUE(s->replay);
  EXPECT_EQ(s->replay->file, dir_ / "replay" / "good.txt");
  EXPECT_EQ(s->replay->start_frame, 10);
  EXPECT_DOUBLE_EQ(s->replay->frame_period, 0.04);
  EXPECT_EQ(s->replay->max_humans, 40);

  EXPECT_FALSE(load(edit(replay, "replay/good.txt", "replay/none.txt")));
  expect_problem("replay.file: the pedestrian file 'replay/none.txt' not found", "file: replay/none.txt",
                 "replay.file");
  EXPECT_FALSE(load(edit(replay, "replay/good.txt", "replay/malformed.txt")));
  const hf::Diagnostic d = problem("malformed pedestrian file: ");
  EXPECT_NE(d.message.find("malformed.txt:4: expected four numbers 'frame person_id x y'"), std::string::npos)
      << d.message;
  expect_problem("malformed.txt:4:", "file: replay/malformed.txt", "replay.file");
  EXPECT_FALSE(load(edit(replay, "start_frame: 10", "start_frame: 100")));
  expect_problem("no person appears at or after frame 100", "start_frame: 100", "replay.start_frame");
  EXPECT_FALSE(load(replay + "  speed: 2\n"));
  expect_problem("unknown key 'speed' in the replay block", "  speed: 2", "replay.speed");
}

TEST_F(ScenarioLoader, CrowdBlock) {
  const std::string crowd = kBase + R"(crowd:
  count: 5
  model: social_force
  region: [[2, 0.5], [9.5, 3.5]]
  speed: {mean: 1.2, std: 0.1}
  respawn: true
  params: {relaxation_time: 0.8}
)";
  const auto s = load(crowd);
  ASSERT_TRUE(s) << diagnostics_.format();
  ASSERT_TRUE(s->crowd);
  EXPECT_EQ(s->crowd->count, 5);
  EXPECT_DOUBLE_EQ(s->crowd->goal_region_max.x, 9.5);  // = region when absent
  EXPECT_DOUBLE_EQ(s->crowd->speed.std, 0.1);
  EXPECT_TRUE(s->crowd->respawn);
  EXPECT_DOUBLE_EQ(s->crowd->params.real("relaxation_time"), 0.8);

  EXPECT_FALSE(load(edit(crowd, "region: [[2, 0.5], [9.5, 3.5]]", "region: [[2, 0.5], [28, 3.5]]")));
  expect_problem("crowd.region extends outside the map, which spans [[0, 0], [20, 4]]", "region:", "crowd.region");
  EXPECT_FALSE(load(edit(crowd, "count: 5", "count: 60")));  // 60 people do not fit in 7.5 m x 3 m, 0.6 m apart
  expect_problem("crowd: could not place human", "region:", "crowd.region");
  EXPECT_FALSE(load(edit(edit(crowd, "count: 5", "count: -1"), "model: social_force", "model: replay")));
  expect_problem("crowd.count must be in [0, 1000], got -1", "count: -1", "crowd.count");
  expect_problem("a crowd cannot use the replay model", "model: replay", "crowd.model");
  // Found by fuzz_scenario: a crowd without its required region threw YAML::InvalidNode out of the
  // validator (the error was located at the missing key's node). Now: a missing-key error.
  EXPECT_FALSE(load(edit(crowd, "  region: [[2, 0.5], [9.5, 3.5]]\n", "")));
  EXPECT_NE(diagnostics_.format().find("region"), std::string::npos) << diagnostics_.format();
}

TEST_F(ScenarioLoader, SetOverridesApplyBeforeValidation) {
  auto s = load(kBase, {"run.timeout=30", "humans.0.speed=0.8", "robot.goal=[17, 1, 0]"});
  ASSERT_TRUE(s) << diagnostics_.format();
  EXPECT_DOUBLE_EQ(s->run.timeout, 30.0);
  EXPECT_DOUBLE_EQ(s->humans[0].agent.speed, 0.8);
  EXPECT_DOUBLE_EQ(s->robot.goal.y, 1.0);

  EXPECT_FALSE(load(kBase, {"run.timeout=-1", "run.speed=3", "robot.start=[1, 2]"}));
  const auto from_set = [&](const std::string& part, const std::string& set) {
    const hf::Diagnostic d = problem(part);
    EXPECT_EQ(d.where.file.rfind("--set " + set, 0), 0u) << d.format();
    EXPECT_NE(d.where.file.find(path_.string()), std::string::npos) << d.format();
  };
  from_set("run.timeout must be in (0, 604800], got -1", "run.timeout=-1");
  from_set("unknown key 'speed' in the run block", "run.speed=3");
  from_set("robot.start must be a pose [x, y, yaw] of exactly 3 numbers, got a list of 2", "robot.start=[1, 2]");
  EXPECT_FALSE(load(kBase, {"humans.5.speed=1"}));
  problem("'5' is not an index of the list (it has 3 items)");
}

}  // namespace
