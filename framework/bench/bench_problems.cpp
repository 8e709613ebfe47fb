#include "framework/bench/bench_problems.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>

namespace hanav::framework::bench {

namespace {

// SplitMix64 (Steele, Lea & Flood, OOPSLA 2014): portable, unlike std:: distributions.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  double uniform(double lo, double hi) {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

void add_polyline(Path& path, std::initializer_list<Point2D> corners) {
  const Point2D* prev = nullptr;
  for (const Point2D& c : corners) {
    if (prev != nullptr) {
      const double len = std::hypot(c.x - prev->x, c.y - prev->y);
      const int steps = std::max(1, static_cast<int>(std::round(len / 0.1)));
      const double yaw = std::atan2(c.y - prev->y, c.x - prev->x);
      for (int i = path.empty() ? 0 : 1; i <= steps; ++i) {
        const double f = static_cast<double>(i) / steps;
        path.push_back({prev->x + f * (c.x - prev->x), prev->y + f * (c.y - prev->y), yaw});
      }
    }
    prev = &c;
  }
}

void fill_disc(Costmap& map, double cx, double cy, double r) {
  for (unsigned y = 0; y < map.size_y(); ++y)
    for (unsigned x = 0; x < map.size_x(); ++x) {
      const Point2D p = map.map_to_world(static_cast<int>(x), static_cast<int>(y));
      if (std::hypot(p.x - cx, p.y - cy) <= r) map.set(x, y, cost::kLethal);
    }
}

void fill_rect(Costmap& map, double x0, double y0, double x1, double y1) {
  for (unsigned y = 0; y < map.size_y(); ++y)
    for (unsigned x = 0; x < map.size_x(); ++x) {
      const Point2D p = map.map_to_world(static_cast<int>(x), static_cast<int>(y));
      if (p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1) map.set(x, y, cost::kLethal);
    }
}

BenchProblem make(const std::string& layout, int poses, int humans, bool banded = false) {
  BenchProblem p;
  p.layout = layout;
  p.target_poses = poses;
  p.humans = humans;
  p.human_bands = banded ? humans : 0;
  p.name = banded ? fmt::format("{}/{}/hb{}", layout, poses, humans) : fmt::format("{}/{}/{}", layout, poses, humans);
  // About 0.2 m per pose at the PR2's speed and dt_ref = 0.3 s.
  const double length = 0.2 * poses;
  if (layout == "straight") {
    add_polyline(p.path, {{0, 0}, {length, 0}});
  } else if (layout == "l_turn") {
    add_polyline(p.path, {{0, 0}, {length / 2, 0}, {length / 2, length / 2}});
  } else {
    add_polyline(p.path, {{0, 0}, {length, 0}});
  }
  double min_x = 1e9, min_y = 1e9, max_x = -1e9, max_y = -1e9;
  for (const Pose2D& q : p.path) {
    min_x = std::min(min_x, q.x), min_y = std::min(min_y, q.y);
    max_x = std::max(max_x, q.x), max_y = std::max(max_y, q.y);
  }
  const double margin = 3.0, res = 0.1;
  GridGeometry g;
  g.resolution = res;
  g.origin_x = min_x - margin;
  g.origin_y = min_y - margin;
  g.size_x = static_cast<unsigned>(std::ceil((max_x - min_x + 2 * margin) / res));
  g.size_y = static_cast<unsigned>(std::ceil((max_y - min_y + 2 * margin) / res));
  p.costmap.resize(g, cost::kFree);
  if (layout == "l_turn") {
    // The outer walls of the turn, 1.2 m from the path.
    fill_rect(p.costmap, min_x - 1.4, -1.4, length / 2 + 1.4, -1.2);
    fill_rect(p.costmap, length / 2 + 1.2, -1.4, length / 2 + 1.4, max_y);
    fill_rect(p.costmap, min_x - 1.4, 1.2, length / 2 - 1.2, 1.4);
    fill_rect(p.costmap, length / 2 - 1.4, 1.2, length / 2 - 1.2, max_y);
  } else if (layout == "corridor_pillars") {
    fill_rect(p.costmap, min_x - margin, -1.6, max_x + margin, -1.4);
    fill_rect(p.costmap, min_x - margin, 1.4, max_x + margin, 1.6);
    int k = 0;
    for (double x = 2.0; x < length - 1.0; x += 2.0, ++k) fill_disc(p.costmap, x, k % 2 == 0 ? 0.55 : -0.55, 0.25);
  }
  p.world.robot.pose = p.path.front();
  p.world.goal = p.path.back();
  Random random(0x68616e6176ULL + static_cast<std::uint64_t>(poses * 10 + humans));
  for (int h = 0; layout == "beside" && h < humans; ++h) {
    // Humans walking beside the robot's way in its direction, 1.0-2.0 m to the side: the social
    // terms are active and nobody has to choose a side (one clear minimum; tests/conformance).
    const double sides[] = {1.0, -1.2, 2.0, -2.2, 3.0};
    HumanTrack t;
    t.id = h + 1;
    t.pose = {0.5 + 0.4 * h, sides[h % 5], 0.0};
    t.velocity = {0.6, 0.0, 0.0};
    t.radius = 0.3;
    t.state = HumanState::kMoving;
    p.world.humans.push_back(t);
  }
  for (int h = 0; layout != "beside" && h < humans; ++h) {
    // Humans ahead on the path, walking back towards the robot, slightly off the path.
    const std::size_t at = p.path.size() * static_cast<std::size_t>(h + 1) / static_cast<std::size_t>(humans + 1);
    const Pose2D& on = p.path[std::min(at, p.path.size() - 1)];
    HumanTrack t;
    t.id = h + 1;
    const double side = random.uniform(-0.8, 0.8);
    t.pose = {on.x - std::sin(on.theta) * side, on.y + std::cos(on.theta) * side, normalize_angle(on.theta + M_PI)};
    const double speed = random.uniform(0.8, 1.3);
    t.velocity = {-std::cos(on.theta) * speed, -std::sin(on.theta) * speed, 0.0};
    t.radius = 0.3;
    t.state = HumanState::kMoving;
    p.world.humans.push_back(t);
  }
  if (banded) {
    for (const HumanTrack& t : p.world.humans) {
      HumanPrediction prediction;
      prediction.human_id = t.id;
      for (int k = 0; k <= 60; ++k) {
        const double time = 0.1 * k;
        prediction.path.push_back(
            {{t.pose.x + time * t.velocity.vx, t.pose.y + time * t.velocity.vy, t.pose.theta}, t.velocity, time});
      }
      p.predictions.push_back(std::move(prediction));
    }
  }
  return p;
}

}  // namespace

RobotLimits bench_robot() {
  RobotLimits r;
  r.max_vel_x = 0.7;
  r.max_vel_x_backwards = 0.4;
  r.max_vel_y = 0.0;
  r.max_vel_theta = 1.2;
  r.acc_lim_x = 0.3;
  r.acc_lim_theta = 0.4;
  r.footprint_radius = 0.34;
  return r;
}

std::vector<BenchProblem> make_bench_problems() {
  std::vector<BenchProblem> problems;
  for (const char* layout : {"straight", "l_turn", "corridor_pillars"})
    for (int poses : {50, 100})
      for (int humans : {0, 2, 5}) problems.push_back(make(layout, poses, humans));
  for (const char* layout : {"straight", "l_turn", "corridor_pillars"})
    for (int humans : {1, 2, 3, 5}) problems.push_back(make(layout, 50, humans, /*banded=*/true));
  for (int humans : {1, 3}) problems.push_back(make("beside", 30, humans, /*banded=*/true));
  return problems;
}

}  // namespace hanav::framework::bench
