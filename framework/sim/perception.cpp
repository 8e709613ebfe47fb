#include "framework/sim/perception.hpp"

#include <cmath>

namespace hanav::framework::sim {

bool line_of_sight(const Costmap& map, Point2D a, Point2D b) {
  // Grid traversal of Amanatides & Woo, "A Fast Voxel Traversal Algorithm for Ray Tracing" (1987).
  int x = 0, y = 0, x_end = 0, y_end = 0;
  map.world_to_map(a.x, a.y, x, y);
  map.world_to_map(b.x, b.y, x_end, y_end);
  const double res = map.resolution();
  const double ox = map.geometry().origin_x, oy = map.geometry().origin_y;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double t_dx = dx != 0.0 ? std::abs(res / dx) : inf;
  const double t_dy = dy != 0.0 ? std::abs(res / dy) : inf;
  const double next_x = ox + (x + (step_x > 0 ? 1 : 0)) * res;
  const double next_y = oy + (y + (step_y > 0 ? 1 : 0)) * res;
  double t_x = dx != 0.0 ? (next_x - a.x) / dx : inf;
  double t_y = dy != 0.0 ? (next_y - a.y) / dy : inf;
  const int max_steps = std::abs(x_end - x) + std::abs(y_end - y);
  for (int i = 0; i < max_steps; ++i) {
    if (t_x < t_y) {
      x += step_x;
      t_x += t_dx;
    } else {
      y += step_y;
      t_y += t_dy;
    }
    if (x == x_end && y == y_end) return true;
    if (map.in_bounds(x, y) && map.at(static_cast<unsigned>(x), static_cast<unsigned>(y)) == cost::kLethal) return false;
  }
  return true;
}

void Perception::observe(double time, const Pose2D& robot, const Costmap& map, std::span<const HumanTrack> truth,
                         std::vector<HumanTrack>& out) {
  next_time_ = time + 1.0 / settings_.rate_hz;
  out.clear();
  const bool full_circle = settings_.field_of_view >= 2.0 * std::numbers::pi - 1e-6;
  for (const HumanTrack& h : truth) {
    const double dx = h.pose.x - robot.x, dy = h.pose.y - robot.y;
    const double range = planar_norm(dx, dy);
    if (range > settings_.range) continue;
    if (!full_circle && range > 1e-9 &&
        std::abs(normalize_angle(std::atan2(dy, dx) - robot.theta)) > 0.5 * settings_.field_of_view) {
      continue;
    }
    if (settings_.occlusion && !line_of_sight(map, {robot.x, robot.y}, {h.pose.x, h.pose.y})) continue;
    HumanTrack seen = h;
    seen.stamp = time;
    if (settings_.position_noise > 0.0) {
      seen.pose.x += rng_.normal(0.0, settings_.position_noise);
      seen.pose.y += rng_.normal(0.0, settings_.position_noise);
    }
    if (settings_.velocity_noise > 0.0) {
      seen.velocity.vx += rng_.normal(0.0, settings_.velocity_noise);
      seen.velocity.vy += rng_.normal(0.0, settings_.velocity_noise);
    }
    // A tracker reports what it sees (pose, velocity), not CoHAN's states: the mode policy assesses
    // them (issue #10: a noisy speed made a standing human "moving" most of the time).
    seen.state = HumanState::kUnknown;
    out.push_back(seen);
  }
}

}  // namespace hanav::framework::sim
