#include "framework/optim/band.hpp"

#include <cmath>
#include <numbers>

namespace hanav::framework::optim {

Knot average(const Knot& a, const Knot& b) {
  Knot k;
  k.x = 0.5 * (a.x + b.x);
  k.y = 0.5 * (a.y + b.y);
  // g2o::average_angle: the mean direction of the two headings.
  k.theta = std::atan2(std::sin(a.theta) + std::sin(b.theta), std::cos(a.theta) + std::cos(b.theta));
  return k;
}

void init_band_from_path(const Path& path, const BandInitOptions& options, Band& band) {
  band.clear();
  const Pose2D& start = path.front();
  const Pose2D& goal = path.back();
  band.push_back({start.x, start.y, start.theta, options.dt_ref});
  // TEB initTrajectoryToGoal (mission_spec.md §1.3): with allow_init_with_backwards_motion, a goal
  // behind the start gives intermediate poses facing back along the path (the robot reverses).
  const bool backwards = options.backwards &&
                         (goal.x - start.x) * std::cos(start.theta) + (goal.y - start.y) * std::sin(start.theta) < 0.0;
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const Knot& last = band.back();
    if (planar_norm(path[i].x - last.x, path[i].y - last.y) < options.skip_distance) continue;
    double yaw = std::atan2(path[i + 1].y - path[i].y, path[i + 1].x - path[i].x);
    if (backwards) yaw = normalize_angle(yaw + std::numbers::pi);
    band.push_back({path[i].x, path[i].y, yaw, options.dt_ref});
  }
  // Too close to the goal to keep the last intermediate pose apart from it: drop it.
  if (band.size() > 1 && planar_norm(goal.x - band.back().x, goal.y - band.back().y) < 1e-9) band.pop_back();
  const Knot goal_knot{goal.x, goal.y, goal.theta, 0.0};
  while (static_cast<int>(band.size()) < options.min_samples - 1) {
    Knot mid = average(band.back(), goal_knot);
    mid.dt = options.dt_ref;
    band.push_back(mid);
  }
  band.push_back(goal_knot);
}

bool auto_resize(Band& band, const ResizeOptions& o) {
  bool changed_any = false;
  for (int pass = 0; pass < 100; ++pass) {
    bool changed = false;
    for (std::size_t i = 0; i + 1 < band.size(); ++i) {
      const int segments = static_cast<int>(band.size()) - 1;
      const double dt = band[i].dt;
      if (dt > o.dt_ref + o.dt_hysteresis && segments + 1 < o.max_samples) {
        Knot mid = average(band[i], band[i + 1]);
        band[i].dt = 0.5 * dt;
        mid.dt = 0.5 * dt;
        band.insert(band.begin() + static_cast<long>(i) + 1, mid);
        ++i;  // skip the new pose
        changed = true;
      } else if (dt < o.dt_ref - o.dt_hysteresis && segments + 1 > o.min_samples) {
        if (i + 2 < band.size()) {
          // Not the last segment: merge dt_i into dt_{i+1} and remove pose i+1.
          band[i].dt = dt + band[i + 1].dt;
          band.erase(band.begin() + static_cast<long>(i) + 1);
        } else if (i > 0) {
          // Last segment: merge into the previous one and remove pose i (the goal stays).
          band[i - 1].dt += dt;
          band.erase(band.begin() + static_cast<long>(i));
        } else {
          continue;
        }
        changed = true;
      }
    }
    changed_any = changed_any || changed;
    if (!changed) break;
  }
  band.back().dt = 0.0;
  return changed_any;
}

double band_duration(const Band& band) {
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < band.size(); ++i) t += band[i].dt;
  return t;
}

double band_length(const Band& band) {
  double l = 0.0;
  for (std::size_t i = 0; i + 1 < band.size(); ++i) l += planar_norm(band[i + 1].x - band[i].x, band[i + 1].y - band[i].y);
  return l;
}

}  // namespace hanav::framework::optim
