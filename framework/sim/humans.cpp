#include "framework/sim/humans.hpp"

#include <fmt/format.h>

#include "framework/plugin_host/guard.hpp"

namespace hanav::framework::sim {

Status Humans::create(const PluginRegistry& registry, const scenario::Scenario& scenario, std::vector<scenario::Human> humans,
                      std::uint64_t seed, const RobotLimits& robot) {
  agents_.clear();
  crowd_ = scenario.crowd;
  seed_ = seed;
  const std::size_t crowd_begin = scenario.humans.size();
  const std::size_t crowd_end = crowd_begin + (scenario.crowd ? static_cast<std::size_t>(scenario.crowd->count) : 0);
  agents_.reserve(humans.size());
  for (std::size_t i = 0; i < humans.size(); ++i) {
    Agent a;
    a.spec = std::move(humans[i]);
    const int id = a.spec.agent.id;
    a.crowd = i >= crowd_begin && i < crowd_end;
    if (Status s = registry.create<HumanModel>(a.spec.model, a.model); !s) {
      return Status(s.code(), fmt::format("human {}: {}", id, s.message()));
    }
    a.host = std::make_unique<PluginHostImpl>(fmt::format("humans.{}", id), robot);
    Status s = guarded(a.spec.model, [&] { return a.model->configure(a.spec.params, *a.host); });
    if (s) s = guarded(a.spec.model, [&] { return a.model->reset(a.spec.agent, sdk::Random::derive(seed, static_cast<std::uint64_t>(id))); });
    if (!s) return Status(s.code(), fmt::format("human {} (model {}): {}", id, a.spec.model, s.message()));
    a.rng.seed(sdk::Random::derive(seed ^ 0x5eedULL, static_cast<std::uint64_t>(id)));
    a.track.id = id;
    a.track.pose = a.spec.agent.start;
    a.track.radius = a.spec.agent.radius;
    agents_.push_back(std::move(a));
  }
  present_.reserve(agents_.size());
  previous_.reserve(agents_.size());
  return Status::ok();
}

void Humans::update_presence(double time) {
  present_.clear();
  for (Agent& a : agents_) {
    const bool leaving = a.spec.end_time && time > *a.spec.end_time + 1e-9;
    a.present = time + 1e-9 >= a.spec.agent.start_time && !leaving;
    if (a.present) {
      a.appeared = true;
      a.track.stamp = time;
      present_.push_back(a.track);
    }
  }
}

bool Humans::step(double time, double dt, const Costmap& map, GlobalPlanner* planner, const RobotState& robot,
                  double robot_radius, std::span<const HumanPrediction> planner_predictions, std::string& fault) {
  previous_ = present_;
  HumanWorldView view;
  view.time = time;
  view.map = &map;
  view.humans = previous_;
  view.robot = robot;
  view.robot_radius = robot_radius;
  view.planner = planner;
  view.planner_predictions = planner_predictions;
  for (Agent& a : agents_) {
    if (!a.present) continue;
    bool stepped = false;
    const Status s = guarded(a.spec.model, [&] {
      stepped = a.model->step(view, dt, a.track);
      return Status::ok();
    });
    if (!s) {  // the run ends cleanly, saying which model threw
      fault = fmt::format("human {} at t = {:.2f} s: {}", a.spec.agent.id, time, s.message());
      return false;
    }
    if (!stepped) {
      fault = fmt::format("human {} (model {}): the model failed to step at t = {:.2f} s", a.track.id, a.spec.model, time);
      return false;
    }
    a.track.id = a.spec.agent.id;  // models may not renumber
    a.track.radius = a.spec.agent.radius;
    if (!std::isfinite(a.track.pose.x) || !std::isfinite(a.track.pose.y)) {
      fault = fmt::format("human {} (model {}): non-finite pose at t = {:.2f} s", a.track.id, a.spec.model, time);
      return false;
    }
    if (a.model->finished() && std::isnan(a.reached)) a.reached = time + dt;
    if (a.crowd && crowd_ && crowd_->respawn && a.model->finished()) respawn(a, map);
  }
  return true;
}

void Humans::respawn(Agent& a, const Costmap& map) {
  // A new goal drawn in the goal region on a free cell (a few tries; keeps the old goal otherwise).
  const scenario::Crowd& c = *crowd_;
  for (int attempt = 0; attempt < 20; ++attempt) {
    const Point2D g{a.rng.uniform(c.goal_region_min.x, c.goal_region_max.x), a.rng.uniform(c.goal_region_min.y, c.goal_region_max.y)};
    if (map.cost_at(g.x, g.y) == cost::kLethal) continue;
    if (planar_norm(g.x - a.track.pose.x, g.y - a.track.pose.y) < 2.0) continue;
    HumanAgent agent = a.spec.agent;
    agent.start = a.track.pose;
    agent.goal = Pose2D{g.x, g.y, std::atan2(g.y - a.track.pose.y, g.x - a.track.pose.x)};
    agent.waypoints.clear();
    agent.start_time = 0.0;
    a.next_waypoint = 0;
    const HumanTrack keep = a.track;
    if (guarded(a.spec.model, [&] { return a.model->reset(agent, sdk::Random::derive(seed_, (static_cast<std::uint64_t>(a.track.id) << 20) + static_cast<std::uint64_t>(++a.respawns))); })) {
      a.spec.agent = agent;
      a.track = keep;
    }
    return;
  }
}

bool Humans::all_goals_done() const {
  for (const Agent& a : agents_)
    if ((a.spec.agent.goal || !a.spec.agent.waypoints.empty()) && !a.crowd && std::isnan(a.reached)) return false;
  return true;
}

void Humans::intents(std::vector<HumanIntent>& out) {
  out.clear();
  for (Agent& a : agents_) {
    if (!a.present || a.spec.model == "replay") continue;
    const HumanAgent& g = a.spec.agent;
    if (!g.goal && g.waypoints.empty()) continue;
    while (a.next_waypoint < g.waypoints.size() &&
           distance(Point2D{a.track.pose.x, a.track.pose.y}, g.waypoints[a.next_waypoint]) < 0.5)
      ++a.next_waypoint;
    HumanIntent intent;
    intent.human_id = g.id;
    intent.waypoints.assign(g.waypoints.begin() + static_cast<std::ptrdiff_t>(std::min(a.next_waypoint, g.waypoints.size())),
                            g.waypoints.end());
    intent.goal = g.goal;
    intent.speed = g.speed;
    out.push_back(std::move(intent));
  }
}

void Humans::candidate_goals(std::vector<Point2D>& out) const {
  out.clear();
  const auto add = [&](Point2D p) {
    for (const Point2D& q : out)
      if (distance(p, q) < 0.5) return;
    out.push_back(p);
  };
  for (const Agent& a : agents_) {
    const HumanAgent& g = a.spec.agent;
    if (g.goal) add({g.goal->x, g.goal->y});
    else if (!g.waypoints.empty()) add(g.waypoints.back());
  }
}

void Humans::outcomes(std::vector<HumanOutcome>& out) const {
  out.clear();
  for (const Agent& a : agents_) {
    out.push_back({a.spec.agent.id, a.spec.agent.goal.has_value() || !a.spec.agent.waypoints.empty(), a.spec.agent.start_time,
                   a.reached});
  }
}

}  // namespace hanav::framework::sim
