#include "stuck_backoff.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "mode_policies/common/human_candidates.hpp"

namespace hanav::plugins::cohan_modes {

namespace {
constexpr double kTimeEpsilon = 1e-9;  // s: 20 cycles of 0.1 s are 2 s, whatever the rounding
constexpr double kSlideStep = 0.05;    // m
}  // namespace

bool goals_differ(const std::optional<Pose2D>& a, const std::optional<Pose2D>& b, double distance_tolerance,
                  double angle_tolerance) {
  if (a.has_value() != b.has_value()) return true;
  if (!a) return false;
  return distance(*a, *b) > distance_tolerance || std::abs(normalize_angle(a->theta - b->theta)) > angle_tolerance;
}

void StuckBackoff::reset(double now, const Pose2D& robot) {
  progress_time_ = now;
  progress_anchor_ = robot;
  last_robot_ = robot;
  change_count_ = 0;
  backing_off_ = false;
  stuck_human_ = -1;
  backoff_start_ = now;
  goal_at_start_.reset();
  pose_.reset();
  side_ = BackoffSide::kNone;
}

void StuckBackoff::observe_robot(const Pose2D& robot, double now, bool navigating) {
  // last_position_time is refreshed when the robot moved > 0.06 m since the previous control cycle
  // (§3.3 A); `since_last_progress` measures from the last refresh instead (rate independent).
  last_robot_ = robot;
  const bool moved = distance(robot, progress_anchor_) > options_.progress_distance;
  if (moved || !navigating) progress_time_ = now;
  if (moved || !navigating || !options_.since_last_progress) progress_anchor_ = robot;
}

bool StuckBackoff::detect(double now, const NearestHuman* nearest, bool backoff_allowed,
                          const std::optional<Pose2D>& goal) {
  if (backing_off_ || nearest == nullptr) return false;
  // (now − last_position_time) ≥ 2 s ∧ nearest visible human still ∧ within 2.5 m (§3.3 A).
  if (stalled_for(now) + kTimeEpsilon < options_.stuck_time || !nearest->still ||
      nearest->distance > options_.vicinity_distance)
    return false;
  // change_mode++ → VelObs; change_mode > 20 → stuck, the human BLOCKED, Backoff. Without Backoff the
  // counter stops one past the threshold (no overflow, VelObs goes on).
  if (change_count_ <= options_.velobs_cycles) ++change_count_;
  if (change_count_ > options_.velobs_cycles && backoff_allowed) {
    backing_off_ = true;
    stuck_human_ = nearest->id;
    backoff_start_ = now;
    start_heading_ = last_robot_.theta;
    start_pose_ = last_robot_;
    goal_at_start_ = goal;
    pose_.reset();
    side_ = BackoffSide::kNone;
  }
  return true;
}

bool StuckBackoff::pose_free(const Costmap& map, const Pose2D& pose) const {
  // CoHAN: the cell must be FREE_SPACE (backoff.cpp); off the map it is kUnknown, not free.
  if (map.cost_at(pose.x, pose.y) > options_.max_cost) return false;
  if (!options_.check_footprint) return true;
  // hanav: no lethal cell (nor one off the map) within the footprint disc: the robot fits there.
  const double r = options_.footprint_radius;
  const double res = map.resolution();
  const int cells = static_cast<int>(std::ceil(r / res));
  int cx = 0;
  int cy = 0;
  map.world_to_map(pose.x, pose.y, cx, cy);
  for (int my = cy - cells; my <= cy + cells; ++my) {
    for (int mx = cx - cells; mx <= cx + cells; ++mx) {
      const Point2D centre = map.map_to_world(mx, my);
      if (planar_norm(centre.x - pose.x, centre.y - pose.y) > r) continue;
      if (!map.in_bounds(mx, my)) return false;
      if (map.at(static_cast<unsigned>(mx), static_cast<unsigned>(my)) >= cost::kLethal) return false;
    }
  }
  return true;
}

void StuckBackoff::seek_pose(const Costmap* map, const Pose2D& robot, double toward) {
  if (!backing_off_ || map == nullptr || map->size_x() == 0 || map->size_y() == 0) return;
  // A side pose, once found, is kept; a step behind is only the way to one (CoHAN retries its
  // recovery every cycle while it returns false, which it does for B).
  if (pose_ && side_ != BackoffSide::kBehind) return;
  // L = (−0.2, +1.0), R = (−0.2, −1.0), robot frame, robot heading (§3.4); hanav, as [C2]'s search
  // of spots farther back: the same sides at `search_step` intervals up to `search_back` behind.
  const Pose2D frame{robot.x, robot.y, toward};
  const auto offset = [&](double forward, double left) {
    Pose2D p = mode_policies::robot_frame_to_map(frame, forward, left);
    p.theta = robot.theta;  // no turning (§3.4)
    return p;
  };
  const double farthest = std::max(options_.back, options_.search_back);
  const double step = options_.search_step > 0.0 ? options_.search_step : farthest - options_.back + 1.0;
  for (double back = options_.back; back <= farthest + 1e-9; back += step) {
    for (const auto& [side, out] : {std::pair{BackoffSide::kLeft, 1.0}, std::pair{BackoffSide::kRight, -1.0}}) {
      // hanav: where the full lateral offset is blocked (a wall near), nearer ones down to
      // `lateral_min` ([C2] searches at 2 r_robot).
      double left = out * options_.lateral;
      while (!pose_free(*map, offset(-back, left)) && std::abs(left) - kSlideStep >= options_.lateral_min - 1e-9)
        left -= out * kSlideStep;
      const Pose2D pose = offset(-back, left);
      if (pose_free(*map, pose)) {
        // hanav: as far to that side as stays free, up to `slide` more, to leave the human the most room.
        pose_ = pose;
        for (double more = kSlideStep; more <= options_.slide + 1e-9; more += kSlideStep) {
          const Pose2D further = offset(-back, left + out * more);
          if (!pose_free(*map, further)) break;
          pose_ = further;
        }
        side_ = side;
        return;
      }
    }
  }
  // B = (−0.5, 0): one step back, then look again ("move back slowly until it can go either left or
  // right", the paper); the next step once this one is (nearly) reached.
  if (pose_ && distance(robot, *pose_) > options_.behind_reached) return;
  const Pose2D behind = offset(-options_.behind, 0.0);
  if (pose_free(*map, behind)) {
    pose_ = behind;
    side_ = BackoffSide::kBehind;
  }
}

BackoffExit StuckBackoff::exit_reason(double now, bool stuck_human_near, const std::optional<Pose2D>& goal) const {
  if (!backing_off_) return BackoffExit::kNone;
  // A new user goal is accepted while waiting (currentgoalCB, §3.3 B4).
  if (goals_differ(goal, goal_at_start_, options_.new_goal_distance, options_.new_goal_angle))
    return BackoffExit::kNewGoal;
  if (backoff_age(now) + kTimeEpsilon >= options_.timeout) return BackoffExit::kTimeout;  // Backoff::timeOut
  if (!stuck_human_near) return BackoffExit::kHumanGone;                                  // found = false (§3.3 B1)
  return BackoffExit::kNone;
}

}  // namespace hanav::plugins::cohan_modes
