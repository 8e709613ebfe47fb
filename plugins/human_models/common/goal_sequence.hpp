// The targets of a goal-driven simulated human: its waypoints in order, then its goal.
//
// What it is for: `social_force` and `conflict_aware` walk `HumanAgent::waypoints` and then
// `HumanAgent::goal` (the last waypoint is the final target when there is no goal). `reset` copies
// them (cold, allocates); `advance` is hot and only moves an index.
#pragma once

#include <cstddef>
#include <vector>

#include "hanav/human_model.hpp"
#include "hanav/types.hpp"

namespace hanav::plugins::human_models {

class GoalSequence {
 public:
  void reset(const HumanAgent& agent) {
    targets_.clear();
    targets_.reserve(agent.waypoints.size() + 1);
    for (const Point2D& w : agent.waypoints) targets_.push_back(w);
    if (agent.goal) targets_.push_back({agent.goal->x, agent.goal->y});
    current_ = 0;
  }
  // No target at all: the human has nowhere to go.
  [[nodiscard]] bool empty() const { return targets_.empty(); }
  [[nodiscard]] bool done() const { return current_ >= targets_.size(); }
  [[nodiscard]] bool at_final() const { return current_ + 1 == targets_.size(); }
  // The target being walked to (the final one once done).
  [[nodiscard]] const Point2D& current() const {
    return targets_[current_ < targets_.size() ? current_ : targets_.size() - 1];
  }
  [[nodiscard]] const Point2D& final_target() const { return targets_.back(); }

  // Skips intermediate targets within `waypoint_tolerance` and marks the final one reached within
  // `goal_tolerance`. True when the current target changed (or the sequence became done).
  bool advance(const Point2D& position, double waypoint_tolerance, double goal_tolerance) {
    bool changed = false;
    while (!done()) {
      const double tolerance = at_final() ? goal_tolerance : waypoint_tolerance;
      if (distance(position, targets_[current_]) > tolerance) break;
      ++current_;
      changed = true;
    }
    return changed;
  }

 private:
  std::vector<Point2D> targets_;
  std::size_t current_ = 0;
};

}  // namespace hanav::plugins::human_models
