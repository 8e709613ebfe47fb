// kind `global_planner`: a path from start to goal on a costmap.
//
// What it is for: the robot's global path (the band planner's initial guess and reference), and
// human paths for predictors that plan (e.g. `goal_bayes`).
// Lifecycle: configure -> plan* . `plan` is warm: it may grow internal buffers to the map's size on
// the first call or after the map grew, and must not throw or log. It returns kNoSolution when no
// path exists, kInvalidArgument when start or goal lie outside the map.
#pragma once

#include "hanav/costmap.hpp"
#include "hanav/plugin.hpp"

namespace hanav {

struct PlanStatistics {
  double cost = 0.0;         // planner-specific path cost
  double length_m = 0.0;     // Euclidean length of the returned path
  long expanded_cells = 0;   // search effort
};

class GlobalPlanner : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kGlobalPlanner;
  [[nodiscard]] PluginKind kind() const final { return kKind; }

  // Writes the path (first pose = start, last pose = goal, headings along the path, the goal's own
  // heading at the end) into `path`, replacing its contents.
  virtual Status plan(const Costmap& costmap, const Pose2D& start, const Pose2D& goal, Path& path,
                      PlanStatistics* statistics) = 0;
};

}  // namespace hanav
