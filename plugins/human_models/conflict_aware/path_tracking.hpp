// Path following and the "is someone on my path?" test of the `conflict_aware` human model.
//
// What it is for: the human walks a planned path (first pose = where it stood when it planned).
// `PathTracking` keeps its progress along the path (the nearest point, searched forward from the
// last one so a path that doubles back is not short-cut), gives the carrot point `carrot_distance`
// ahead along the path, and answers the conflict manager's question: does a disc of radius r
// centred at c come within a corridor of half-width w around the path within the next `look_ahead`
// metres, ahead of the human? InHuS (performance.md §4.3) checks its path against the other agents
// the same way, at 10 Hz; we check every step.
// Hot-path safe: `path()` is filled by the planner (which may allocate); the rest does not.
#pragma once

#include <cstddef>

#include "hanav/types.hpp"
#include "human_models/common/social_force.hpp"

namespace hanav::plugins::human_models {

class PathTracking {
 public:
  // The path to fill (planner output), then `restart()`.
  Path& path() { return path_; }
  [[nodiscard]] const Path& path() const { return path_; }
  void reserve(std::size_t poses) { path_.reserve(poses); }
  // A straight path from `from` to `to` (no allocation once two poses are reserved).
  void straight(Vector2 from, Vector2 to);
  // Progress back to the path's start (call after the path changed).
  void restart() {
    segment_ = 0;
    along_ = 0.0;
  }
  [[nodiscard]] bool empty() const { return path_.size() < 2; }

  // Moves the progress to the point of the path nearest `position`, looking at most `search_m`
  // metres ahead of the current progress (never backwards).
  void update(Vector2 position, double search_m);
  // The point `distance` metres ahead of the progress along the path (its end when shorter).
  [[nodiscard]] Vector2 carrot(double distance) const;
  // The progress point and the path's unit direction there (towards the point 0.25 m ahead).
  [[nodiscard]] Vector2 progress_point() const;
  [[nodiscard]] Vector2 direction() const;
  // Path length from the progress point to the end.
  [[nodiscard]] double remaining() const;

  // Whether a disc centred at `centre` blocks the next `look_ahead` metres of the path: the centre
  // comes within `half_width` (the two radii plus a margin) of the path there. Returns the arc length
  // from the progress point to the point of the first such segment nearest the centre, or a
  // negative number when nothing blocks or the centre is not ahead of the progress point
  // (dot(centre − progress point, direction) <= 0: beside or behind the human).
  [[nodiscard]] double first_contact(Vector2 centre, double half_width, double look_ahead) const;

 private:
  [[nodiscard]] Vector2 point(std::size_t i) const { return {path_[i].x, path_[i].y}; }
  Path path_;
  std::size_t segment_ = 0;  // progress: on segment [segment_, segment_ + 1] ...
  double along_ = 0.0;       // ... at this many metres from its start
};

// True when `to` is visible from `from`: no map cell with cost >= wall_cost on the straight line
// between them (cells sampled every half resolution); a null map hides nothing.
bool line_of_sight(const Costmap* map, Vector2 from, Vector2 to, int wall_cost);

// True when `target` lies within `range` of `position` and within ±field_of_view/2 of `heading`.
bool in_field_of_view(Vector2 position, double heading, Vector2 target, double field_of_view, double range);

}  // namespace hanav::plugins::human_models
