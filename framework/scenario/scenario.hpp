// Scenario files (`hanav_scenario: 1`, docs/spec/scenario.md; keys documented in
// docs/scenarios.md): what to simulate, validated as strictly as pipelines.
//
// The loader resolves every path relative to the scenario file, the robot profile through the
// config search path, and validates each human's `params:` against its model's schema (so it needs
// the plugin registry). Crowds and replays stay descriptions here; `expand_humans` turns them into
// agents for one seed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "framework/config/yaml_file.hpp"
#include "framework/plugin_host/plugin_registry.hpp"
#include "hanav/costmap.hpp"
#include "hanav/human_model.hpp"
#include "hanav/params.hpp"
#include "hanav/types.hpp"

namespace hanav::framework::scenario {

// Limits of what a scenario file may say (docs/scenarios.md, "Limits"), checked at load with the
// key; the simulator checks the steps again for scenarios built in code.
inline constexpr double kMaxCoordinate = 1e6;         // m, every point, pose and corner
inline constexpr double kMinSimDt = 1e-4;             // s
inline constexpr double kMaxTimeout = 7 * 86400.0;    // s of simulated time: a week
inline constexpr std::int64_t kMaxSteps = 2'000'000;  // run.timeout / run.sim_dt
inline constexpr int kMaxHumans = 1000;               // listed + crowd humans of a scenario

struct Wall {
  Point2D from;
  Point2D to;
  double thickness = 0.1;
};
struct Box {
  Point2D center;
  Point2D size;  // full extent along the box's own x and y
  double yaw = 0.0;
};
struct Circle {
  Point2D center;
  double radius = 0.0;
};
struct Geometry {
  Point2D min;
  Point2D max;
  double resolution = 0.05;
  std::vector<Wall> walls;
  std::vector<Box> boxes;
  std::vector<Circle> circles;
};

struct World {
  std::filesystem::path map;       // absolute; empty when `geometry` is used
  std::optional<Geometry> geometry;
};

struct GoalChange {
  double at = 0.0;
  Pose2D goal;
};

struct Robot {
  std::string profile;             // empty when the model is inline
  RobotLimits limits;
  Pose2D start;
  Pose2D goal;
  std::vector<GoalChange> goal_changes;  // sorted by `at`
};

struct Human {
  HumanAgent agent;
  std::string model;               // human_model plugin name
  Params params;                   // validated against the model's schema, defaults filled in
  std::optional<double> end_time;  // s; the human leaves the scene then (replayed pedestrians)
  SourceLocation where;
};

struct SpeedDistribution {
  double mean = 1.34;
  double std = 0.26;
};

struct Crowd {
  int count = 0;
  std::string model;
  Point2D region_min, region_max;
  Point2D goal_region_min, goal_region_max;  // = region unless given
  SpeedDistribution speed;
  bool respawn = false;
  Params params;
};

struct Replay {
  std::filesystem::path file;      // absolute
  double frame_period = 0.04;      // s per frame number
  int start_frame = 0;
  Point2D translate;
  double rotate = 0.0;             // rad, applied before the translation
  int max_humans = 40;
};

struct Perception {
  double field_of_view = 6.283;    // rad, centred on the robot's heading
  double range = 10.0;             // m
  bool occlusion = true;
  double position_noise = 0.0;     // std, m
  double velocity_noise = 0.0;     // std, m/s
  double rate_hz = 10.0;
};

struct RunSettings {
  std::filesystem::path pipeline;  // absolute; empty when the file names none
  double sim_dt = 0.05;
  double timeout = 120.0;
  std::uint64_t seed = 1;
  Perception perception;
};

struct Expectations {
  std::optional<bool> success;
  std::optional<int> collisions;
  std::optional<double> min_human_distance;
  std::optional<double> max_time;
  std::vector<std::string> modes_visited;      // mode names (to_string(PlanningMode)), in order
  std::vector<std::string> modes_not_visited;
  std::vector<int> human_reached_goal;
};

struct Scenario {
  std::filesystem::path file;
  std::string name;
  std::string description;
  World world;
  Robot robot;
  std::vector<Human> humans;
  std::optional<Crowd> crowd;
  std::optional<Replay> replay;
  RunSettings run;
  Expectations expect;
};

// Loads and validates a scenario file; every problem goes to `diagnostics` with file:line:col and
// the dotted key. Checks that need the world (start inside a wall, goal outside the map, humans
// starting inside obstacles) are made on the rasterised map.
std::optional<Scenario> load_scenario(const std::filesystem::path& path, const std::vector<Override>& overrides,
                                      const PluginRegistry& registry, Diagnostics& diagnostics);

// The same, on an already parsed (and overridden) file: what `hanav validate` calls.
std::optional<Scenario> validate_scenario(const YamlFile& file, const PluginRegistry& registry,
                                          Diagnostics& diagnostics);

// True when `root` has the `hanav_scenario` key (for `hanav validate`, which accepts both kinds).
bool is_scenario_file(const YAML::Node& root);

// The world as a grid of Nav2 costs (0 free, 254 lethal; 255 unknown only from a map file's
// unknown pixels): the map_server file through sdk::load_map, or the rasterised `geometry:`. A
// geometry grid covers `bounds` plus a wall ring 1 m thick outside them (so the free floor is exactly
// `bounds`); a cell is lethal when its centre lies outside the bounds or inside a wall (within
// thickness / 2 of its segment: round ends), a box or a circle (boundaries included).
Status world_costmap(const World& world, Costmap& out);

// Writes `grid` as a map_server pair: `yaml_path` and, beside it, `<stem>.pgm`. A grid of 0 / 254 /
// 255 only is written `mode: trinary` (Nav2-compatible); any other cost makes it `mode: raw` (the
// pixel is the cost), so sdk::load_map and the static_map layer read back exactly `grid`.
Status write_map_files(const Costmap& grid, const std::filesystem::path& yaml_path);

// True when a disc of `radius` centred at (x, y) covers the centre of a lethal cell (the loader's
// "start inside a wall" rule; crowd placement uses it too). Cells outside the grid do not count.
bool disc_hits_lethal(const Costmap& grid, double x, double y, double radius);

// The humans of one repetition: the listed ones, then the crowd (drawn from `seed`), then the
// replayed ones (from the file), with ids that do not clash with the listed ones.
Status expand_humans(const Scenario& scenario, std::uint64_t seed, std::vector<Human>& out);

// A markdown section naming every simulated human of the scenario: model, desired speed, radius and
// every model parameter with the defaults filled in (the crowd's and the replay's too), and the
// tracker's perception settings, so that a table of results can be read with the humans it was
// measured against (`hanav eval` appends it to summary.md).
std::string humans_markdown(const Scenario& scenario);

}  // namespace hanav::framework::scenario
