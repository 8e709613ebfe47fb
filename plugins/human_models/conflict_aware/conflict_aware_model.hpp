// `conflict_aware` human model: a goal-driven pedestrian that waits instead of detouring (InHuS-like).
//
// What it is for: CoHAN's paper scenarios (corridor, narrow passage, door, blocking) need humans
// who behave like the InHuS avatars of Favier, Singamaneni & Alami 2021 (performance.md §4.3): they
// plan their path on the map, walk it, and when another agent stands on it they approach to
// `approach_dist` and wait for the way to clear rather than squeezing past. Social-force humans
// detour or push instead, and CoHAN's Backoff and VelObs modes are built for the former.
//
// Walking: the path comes from `world.planner` on the static map inflated by the human's radius
// (clearance_map.hpp; on the plain static map if that fails, e.g. when the goal is near a wall; a
// straight line when there is no planner or no path), replanned every `replan_period`; it follows a carrot point
// `carrot_distance` ahead on it with the social-force walker (human_models/common), so it still
// keeps off walls and other people. Waypoints are visited in order, then the goal; finished()
// within `goal_tolerance` of the final target.
//
// Conflict manager (every step; InHuS checks at 10 Hz): a blocker is an agent the human perceives
// (within `vision_range`, in the `field_of_view` around its heading, not behind a wall; the robot is
// remembered `forget_after` s after it was last seen) whose disc comes within the human's radius +
// its radius + `corridor_margin` of the next `look_ahead` m of the path. States (InHuS's enum):
//   IDLE      no blocker: walk the path at the desired speed;
//   APPROACH  a blocker: walk on, slowing to stop at `approach_dist` (centre to centre) from it;
//             from here on the blocker's social force is off (its contact force stays): the
//             human has chosen to wait behind it, not to be pushed around it;
//   BLOCKED   within approach_dist + approach_tolerance: stand (facing the blocker) until the path
//             is clear (-> IDLE) or the blocker moved more than `resume_distance` away (-> APPROACH).
// Attitudes (`attitude`):
//   cooperative  as above (InHuS: it waits); with `step_aside` (ours, off by default), when the
//                blocker has stood still for `yield_after` s as well, the human steps aside (to its right, else its left, if the spot is free of walls) far
//                enough to leave the blocker's way, and waits there until its path is clear;
//   non_stop     no conflict manager and no repulsion by the robot: walks its path through it
//                (the robot must get out of the way); other humans still repel;
//   stop_look    once, when it sees the robot within `look_distance`: stops and looks at it for
//                `look_duration` s, then behaves as cooperative;
//   harass       keeps going to the point `harass_distance` in front of the robot, replanning every
//                `harass_replan_period`, and faces the robot when there; never finishes.
//
// Hot path: step does not throw or log. It allocates only when it plans: the clearance map on the
// first plan (and if the static map changes), and inside world.planner->plan (buffers, the path).
#pragma once

#include <cstdint>

#include "clearance_map.hpp"
#include "hanav/human_model.hpp"
#include "hanav/params.hpp"
#include "human_models/common/goal_sequence.hpp"
#include "human_models/common/social_force.hpp"
#include "path_tracking.hpp"

namespace hanav::plugins {

enum class ConflictState : std::uint8_t { kIdle, kApproach, kBlocked };
enum class Attitude : std::uint8_t { kCooperative, kNonStop, kStopLook, kHarass };
const char* to_string(ConflictState state);
const char* to_string(Attitude attitude);

class ConflictAwareModel final : public HumanModel {
 public:
  // Below this speed a waiting human faces what it waits for (so it keeps it in view).
  static constexpr double kFaceBelowSpeed = 0.2;  // m/s

  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status reset(const HumanAgent& agent, std::uint64_t seed) override;
  bool step(const HumanWorldView& world, double dt, HumanTrack& self) override;
  [[nodiscard]] bool finished() const override { return finished_; }

  // Observers (tests, logs).
  [[nodiscard]] ConflictState state() const { return state_; }
  [[nodiscard]] Attitude attitude() const { return attitude_; }
  [[nodiscard]] bool stepping_aside() const { return stepping_aside_; }
  [[nodiscard]] bool looking() const { return looking_; }
  [[nodiscard]] bool aware_of_robot() const { return robot_aware_; }
  [[nodiscard]] const Path& path() const { return tracking_.path(); }
  [[nodiscard]] int plans() const { return plans_; }

 private:
  struct Blocker {
    bool found = false;
    bool robot = false;
    int id = -1;  // human id when not the robot
    human_models::Vector2 position;
    human_models::Vector2 velocity;
    double radius = 0.0;
    double distance = 0.0;  // centre to centre
  };
  struct Motion {
    human_models::Vector2 target;
    double speed = 0.0;  // 0: stand (facing face_ when set)
    human_models::Interactions interactions;
  };
  void plan_to(const HumanWorldView& world, const HumanTrack& self, human_models::Vector2 target);
  void update_robot_awareness(const HumanWorldView& world, const HumanTrack& self);
  [[nodiscard]] bool perceives(const HumanWorldView& world, const HumanTrack& self, human_models::Vector2 at) const;
  [[nodiscard]] Blocker find_blocker(const HumanWorldView& world, const HumanTrack& self) const;
  Motion manage_conflict(const HumanWorldView& world, const HumanTrack& self, Motion walk);
  bool choose_aside(const HumanWorldView& world, const HumanTrack& self, const Blocker& blocker);
  void take_detour(const HumanWorldView& world, const HumanTrack& self, const Pose2D& goal);
  bool step_harass(const HumanWorldView& world, double dt, HumanTrack& self);
  bool walk(const HumanWorldView& world, double dt, const Motion& motion, HumanTrack& self);

  // Parameters.
  human_models::SocialForceWalker walker_;
  Attitude attitude_ = Attitude::kCooperative;
  double replan_period_ = 0.5;
  double approach_dist_ = 1.5;
  double approach_tolerance_ = 0.1;
  double look_ahead_ = 3.0;
  double corridor_margin_ = 0.2;
  double slowdown_distance_ = 1.0;
  double resume_distance_ = 0.3;
  double carrot_distance_ = 1.0;
  double goal_tolerance_ = 0.3;
  double waypoint_tolerance_ = 0.5;
  double field_of_view_ = 3.141592653589793;
  double vision_range_ = 10.0;
  double forget_after_ = 1.5;
  double yield_after_ = 5.0;
  bool step_aside_ = false;
  double still_speed_ = 0.05;
  double step_aside_clearance_ = 0.1;
  double look_distance_ = 2.0;
  double look_duration_ = 2.0;
  double harass_distance_ = 2.0;
  double harass_replan_period_ = 0.2;
  double path_clearance_ = 0.5;
  bool replan_around_ = true;
  double detour_absolute_ = 1.0;
  double detour_ratio_ = 1.3;
  bool configured_ = false;

  // Episode state (reset).
  human_models::GoalSequence goals_;
  human_models::PathTracking tracking_;
  human_models::ClearanceMap clearance_;
  Path detour_;       // a plan around the blocker (take_detour)
  Blocker blocker_;   // the last step's blocker
  double speed_ = 1.2;
  bool reset_ = false;
  bool finished_ = false;
  bool need_plan_ = true;
  double next_plan_time_ = 0.0;
  int plans_ = 0;
  ConflictState state_ = ConflictState::kIdle;
  double still_since_ = -1.0;  // < 0: the blocker is moving
  bool stepping_aside_ = false;
  human_models::Vector2 aside_target_;
  bool robot_aware_ = false;
  double robot_last_seen_ = -1e300;
  bool looking_ = false;
  bool looked_ = false;
  double look_until_ = 0.0;
  human_models::Vector2 face_;  // what to face when standing (blocker, robot)
  bool face_set_ = false;
};

}  // namespace hanav::plugins
