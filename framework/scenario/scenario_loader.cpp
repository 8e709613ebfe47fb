// Loading and validating scenario files (spec/scenario.md): the top level, `world:`, `robot:`,
// `run:` and `expect:` here, humans / crowd / replay in their own files, and the checks that need
// the world built (starts inside walls, goals outside the map). Like pipeline validation, every
// problem is collected with file:line:col and the dotted key before the loader gives up.
#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <numbers>
#include <set>

#include "framework/config/robot_profile.hpp"
#include "framework/scenario/scenario_detail.hpp"
#include "hanav/numeric.hpp"
#include "hanav/world.hpp"

namespace hanav::framework::scenario {
namespace {

using detail::Fields;
using detail::item_key;
using detail::RealRange;

// A disc the world must have room for: a start, goal or waypoint of the robot or a human.
struct Placement {
  YAML::Node node;
  std::string key;
  Point2D where;
  double radius = 0.0;
  std::string who;   // "the robot", "human 3"
  std::string what;  // "start", "goal", "waypoint"
};

bool valid_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(),
                                   [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; });
}

class ScenarioValidator {
 public:
  ScenarioValidator(const YamlFile& file, const PluginRegistry& registry, Diagnostics& diagnostics)
      : file_(file), registry_(registry), diagnostics_(diagnostics), ctx_{&file, &diagnostics}, fields_(ctx_) {}

  std::optional<Scenario> run() {
    const YAML::Node& root = file_.root;
    const std::size_t before = diagnostics_.size();
    s_.file = std::filesystem::absolute(file_.path).lexically_normal();
    if (root.IsMap() && root["hanav_pipeline"] && !root["hanav_scenario"]) {  // one line, not one per key
      ctx_.error(root["hanav_pipeline"], "hanav_pipeline",
                 "this is a pipeline file (hanav_pipeline: 1), not a scenario: give it with --pipeline, or "
                 "`hanav live` it");
      return std::nullopt;
    }
    check_keys(root,
               {{"hanav_scenario", true},
                {"name", true},
                {"description"},
                {"world", true},
                {"robot", true},
                {"humans"},
                {"crowd"},
                {"replay"},
                {"run"},
                {"expect"}},
               "", "a scenario file", ctx_);
    if (const auto v = root["hanav_scenario"]; v && (!v.IsScalar() || v.Scalar() != "1")) {
      ctx_.error(v, "hanav_scenario", "unsupported scenario format version (this hanav reads hanav_scenario: 1)");
    }
    if (const auto v = root["name"]; v && fields_.text(v, "name", s_.name) && !valid_name(s_.name)) {
      ctx_.error(v, "name", fmt::format("scenario name '{}' must match [a-z0-9_]+", s_.name));
    }
    if (const auto v = root["description"]) fields_.text(v, "description", s_.description);
    if (const auto v = root["world"]) parse_world(v);
    if (const auto v = root["robot"]) parse_robot(v);
    if (const auto v = root["humans"]) detail::parse_humans(v, fields_, registry_, s_.humans, human_items_);
    if (const auto v = root["crowd"]) {
      Crowd crowd;
      if (detail::parse_crowd(v, fields_, registry_, crowd)) s_.crowd = std::move(crowd);
    }
    if (const std::size_t crowd = s_.crowd ? static_cast<std::size_t>(s_.crowd->count) : 0;
        s_.humans.size() + crowd > static_cast<std::size_t>(kMaxHumans)) {
      const YAML::Node where = root["humans"] ? root["humans"] : root["crowd"]["count"];
      ctx_.error(where, root["humans"] ? "humans" : "crowd.count",
                 fmt::format("{} listed and {} crowd humans: at most {} simulated humans in all", s_.humans.size(), crowd,
                             kMaxHumans));
    }
    if (const auto v = root["replay"]) {
      Replay replay;
      if (detail::parse_replay(v, fields_, registry_, replay, replay_persons_)) s_.replay = std::move(replay);
    }
    if (const auto v = root["run"]) parse_run(v);
    if (const auto v = root["expect"]) parse_expect(v);
    check_world();
    if (diagnostics_.size() != before) return std::nullopt;
    return std::move(s_);
  }

 private:
  // ---- world ----------------------------------------------------------------------------------
  void parse_world(const YAML::Node& w) {
    if (!check_keys(w, {{"map"}, {"geometry"}}, "world", "the world block", ctx_)) return;
    if (w["map"] && w["geometry"]) {
      ctx_.error(w, "world", "the world block takes exactly one of `map:` and `geometry:`, not both");
      return;
    }
    if (!w["map"] && !w["geometry"]) {
      ctx_.error(w, "world", "the world block needs `map: <map_server yaml>` or `geometry: {bounds: ...}`");
      return;
    }
    if (const auto v = w["map"]) {
      world_ok_ = fields_.existing_file(v, "world.map", "the map file", s_.world.map);
      world_node_ = v;
      return;
    }
    world_node_ = w["geometry"];
    Geometry geometry;
    world_ok_ = detail::parse_geometry(w["geometry"], fields_, geometry);
    s_.world.geometry = std::move(geometry);
  }

  template <class ParseItem>
  void for_each_item(const YAML::Node& list, const std::string& key, const char* what, ParseItem parse_item) {
    detail::for_each_item(fields_, list, key, what, parse_item);
  }

  // ---- robot ----------------------------------------------------------------------------------
  void parse_robot(const YAML::Node& r) {
    if (!check_keys(r, {{"profile"}, {"model"}, {"start", true}, {"goal", true}, {"goal_changes"}}, "robot",
                    "the robot block", ctx_)) {
      return;
    }
    const auto profile = r["profile"];
    const auto model = r["model"];
    if (profile && model) {
      ctx_.error(r, "robot", "the robot block takes exactly one of `profile:` and `model:`, not both");
    } else if (!profile && !model) {
      ctx_.error(r, "robot", "the robot block needs `profile: <name>` (configs/robots/) or `model: {...}`");
    } else if (profile) {
      if (fields_.text(profile, "robot.profile", s_.robot.profile)) {
        if (auto params = load_robot_profile(s_.robot.profile, profile, ctx_, diagnostics_)) {
          s_.robot.limits = robot_limits_from(*params);
        }
      }
    } else {
      const std::size_t before = diagnostics_.size();
      const Params params = validate_params(model, r, robot_model_schema(), "robot.model", "robot model", ctx_);
      if (diagnostics_.size() == before) s_.robot.limits = robot_limits_from(params);
    }
    const double radius = s_.robot.limits.footprint_radius;
    if (const auto v = r["start"]; v && fields_.pose(v, "robot.start", s_.robot.start)) {
      placements_.push_back({v, "robot.start", {s_.robot.start.x, s_.robot.start.y}, radius, "the robot", "start"});
    }
    if (const auto v = r["goal"]; v && fields_.pose(v, "robot.goal", s_.robot.goal)) {
      placements_.push_back({v, "robot.goal", {s_.robot.goal.x, s_.robot.goal.y}, radius, "the robot", "goal"});
    }
    for_each_item(
        r["goal_changes"], "robot.goal_changes", "a list of {at: s, goal: [x, y, yaw]}",
        [&](const YAML::Node& n, const std::string& k) {
          if (!check_keys(n, {{"at", true}, {"goal", true}}, k, "a goal change", ctx_)) return;
          GoalChange change;
          bool ok = n["at"] && fields_.real(n["at"], k + ".at", RealRange::non_negative(), change.at);
          ok = n["goal"] && fields_.pose(n["goal"], k + ".goal", change.goal) && ok;
          if (!ok) return;
          s_.robot.goal_changes.push_back(change);
          placements_.push_back({n["goal"], k + ".goal", {change.goal.x, change.goal.y}, radius, "the robot", "goal"});
        });
    std::stable_sort(s_.robot.goal_changes.begin(), s_.robot.goal_changes.end(),
                     [](const GoalChange& a, const GoalChange& b) { return a.at < b.at; });
  }

  // ---- run ------------------------------------------------------------------------------------
  void parse_run(const YAML::Node& r) {
    if (!check_keys(r, {{"pipeline"}, {"sim_dt"}, {"timeout"}, {"seed"}, {"perception"}}, "run", "the run block", ctx_))
      return;
    RunSettings& run = s_.run;
    if (const auto v = r["pipeline"]) fields_.existing_file(v, "run.pipeline", "the pipeline file", run.pipeline);
    const bool dt_ok = !r["sim_dt"] || fields_.real(r["sim_dt"], "run.sim_dt", {kMinSimDt, 10.0, false, false}, run.sim_dt);
    const bool timeout_ok =
        !r["timeout"] || fields_.real(r["timeout"], "run.timeout", {0.0, kMaxTimeout, true, false}, run.timeout);
    if (dt_ok && timeout_ok && run.sim_dt > run.timeout) {
      ctx_.error(r["sim_dt"] ? r["sim_dt"] : r, "run.sim_dt",
                 fmt::format("run.sim_dt ({} s) is longer than run.timeout ({} s)", run.sim_dt, run.timeout));
    } else if (std::int64_t steps = 0; dt_ok && timeout_ok && !ceil_to_count(run.timeout / run.sim_dt, kMaxSteps, steps)) {
      ctx_.error(r["timeout"] ? r["timeout"] : r, "run.timeout",
                 fmt::format("run.timeout / run.sim_dt is {:.3g} steps; a run may have at most {} (raise sim_dt or "
                             "shorten the timeout)",
                             run.timeout / run.sim_dt, kMaxSteps));
    }
    if (const auto v = r["seed"]) {
      std::int64_t seed = 0;
      if (fields_.integer(v, "run.seed", 0, std::numeric_limits<std::int64_t>::max(), seed))
        run.seed = static_cast<std::uint64_t>(seed);
    }
    const auto p = r["perception"];
    if (!p || !check_keys(
                  p, {{"field_of_view"}, {"range"}, {"occlusion"}, {"position_noise"}, {"velocity_noise"}, {"rate_hz"}},
                  "run.perception", "the perception block", ctx_)) {
      return;
    }
    Perception& out = run.perception;
    const RealRange fov{0.0, 2.0 * std::numbers::pi, true, false};
    if (p["field_of_view"]) fields_.real(p["field_of_view"], "run.perception.field_of_view", fov, out.field_of_view);
    if (p["range"]) fields_.real(p["range"], "run.perception.range", RealRange::positive(), out.range);
    if (p["occlusion"]) fields_.boolean(p["occlusion"], "run.perception.occlusion", out.occlusion);
    if (p["position_noise"])
      fields_.real(p["position_noise"], "run.perception.position_noise", RealRange::non_negative(), out.position_noise);
    if (p["velocity_noise"])
      fields_.real(p["velocity_noise"], "run.perception.velocity_noise", RealRange::non_negative(), out.velocity_noise);
    if (p["rate_hz"]) fields_.real(p["rate_hz"], "run.perception.rate_hz", RealRange::positive(), out.rate_hz);
  }

  // ---- expect ---------------------------------------------------------------------------------
  void parse_expect(const YAML::Node& e) {
    if (!check_keys(e,
                    {{"success"},
                     {"collisions"},
                     {"min_human_distance"},
                     {"max_time"},
                     {"modes_visited"},
                     {"modes_not_visited"},
                     {"human_reached_goal"}},
                    "expect", "the expect block", ctx_)) {
      return;
    }
    Expectations& x = s_.expect;
    bool flag = false;
    double value = 0.0;
    std::int64_t count = 0;
    if (e["success"] && fields_.boolean(e["success"], "expect.success", flag)) x.success = flag;
    if (e["collisions"] && fields_.integer(e["collisions"], "expect.collisions", 0, 1000000, count)) {
      x.collisions = static_cast<int>(count);
    }
    if (e["min_human_distance"] &&
        fields_.real(e["min_human_distance"], "expect.min_human_distance", RealRange::non_negative(), value)) {
      x.min_human_distance = value;
    }
    if (e["max_time"] && fields_.real(e["max_time"], "expect.max_time", RealRange::positive(), value))
      x.max_time = value;
    parse_modes(e["modes_visited"], "expect.modes_visited", x.modes_visited);
    parse_modes(e["modes_not_visited"], "expect.modes_not_visited", x.modes_not_visited);
    for (const std::string& m : x.modes_visited) {
      if (std::find(x.modes_not_visited.begin(), x.modes_not_visited.end(), m) != x.modes_not_visited.end()) {
        ctx_.error(e["modes_not_visited"], "expect.modes_not_visited",
                   fmt::format("mode '{}' is both expected and excluded (modes_visited and modes_not_visited)", m));
      }
    }
    for_each_item(e["human_reached_goal"], "expect.human_reached_goal", "a list of human ids",
                  [&](const YAML::Node& n, const std::string& k) {
                    if (fields_.integer(n, k, 1, 1000000000, count)) {
                      x.human_reached_goal.push_back(static_cast<int>(count));
                      reached_nodes_.push_back(n);
                    }
                  });
  }

  void parse_modes(const YAML::Node& list, const std::string& key, std::vector<std::string>& out) {
    for_each_item(list, key, "a list of mode names", [&](const YAML::Node& n, const std::string& k) {
      std::string name;
      if (!fields_.text(n, k, name)) return;
      PlanningMode mode = PlanningMode::kSingleBand;
      if (!planning_mode_from_string(name, mode)) {
        ctx_.error(n, k,
                   fmt::format("unknown planning mode '{}' (modes: SingleBand, DualBand, VelObs, Backoff)", name));
        return;
      }
      out.push_back(name);
    });
  }

  // `expect.human_reached_goal` names listed ids (as written, even for a human with other problems)
  // or generated ones (crowd, then replay, numbered after the largest listed id).
  void check_reached_goal_ids() {
    std::set<int> ids;
    std::set<int> without_target;  // listed humans with neither goal nor waypoints: nothing to reach
    if (const auto list = file_.root["humans"]; list && list.IsSequence()) {
      for (const auto& item : list) {
        int id = 0;
        if (!item.IsMap() || !item["id"] || !YAML::convert<int>::decode(item["id"], id)) continue;
        ids.insert(id);
        if (!item["goal"] && !item["waypoints"]) without_target.insert(id);
      }
    }
    const int max_id = ids.empty() ? 0 : std::max(0, *ids.rbegin());
    const int generated = (s_.crowd ? s_.crowd->count : 0) + static_cast<int>(replay_persons_);
    for (std::size_t i = 0; i < s_.expect.human_reached_goal.size(); ++i) {
      const int id = s_.expect.human_reached_goal[i];
      if (without_target.count(id) != 0) {
        ctx_.error(reached_nodes_[i], "expect.human_reached_goal",
                   fmt::format("human {} has neither `goal:` nor `waypoints:`, so it has no goal to reach", id));
        continue;
      }
      if (ids.count(id) != 0 || (id > max_id && id <= max_id + generated)) continue;
      const std::string generated_ids =
          generated > 0 ? fmt::format("; crowd / replay ids: {}..{}", max_id + 1, max_id + generated) : "";
      ctx_.error(reached_nodes_[i], "expect.human_reached_goal",
                 fmt::format("no human has id {} (listed: {}{})", id,
                             ids.empty() ? "none" : fmt::format("{}", fmt::join(ids, ", ")), generated_ids));
    }
  }

  // ---- checks on the built world --------------------------------------------------------------
  void check_world() {
    check_reached_goal_ids();
    for (std::size_t j = 0; j < s_.humans.size(); ++j) {
      const Human& h = s_.humans[j];
      const YAML::Node item = file_.root["humans"][human_items_[j]];
      const std::string key = item_key("humans", human_items_[j]);
      const std::string who = fmt::format("human {}", h.agent.id);
      placements_.push_back(
          {item["start"], key + ".start", {h.agent.start.x, h.agent.start.y}, h.agent.radius, who, "start"});
      if (h.agent.goal)
        placements_.push_back(
            {item["goal"], key + ".goal", {h.agent.goal->x, h.agent.goal->y}, h.agent.radius, who, "goal"});
      for (std::size_t k = 0; k < h.agent.waypoints.size(); ++k) {
        placements_.push_back({item["waypoints"][k], item_key(key + ".waypoints", k), h.agent.waypoints[k],
                               h.agent.radius, who, "waypoint"});
      }
    }
    if (!world_ok_) return;
    Costmap map;
    if (const Status st = world_costmap(s_.world, map); !st) {
      ctx_.error(world_node_, s_.world.geometry ? "world.geometry" : "world.map", st.message());
      return;
    }
    // The floor: the geometry's bounds, or the map file's extent.
    const GridGeometry& g = map.geometry();
    Point2D lo{g.origin_x, g.origin_y};
    Point2D hi{g.origin_x + g.size_x * g.resolution, g.origin_y + g.size_y * g.resolution};
    if (s_.world.geometry) {
      lo = s_.world.geometry->min;
      hi = s_.world.geometry->max;
    }
    const auto outside = [&](const Point2D& p) { return p.x < lo.x || p.x > hi.x || p.y < lo.y || p.y > hi.y; };
    const std::string extent = fmt::format("[[{}, {}], [{}, {}]]", lo.x, lo.y, hi.x, hi.y);
    for (const Placement& p : placements_) {
      if (outside(p.where)) {
        ctx_.error(p.node, p.key,
                   fmt::format("{}'s {} ({}, {}) is outside the map, which spans {}", p.who, p.what, p.where.x,
                               p.where.y, extent));
      } else if (disc_hits_lethal(map, p.where.x, p.where.y, p.radius)) {
        ctx_.error(p.node, p.key,
                   fmt::format("{}'s {} ({}, {}) is inside an obstacle: a lethal cell lies within its radius {} m",
                               p.who, p.what, p.where.x, p.where.y, p.radius));
      }
    }
    if (!s_.crowd) return;
    const YAML::Node crowd = file_.root["crowd"];
    for (const auto& [key, a, b] : {std::tuple{"region", s_.crowd->region_min, s_.crowd->region_max},
                                    std::tuple{"goal_region", s_.crowd->goal_region_min, s_.crowd->goal_region_max}}) {
      if (outside(a) || outside(b)) {
        const YAML::Node at = crowd[key] ? crowd[key] : crowd["region"];
        ctx_.error(at, fmt::format("crowd.{}", key),
                   fmt::format("crowd.{} extends outside the map, which spans {}", key, extent));
        return;
      }
    }
    // Placement can fail in a region that is too small or blocked: find out now, with the file's seed.
    std::vector<Human> expanded;
    if (const Status st = detail::expand_humans_on(s_, map, s_.run.seed, expanded); !st) {
      ctx_.error(crowd["region"], "crowd.region", st.message());
    }
  }

  const YamlFile& file_;
  const PluginRegistry& registry_;
  Diagnostics& diagnostics_;
  ValidationContext ctx_;
  Fields fields_;
  Scenario s_;
  bool world_ok_ = false;
  YAML::Node world_node_;
  std::vector<Placement> placements_;
  std::vector<std::size_t> human_items_;
  std::vector<YAML::Node> reached_nodes_;
  std::size_t replay_persons_ = 0;
};

}  // namespace

std::optional<Scenario> validate_scenario(const YamlFile& file, const PluginRegistry& registry,
                                          Diagnostics& diagnostics) {
  return ScenarioValidator(file, registry, diagnostics).run();
}

std::optional<Scenario> load_scenario(const std::filesystem::path& path, const std::vector<Override>& overrides,
                                      const PluginRegistry& registry, Diagnostics& diagnostics) {
  auto file = load_yaml_with_overrides(path, overrides, diagnostics);
  if (!file) return std::nullopt;
  return validate_scenario(*file, registry, diagnostics);
}

bool is_scenario_file(const YAML::Node& root) { return root.IsMap() && root["hanav_scenario"]; }

}  // namespace hanav::framework::scenario
