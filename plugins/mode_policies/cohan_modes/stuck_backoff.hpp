// CoHAN's stuck detection and backoff recovery (mission_spec.md §3.3 A, §3.4; [CP] ros.cpp::
// computeVelocityCommands and backoff.cpp).
//
// Progress: the progress time is refreshed when the robot moved more than `progress_distance` since
// the previous cycle (or, with `since_last_progress`, since the pose of the last refresh); while
// there is no navigation goal the robot is not trying to move and the time is refreshed too.
// Detection, once per cycle while not backing off: if now − progress time ≥ `stuck_time` and the
// nearest visible candidate is still and within `vicinity_distance`, the change counter goes up
// (→ VelObs); when it exceeds `velobs_cycles` (20 more such cycles) and Backoff is allowed, that
// human is the stuck human and the backoff begins. The counter is not reset when the condition
// fails (CoHAN): once it fired, bands stay VelObs until `reset`.
// Backoff pose: left (−back, +lateral), right (−back, −lateral) in the robot frame with the robot's
// heading — hanav, after [C2]: also farther back, every `search_step` up to `search_back` — the
// first whose cell costs ≤ `max_cost` (CoHAN: FREE, 0) and, with `check_footprint`, whose disc of
// the footprint radius holds no lethal cell (nor one off the map); kept once found. Else behind
// (−behind, 0): a step back, after which the sides are searched again (CoHAN retries its recovery
// every cycle while it only found B), and the next step when it is reached.
// Exit (`exit_reason`): a new navigation goal; `timeout` since the backoff began (hanav: from the
// start of the backoff, also while no pose was found; CoHAN from publishing the backoff goal); the
// stuck human no longer among the nearest candidates (the policy's test).
#pragma once

#include <optional>

#include "hanav/costmap.hpp"
#include "hanav/types.hpp"

namespace hanav::plugins::cohan_modes {

struct StuckOptions {
  double progress_distance = 0.06;   // m
  bool since_last_progress = false;  // measure from the last refresh instead of the previous cycle
  double stuck_time = 2.0;           // s
  double vicinity_distance = 2.5;    // m
  int velobs_cycles = 20;
  double lateral = 1.0;      // m, backoff_lateral
  double lateral_min = 0.7;  // m, backoff_lateral_min: nearest side offset tried when `lateral` is blocked
  double back = 0.2;     // m, backoff_back (of the side poses)
  double behind = 0.5;   // m, backoff_behind
  double behind_reached = 0.15;  // m: a step behind this close is done, the next one is taken
  double search_back = 2.0;      // m, backoff_search_back: side poses searched this far behind
  double search_step = 0.25;     // m, backoff_search_step
  double slide = 0.0;            // m, backoff_slide: a free side pose moves this much farther out while free
  int max_cost = 0;      // a backoff pose's own cell may cost this much (FREE_SPACE 0)
  bool check_footprint = true;
  double footprint_radius = 0.34;   // m, PluginHost::robot()
  double timeout = 30.0;            // s ([C2] 30, [CP] 120)
  double new_goal_distance = 0.01;  // m
  double new_goal_angle = 0.01;     // rad
};

enum class BackoffSide { kNone, kLeft, kRight, kBehind };
enum class BackoffExit { kNone, kNewGoal, kTimeout, kHumanGone };

constexpr const char* to_string(BackoffSide side) {
  switch (side) {
    case BackoffSide::kLeft:
      return "left";
    case BackoffSide::kRight:
      return "right";
    case BackoffSide::kBehind:
      return "behind";
    case BackoffSide::kNone:
      break;
  }
  return "none";
}

// True when the two goals differ by more than the tolerances, or only one of them exists.
bool goals_differ(const std::optional<Pose2D>& a, const std::optional<Pose2D>& b, double distance_tolerance,
                  double angle_tolerance);

// The nearest visible candidate, as the stuck test needs it.
struct NearestHuman {
  int id = 0;
  double distance = 0.0;
  bool still = false;
};

class StuckBackoff {
 public:
  void configure(const StuckOptions& options) { options_ = options; }
  // CoHAN's reset (§3.3 B3): counter 0, not stuck, no override; hanav also restarts the progress time.
  void reset(double now, const Pose2D& robot);
  // §3.3 A, first bullet; `navigating`: there is a goal.
  void observe_robot(const Pose2D& robot, double now, bool navigating);
  // §3.3 A: true when the stuck condition held this cycle (the counter went up). May begin the backoff.
  bool detect(double now, const NearestHuman* nearest, bool backoff_allowed, const std::optional<Pose2D>& goal);
  // While backing off without a pose: tries left, right, behind. `map` null: nothing can be checked.
  // `toward` (rad): the direction the offsets are measured in, "forward" (hanav: towards the stuck
  // human, CoHAN's ang_theta; CoHAN: the robot's heading); the poses keep the robot's heading.
  void seek_pose(const Costmap* map, const Pose2D& robot, double toward);
  [[nodiscard]] BackoffExit exit_reason(double now, bool stuck_human_near, const std::optional<Pose2D>& goal) const;

  [[nodiscard]] double stalled_for(double now) const { return now - progress_time_; }
  [[nodiscard]] int change_count() const { return change_count_; }
  [[nodiscard]] bool backing_off() const { return backing_off_; }
  [[nodiscard]] int stuck_human() const { return stuck_human_; }
  [[nodiscard]] double backoff_age(double now) const { return now - backoff_start_; }
  // The robot's heading when the backoff began (the last observed pose's).
  [[nodiscard]] double start_heading() const { return start_heading_; }
  // Where the robot stood when the backoff began (the last observed pose): the goal while it waits
  // in place because no backoff pose is free.
  [[nodiscard]] const Pose2D& start_pose() const { return start_pose_; }
  [[nodiscard]] const std::optional<Pose2D>& pose() const { return pose_; }
  [[nodiscard]] BackoffSide side() const { return side_; }
  [[nodiscard]] const StuckOptions& options() const { return options_; }

 private:
  [[nodiscard]] bool pose_free(const Costmap& map, const Pose2D& pose) const;

  StuckOptions options_;
  double progress_time_ = 0.0;
  Pose2D progress_anchor_;
  int change_count_ = 0;
  bool backing_off_ = false;
  int stuck_human_ = -1;
  double backoff_start_ = 0.0;
  double start_heading_ = 0.0;
  Pose2D start_pose_;
  Pose2D last_robot_;
  std::optional<Pose2D> goal_at_start_;
  std::optional<Pose2D> pose_;
  BackoffSide side_ = BackoffSide::kNone;
};

}  // namespace hanav::plugins::cohan_modes
