// The humans of one repetition: the listed ones, the crowd drawn from the seed, the replayed people.
//
// Crowd placement (spec/scenario.md `crowd:`): each start is drawn uniformly in `region` until it
// lands on a free cell whose disc touches no lethal cell and keeps a gap of at least two of its own
// radii to every disc placed before it (listed humans, earlier crowd humans) and to the robot's start
// footprint; each goal is drawn the same way in `goal_region` (free, at least 1 m from the start);
// the desired speed is N(mean, std) clamped to [0.3, 2.0] m/s. One sdk::Random seeded with `seed`
// draws everything in that order, so the same seed gives the same crowd on every standard library.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "framework/scenario/scenario_detail.hpp"
#include "hanav/sdk/random.hpp"

namespace hanav::framework::scenario {
namespace {

constexpr int kMaxAttempts = 10000;
constexpr double kCrowdRadius = 0.3;  // m, the spec's default human radius
constexpr double kMinSpeed = 0.3;     // m/s
constexpr double kMaxSpeed = 2.0;
constexpr double kMinGoalDistance = 1.0;  // m between a crowd human's start and its goal

bool free_spot(const Costmap& map, const Point2D& p, double radius) {
  return map.cost_at(p.x, p.y) < cost::kInscribed && !disc_hits_lethal(map, p.x, p.y, radius);
}

// Gap (surface to surface) between the new disc and every present one is at least two radii.
bool spaced(const Point2D& p, double radius, const std::vector<Human>& placed, const Pose2D& robot,
            double robot_radius) {
  const double gap = 2.0 * radius;
  if (planar_norm(p.x - robot.x, p.y - robot.y) < radius + robot_radius + gap) return false;
  return std::none_of(placed.begin(), placed.end(), [&](const Human& h) {
    return planar_norm(p.x - h.agent.start.x, p.y - h.agent.start.y) < radius + h.agent.radius + gap;
  });
}

std::string describe_region(const Point2D& lo, const Point2D& hi) {
  return fmt::format("[[{}, {}], [{}, {}]]", lo.x, lo.y, hi.x, hi.y);
}

Status place_crowd(const Scenario& s, const Costmap& map, std::uint64_t seed, int first_id, std::vector<Human>& out) {
  const Crowd& c = *s.crowd;
  sdk::Random rng(seed);
  for (int k = 0; k < c.count; ++k) {
    Human h;
    h.model = c.model;
    h.params = c.params;
    h.where = {s.file.string(), 0, 0};
    HumanAgent& a = h.agent;
    a.id = first_id + k;
    a.radius = kCrowdRadius;
    bool placed = false;
    Point2D start;
    for (int attempt = 0; attempt < kMaxAttempts && !placed; ++attempt) {
      start = {rng.uniform(c.region_min.x, c.region_max.x), rng.uniform(c.region_min.y, c.region_max.y)};
      placed = free_spot(map, start, a.radius) &&
               spaced(start, a.radius, out, s.robot.start, s.robot.limits.footprint_radius);
    }
    if (!placed) {
      return Status::invalid(
          fmt::format("crowd: could not place human {} of {} in region {} after {} tries (a free spot "
                      "with a gap of 2 radii to the others and the robot): the region is too small, "
                      "too crowded or blocked",
                      k + 1, c.count, describe_region(c.region_min, c.region_max), kMaxAttempts));
    }
    bool have_goal = false;
    Point2D goal;
    for (int attempt = 0; attempt < kMaxAttempts && !have_goal; ++attempt) {
      goal = {rng.uniform(c.goal_region_min.x, c.goal_region_max.x),
              rng.uniform(c.goal_region_min.y, c.goal_region_max.y)};
      have_goal = free_spot(map, goal, a.radius) && distance(goal, start) >= kMinGoalDistance;
    }
    if (!have_goal) {
      return Status::invalid(
          fmt::format("crowd: no free goal at least {} m from human {}'s start in goal_region {} after "
                      "{} tries",
                      kMinGoalDistance, a.id, describe_region(c.goal_region_min, c.goal_region_max), kMaxAttempts));
    }
    const double heading = std::atan2(goal.y - start.y, goal.x - start.x);
    a.start = {start.x, start.y, heading};
    a.goal = Pose2D{goal.x, goal.y, heading};
    a.speed = std::clamp(rng.normal(c.speed.mean, c.speed.std), kMinSpeed, kMaxSpeed);
    out.push_back(std::move(h));
  }
  return Status::ok();
}

}  // namespace

namespace detail {

Status expand_humans_on(const Scenario& s, const Costmap& map, std::uint64_t seed, std::vector<Human>& out) {
  out = s.humans;
  int max_id = 0;
  for (const Human& h : s.humans) max_id = std::max(max_id, h.agent.id);
  const int crowd_count = s.crowd ? s.crowd->count : 0;
  if (crowd_count > 0) {
    if (Status st = place_crowd(s, map, seed, max_id + 1, out); !st) return st;
  }
  if (s.replay) return append_replay_humans(*s.replay, max_id + crowd_count + 1, out);
  return Status::ok();
}

}  // namespace detail

Status expand_humans(const Scenario& scenario, std::uint64_t seed, std::vector<Human>& out) {
  Costmap map;
  if (scenario.crowd && scenario.crowd->count > 0) {
    if (Status s = world_costmap(scenario.world, map); !s) return s;
  }
  return detail::expand_humans_on(scenario, map, seed, out);
}

}  // namespace hanav::framework::scenario
