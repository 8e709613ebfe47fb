// The `humans:` and `crowd:` blocks of a scenario file: every key, its type and range, unique
// positive ids, a human_model plugin that exists, the fields each model needs, and `params:`
// validated against the model's own schema.
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "framework/scenario/scenario_detail.hpp"

namespace hanav::framework::scenario::detail {
namespace {

// Models that walk to `goal:` (spec/scenario.md); `scripted` takes waypoints or a goal.
bool goal_driven(const std::string& model) {
  return model == "social_force" || model == "conflict_aware" || model == "ideal";
}

// The model's registration, or nullptr after reporting an unknown name.
const RegisteredPlugin* find_model(const YAML::Node& node, const std::string& key, const Fields& fields,
                                   const PluginRegistry& registry, std::string& name) {
  if (!fields.text(node, key, name)) return nullptr;
  const RegisteredPlugin* plugin = registry.find(PluginKind::kHumanModel, name);
  if (plugin == nullptr) {
    fields.error(node, key,
                 fmt::format("unknown human model '{}' ({}; see `hanav plugins`)", name, known_human_models(registry)));
  }
  return plugin;
}

void parse_pauses(const YAML::Node& list, const std::string& key, const Fields& fields, std::vector<HumanPause>& out) {
  if (!fields.sequence(list, key, "a list of {at: s, duration: s}")) return;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node p = list[i];
    const std::string pk = item_key(key, i);
    if (!check_keys(p, {{"at", true}, {"duration", true}}, pk, "a pause", fields.context())) continue;
    HumanPause pause;
    bool ok = !!p["at"] && !!p["duration"];
    if (p["at"]) ok = fields.real(p["at"], pk + ".at", RealRange::non_negative(), pause.at) && ok;
    if (p["duration"]) ok = fields.real(p["duration"], pk + ".duration", RealRange::positive(), pause.duration) && ok;
    if (ok) out.push_back(pause);
  }
  std::sort(out.begin(), out.end(), [](const HumanPause& a, const HumanPause& b) { return a.at < b.at; });
}

bool parse_human(const YAML::Node& h, const std::string& key, const Fields& fields, const PluginRegistry& registry,
                 std::map<std::int64_t, std::string>& ids, Human& out) {
  if (!check_keys(h,
                  {{"id", true},
                   {"start", true},
                   {"radius"},
                   {"model", true},
                   {"goal"},
                   {"waypoints"},
                   {"speed"},
                   {"start_time"},
                   {"pauses"},
                   {"params"}},
                  key, fmt::format("the human at {}", key), fields.context())) {
    return false;
  }
  const ValidationContext& ctx = fields.context();
  out.where = location_of(*ctx.file, h);
  HumanAgent& a = out.agent;
  bool ok = !!h["id"] && !!h["start"] && !!h["model"];
  if (const auto v = h["id"]) {
    std::int64_t id = 0;
    if (fields.integer(v, key + ".id", 1, 1000000000, id)) {
      if (const auto [it, inserted] = ids.emplace(id, key); !inserted) {
        fields.error(v, key + ".id",
                     fmt::format("duplicate human id {} (already used by {}); ids must be unique", id, it->second));
        ok = false;
      }
      a.id = static_cast<int>(id);
    } else {
      ok = false;
    }
  }
  if (const auto v = h["start"]) ok = fields.pose(v, key + ".start", a.start) && ok;
  if (const auto v = h["radius"]) ok = fields.real(v, key + ".radius", RealRange::positive(), a.radius) && ok;
  if (const auto v = h["goal"]) {
    Pose2D goal;
    if (fields.pose(v, key + ".goal", goal)) {
      a.goal = goal;
    } else {
      ok = false;
    }
  }
  if (const auto v = h["waypoints"]) ok = fields.points(v, key + ".waypoints", a.waypoints) && ok;
  if (const auto v = h["speed"]) ok = fields.real(v, key + ".speed", RealRange::positive(), a.speed) && ok;
  if (const auto v = h["start_time"])
    ok = fields.real(v, key + ".start_time", RealRange::non_negative(), a.start_time) && ok;
  if (const auto v = h["pauses"]) parse_pauses(v, key + ".pauses", fields, a.pauses);

  const RegisteredPlugin* model = nullptr;
  if (const auto v = h["model"]) model = find_model(v, key + ".model", fields, registry, out.model);
  if (model == nullptr) return false;
  const std::size_t before = ctx.diagnostics->size();
  out.params = validate_params(h["params"], h, model->descriptor.schema, key + ".params",
                               fmt::format("human_model '{}'", out.model), ctx);
  ok = ok && ctx.diagnostics->size() == before;
  const auto waypoints = h["waypoints"];
  const bool no_waypoints = !waypoints || waypoints.IsNull() || (waypoints.IsSequence() && waypoints.size() == 0);
  if (out.model == "scripted" && no_waypoints && !h["goal"]) {
    fields.error(h, key + ".waypoints",
                 fmt::format("{}: model 'scripted' needs `waypoints: [[x, y], ...]` or `goal: [x, y, yaw]`", key));
    ok = false;
  }
  if (goal_driven(out.model) && !h["goal"]) {
    fields.error(h, key + ".goal",
                 fmt::format("{}: model '{}' walks to a goal and needs `goal: [x, y, yaw]`", key, out.model));
    ok = false;
  }
  return ok;
}

}  // namespace

std::string known_human_models(const PluginRegistry& registry) {
  std::vector<std::string> names;
  for (const auto* p : registry.list())
    if (p->descriptor.kind == PluginKind::kHumanModel) names.push_back(p->descriptor.name);
  return names.empty() ? std::string("no human_model plugin is registered")
                       : fmt::format("known: {}", fmt::join(names, ", "));
}

void parse_humans(const YAML::Node& list, const Fields& fields, const PluginRegistry& registry, std::vector<Human>& out,
                  std::vector<std::size_t>& items) {
  if (!fields.sequence(list, "humans", "a list of humans")) return;
  std::map<std::int64_t, std::string> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    Human human;
    if (parse_human(list[i], item_key("humans", i), fields, registry, ids, human)) {
      out.push_back(std::move(human));
      items.push_back(i);
    }
  }
}

bool parse_crowd(const YAML::Node& c, const Fields& fields, const PluginRegistry& registry, Crowd& out) {
  if (!check_keys(
          c, {{"count", true}, {"model", true}, {"region", true}, {"goal_region"}, {"speed"}, {"respawn"}, {"params"}},
          "crowd", "the crowd block", fields.context())) {
    return false;
  }
  const ValidationContext& ctx = fields.context();
  const std::size_t before = ctx.diagnostics->size();
  if (const auto v = c["count"]) {
    std::int64_t count = 0;
    if (fields.integer(v, "crowd.count", 0, kMaxHumans, count)) out.count = static_cast<int>(count);
  }
  if (const auto v = c["region"]) {
    if (fields.corners(v, "crowd.region", out.region_min, out.region_max)) {
      out.goal_region_min = out.region_min;
      out.goal_region_max = out.region_max;
    }
  }
  if (const auto v = c["goal_region"]) fields.corners(v, "crowd.goal_region", out.goal_region_min, out.goal_region_max);
  if (const auto v = c["speed"]) {
    if (check_keys(v, {{"mean"}, {"std"}}, "crowd.speed", "the crowd speed distribution", ctx)) {
      if (v["mean"]) fields.real(v["mean"], "crowd.speed.mean", RealRange::positive(), out.speed.mean);
      if (v["std"]) fields.real(v["std"], "crowd.speed.std", RealRange::non_negative(), out.speed.std);
    }
  }
  if (const auto v = c["respawn"]) fields.boolean(v, "crowd.respawn", out.respawn);
  if (const auto v = c["model"]) {
    if (const RegisteredPlugin* model = find_model(v, "crowd.model", fields, registry, out.model)) {
      if (out.model == "replay") {
        fields.error(v, "crowd.model",
                     "a crowd cannot use the replay model: replayed people come from the `replay:` block");
      } else {
        out.params = validate_params(c["params"], c, model->descriptor.schema, "crowd.params",
                                     fmt::format("human_model '{}'", out.model), ctx);
      }
    }
  }
  return ctx.diagnostics->size() == before;
}

}  // namespace hanav::framework::scenario::detail
