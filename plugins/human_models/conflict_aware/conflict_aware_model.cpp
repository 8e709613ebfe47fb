#include "conflict_aware_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace hanav::plugins {

using human_models::position_of;
using human_models::Vector2;

const char* to_string(ConflictState state) {
  switch (state) {
    case ConflictState::kIdle:
      return "IDLE";
    case ConflictState::kApproach:
      return "APPROACH";
    case ConflictState::kBlocked:
      return "BLOCKED";
  }
  return "unknown";
}

const char* to_string(Attitude attitude) {
  switch (attitude) {
    case Attitude::kCooperative:
      return "cooperative";
    case Attitude::kNonStop:
      return "non_stop";
    case Attitude::kStopLook:
      return "stop_look";
    case Attitude::kHarass:
      return "harass";
  }
  return "unknown";
}

ParamSchema ConflictAwareModel::schema() {
  ParamSchema s;
  s.add(ParamSpec::string("attitude", "cooperative")
            .one_of({"cooperative", "non_stop", "stop_look", "harass"})
            .doc("behaviour in a conflict (InHuS attitudes; README)"));
  s.add(ParamSpec::real("replan_period", 0.5)
            .unit("s")
            .range(0.01, 1000.0)
            .doc("the path is replanned this often (InHuS replan_freq 2 Hz)"));
  s.add(ParamSpec::real("approach_dist", 1.5)
            .unit("m")
            .range(0.0, 20.0)
            .doc("centre distance to a blocking agent at which the human stops and waits (InHuS 1.5)"));
  s.add(ParamSpec::real("approach_tolerance", 0.1)
            .unit("m")
            .range(0.0, 5.0)
            .doc("APPROACH becomes BLOCKED within approach_dist + this"));
  s.add(ParamSpec::real("look_ahead", 3.0)
            .unit("m")
            .range(0.0, 100.0)
            .doc("length of path ahead checked for blocking agents; must exceed approach_dist"));
  s.add(ParamSpec::real("corridor_margin", 0.2)
            .unit("m")
            .range(0.0, 5.0)
            .doc("an agent blocks when it comes within both radii + this of the path"));
  s.add(ParamSpec::real("slowdown_distance", 1.0)
            .unit("m")
            .range(0.01, 20.0)
            .doc("when approaching, the speed falls linearly to 0 over this distance before approach_dist"));
  s.add(ParamSpec::real("resume_distance", 0.3)
            .unit("m")
            .range(0.0, 20.0)
            .doc("BLOCKED goes back to APPROACH when the blocker is this much farther than approach_dist"));
  s.add(ParamSpec::real("carrot_distance", 1.0)
            .unit("m")
            .range(0.05, 20.0)
            .doc("the human heads for the path point this far ahead"));
  s.add(ParamSpec::real("goal_tolerance", 0.3)
            .unit("m")
            .range(0.01, 10.0)
            .doc("the final goal is reached within this distance"));
  s.add(ParamSpec::real("waypoint_tolerance", 0.5)
            .unit("m")
            .range(0.01, 10.0)
            .doc("a waypoint counts as passed within this distance"));
  s.add(ParamSpec::real("field_of_view", std::numbers::pi)
            .unit("rad")
            .range(0.0, 2.0 * std::numbers::pi)
            .doc("full angle in which it sees other agents, around its heading (InHuS 180 deg)"));
  s.add(ParamSpec::real("vision_range", 10.0).unit("m").range(0.0, 1000.0).doc("it sees agents up to this far"));
  s.add(ParamSpec::real("forget_after", 1.5)
            .unit("s")
            .range(0.0, 1000.0)
            .doc("the robot is remembered this long after it was last seen (InHuS 1.5)"));
  s.add(ParamSpec::boolean("step_aside", false)
            .doc("cooperative: steps aside for a still blocker after `yield_after` (ours; InHuS only waits)"));
  s.add(ParamSpec::real("yield_after", 5.0)
            .unit("s")
            .range(0.0, 1e6)
            .doc("with step_aside: steps aside when it and a still blocker have both waited this long"));
  s.add(ParamSpec::real("still_speed", 0.05)
            .unit("m/s")
            .range(0.0, 10.0)
            .doc("a blocker slower than this counts as waiting"));
  s.add(ParamSpec::real("step_aside_clearance", 0.1)
            .unit("m")
            .range(0.0, 5.0)
            .doc("stepping aside leaves this much beyond the blocker's corridor"));
  s.add(ParamSpec::real("look_distance", 2.0)
            .unit("m")
            .range(0.0, 100.0)
            .doc("stop_look: stops when it sees the robot this close (InHuS 2)"));
  s.add(ParamSpec::real("look_duration", 2.0)
            .unit("s")
            .range(0.0, 1000.0)
            .doc("stop_look: looks at the robot this long (InHuS 2)"));
  s.add(ParamSpec::real("path_clearance", 0.5)
            .unit("m")
            .range(0.0, 10.0)
            .doc("paths are planned on the map inflated by the radius, with a cost band this wide beyond it"));
  s.add(ParamSpec::boolean("replan_around", true)
            .doc("when an agent blocks a freshly planned path, it also plans around that agent and takes the "
                 "detour when it is short enough (InHuS's LONGER sub-state; not non_stop or harass)"));
  s.add(ParamSpec::real("detour_absolute", 1.0)
            .unit("m")
            .range(0.0, 1000.0)
            .doc("a detour is taken when it is less than this much longer (InHuS absolute_path_length_diff 1.0)"));
  s.add(ParamSpec::real("detour_ratio", 1.3)
            .range(1.0, 100.0)
            .doc("... or less than this many times as long (InHuS ratio_path_length_diff 1.3)"));
  s.add(ParamSpec::real("harass_distance", 2.0)
            .unit("m")
            .range(0.0, 100.0)
            .doc("harass: its goal is this far in front of the robot (InHuS 2)"));
  s.add(ParamSpec::real("harass_replan_period", 0.2)
            .unit("s")
            .range(0.01, 1000.0)
            .doc("harass: replans to the moving goal this often (InHuS 5 Hz)"));
  human_models::add_social_force_parameters(s);
  return s;
}

Status ConflictAwareModel::configure(const Params& params, PluginHost& /*host*/) {
  human_models::SocialForceParameters p;
  if (Status st = human_models::read_social_force_parameters(params, "conflict_aware", p); !st) return st;
  const std::string& attitude = params.string("attitude");
  if (attitude == "cooperative") {
    attitude_ = Attitude::kCooperative;
  } else if (attitude == "non_stop") {
    attitude_ = Attitude::kNonStop;
  } else if (attitude == "stop_look") {
    attitude_ = Attitude::kStopLook;
  } else if (attitude == "harass") {
    attitude_ = Attitude::kHarass;
  } else {
    return Status::invalid("conflict_aware: attitude '" + attitude +
                           "' is not one of cooperative, non_stop, stop_look, harass");
  }
  replan_period_ = params.real("replan_period");
  approach_dist_ = params.real("approach_dist");
  approach_tolerance_ = params.real("approach_tolerance");
  look_ahead_ = params.real("look_ahead");
  corridor_margin_ = params.real("corridor_margin");
  slowdown_distance_ = params.real("slowdown_distance");
  resume_distance_ = params.real("resume_distance");
  carrot_distance_ = params.real("carrot_distance");
  goal_tolerance_ = params.real("goal_tolerance");
  waypoint_tolerance_ = params.real("waypoint_tolerance");
  field_of_view_ = params.real("field_of_view");
  vision_range_ = params.real("vision_range");
  forget_after_ = params.real("forget_after");
  yield_after_ = params.real("yield_after");
  step_aside_ = params.boolean("step_aside");
  still_speed_ = params.real("still_speed");
  step_aside_clearance_ = params.real("step_aside_clearance");
  look_distance_ = params.real("look_distance");
  look_duration_ = params.real("look_duration");
  harass_distance_ = params.real("harass_distance");
  harass_replan_period_ = params.real("harass_replan_period");
  path_clearance_ = params.real("path_clearance");
  replan_around_ = params.boolean("replan_around");
  detour_absolute_ = params.real("detour_absolute");
  detour_ratio_ = params.real("detour_ratio");
  if (!(replan_period_ > 0.0) || !(harass_replan_period_ > 0.0))
    return Status::invalid("conflict_aware: replan_period and harass_replan_period must be > 0 s");
  if (!(slowdown_distance_ > 0.0) || !(carrot_distance_ > 0.0) || !(goal_tolerance_ > 0.0) ||
      !(waypoint_tolerance_ > 0.0))
    return Status::invalid(
        "conflict_aware: slowdown_distance, carrot_distance, goal_tolerance and waypoint_tolerance must be > 0 m");
  if (!(look_ahead_ > approach_dist_)) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "conflict_aware: look_ahead (%g m) must exceed approach_dist (%g m), or blockers are seen too late",
                  look_ahead_, approach_dist_);
    return Status::invalid(text);
  }
  walker_.configure(p);
  configured_ = true;
  return Status::ok();
}

Status ConflictAwareModel::reset(const HumanAgent& agent, std::uint64_t seed) {
  if (!configured_) return {StatusCode::kFailedPrecondition, "conflict_aware: reset called before configure"};
  if (!(agent.speed >= 0.0) || !std::isfinite(agent.speed)) {
    char text[128];
    std::snprintf(text, sizeof text, "conflict_aware: human %d has speed %g; the desired speed must be >= 0 m/s",
                  agent.id, agent.speed);
    return Status::invalid(text);
  }
  if (!(agent.radius > 0.0)) return Status::invalid("conflict_aware: the human's radius must be > 0 m");
  goals_.reset(agent);
  tracking_.reserve(1024);
  tracking_.straight(position_of(agent.start), position_of(agent.start));
  walker_.seed(seed);
  speed_ = agent.speed;
  finished_ = attitude_ != Attitude::kHarass && goals_.empty();
  need_plan_ = true;
  next_plan_time_ = 0.0;
  plans_ = 0;
  state_ = ConflictState::kIdle;
  blocker_ = Blocker{};
  still_since_ = -1.0;
  stepping_aside_ = false;
  robot_aware_ = false;
  robot_last_seen_ = -1e300;
  looking_ = false;
  looked_ = false;
  face_set_ = false;
  reset_ = true;
  return Status::ok();
}

void ConflictAwareModel::plan_to(const HumanWorldView& world, const HumanTrack& self, Vector2 target) {
  ++plans_;
  const Vector2 x = position_of(self.pose);
  if (world.planner != nullptr && world.map != nullptr) {
    const Pose2D goal{target.x, target.y, std::atan2(target.y - x.y, target.x - x.x)};
    clearance_.update(*world.map, self.radius, path_clearance_, walker_.parameters().wall_cost);
    Status planned = world.planner->plan(clearance_.costmap(), self.pose, goal, tracking_.path(), nullptr);
    if (!planned) planned = world.planner->plan(*world.map, self.pose, goal, tracking_.path(), nullptr);
    if (planned && tracking_.path().size() >= 2) {
      tracking_.restart();
      if (replan_around_ && attitude_ != Attitude::kNonStop && attitude_ != Attitude::kHarass) {
        // InHuS replans with the blocker whenever its conflict check finds one on the new path, not
        // only once it has stopped: testing the fresh path here keeps an accepted detour from being
        // swapped back for the blocked direct path at the next replan (which walked it into the agent).
        const Blocker on_path = find_blocker(world, self);
        if (on_path.found) {
          blocker_ = on_path;
          take_detour(world, self, goal);
          tracking_.restart();
        }
      }
      return;
    }
  }
  tracking_.straight(x, target);  // no planner, or no path: head straight for the target
}

void ConflictAwareModel::take_detour(const HumanWorldView& world, const HumanTrack& self, const Pose2D& goal) {
  // InHuS (performance.md §4.3): blocked, it replans with the blocker in its map and accepts a path
  // < detour_absolute m or < detour_ratio times longer than the one without it. The blocker's disc
  // is as wide as the conflict test (both radii + corridor_margin), so a detour is clear of it.
  clearance_.stamp_disc(blocker_.position.x, blocker_.position.y,
                        self.radius + blocker_.radius + corridor_margin_ + clearance_.costmap().resolution());
  const Status planned = world.planner->plan(clearance_.costmap(), self.pose, goal, detour_, nullptr);
  clearance_.restore();
  if (!planned || detour_.size() < 2) return;
  const auto length = [](const Path& path) {
    double sum = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i) sum += distance(path[i - 1], path[i]);
    return sum;
  };
  const double direct = length(tracking_.path());
  const double around = length(detour_);
  if (around - direct < detour_absolute_ || around < detour_ratio_ * direct) std::swap(tracking_.path(), detour_);
}

bool ConflictAwareModel::perceives(const HumanWorldView& world, const HumanTrack& self, Vector2 at) const {
  const Vector2 x = position_of(self.pose);
  return human_models::in_field_of_view(x, self.pose.theta, at, field_of_view_, vision_range_) &&
         human_models::line_of_sight(world.map, x, at, walker_.parameters().wall_cost);
}

void ConflictAwareModel::update_robot_awareness(const HumanWorldView& world, const HumanTrack& self) {
  if (perceives(world, self, position_of(world.robot.pose))) robot_last_seen_ = world.time;
  robot_aware_ = world.time - robot_last_seen_ <= forget_after_ + 1e-9;
}

bool ConflictAwareModel::walk(const HumanWorldView& world, double dt, const Motion& motion, HumanTrack& self) {
  const Vector2 desired = human_models::desired_velocity_towards(position_of(self.pose), motion.target, motion.speed);
  const double previous_theta = self.pose.theta;
  if (!walker_.step(world, dt, desired, walker_.parameters().max_speed_factor * speed_, motion.interactions, self))
    return false;
  // Standing (or nearly, held by other forces) on purpose: look at what it waits for.
  if (face_set_ && (motion.speed == 0.0 || planar_norm(self.velocity.vx, self.velocity.vy) < kFaceBelowSpeed)) {
    const Vector2 to = face_ - position_of(self.pose);
    if (to.norm() > 1e-6) self.pose.theta = std::atan2(to.y, to.x);
    self.velocity.omega = normalize_angle(self.pose.theta - previous_theta) / dt;
  }
  return true;
}

bool ConflictAwareModel::step(const HumanWorldView& world, double dt, HumanTrack& self) {
  if (!reset_ || !(dt > 0.0)) return false;
  update_robot_awareness(world, self);
  face_set_ = false;
  if (attitude_ == Attitude::kHarass) return step_harass(world, dt, self);
  if (!finished_) {
    if (goals_.advance({self.pose.x, self.pose.y}, waypoint_tolerance_, goal_tolerance_)) need_plan_ = true;
    finished_ = goals_.done();
  }
  if (finished_) {
    state_ = ConflictState::kIdle;
    human_models::stand_still(self);
    return true;
  }
  const Vector2 x = position_of(self.pose);
  const Vector2 target = position_of(goals_.current());
  if (need_plan_ || world.time + 1e-9 >= next_plan_time_) {
    plan_to(world, self, target);
    need_plan_ = false;
    next_plan_time_ = world.time + replan_period_;
  }
  tracking_.update(x, carrot_distance_ + 1.0);
  Motion motion{tracking_.remaining() <= carrot_distance_ ? target : tracking_.carrot(carrot_distance_), speed_, {}};

  if (attitude_ == Attitude::kStopLook && !looked_) {
    const Vector2 robot = position_of(world.robot.pose);
    if (!looking_ && robot_aware_ && (robot - x).norm() <= look_distance_) {
      looking_ = true;
      look_until_ = world.time + look_duration_;
    }
    if (looking_ && world.time + 1e-9 >= look_until_) {
      looking_ = false;
      looked_ = true;
    }
    if (looking_) {
      face_ = robot;
      face_set_ = true;
      return walk(world, dt, {x, 0.0, {}}, self);
    }
  }
  if (attitude_ == Attitude::kNonStop) {
    motion.interactions.robot = human_models::RobotInteraction::kNone;
  } else {
    motion = manage_conflict(world, self, motion);  // keeps blocker_ for the next plan
  }
  if (!walk(world, dt, motion, self)) return false;
  goals_.advance({self.pose.x, self.pose.y}, waypoint_tolerance_, goal_tolerance_);
  if (goals_.done()) {
    finished_ = true;
    state_ = ConflictState::kIdle;
    human_models::stand_still(self);
  }
  return true;
}

bool ConflictAwareModel::step_harass(const HumanWorldView& world, double dt, HumanTrack& self) {
  const Vector2 robot = position_of(world.robot.pose);
  const Vector2 aim =
      robot + harass_distance_ * Vector2{std::cos(world.robot.pose.theta), std::sin(world.robot.pose.theta)};
  if (need_plan_ || world.time + 1e-9 >= next_plan_time_) {
    plan_to(world, self, aim);
    need_plan_ = false;
    next_plan_time_ = world.time + harass_replan_period_;
  }
  const Vector2 x = position_of(self.pose);
  tracking_.update(x, carrot_distance_ + 1.0);
  const double to_aim = (aim - x).norm();
  Motion motion{tracking_.remaining() <= carrot_distance_ ? aim : tracking_.carrot(carrot_distance_), 0.0, {}};
  if (to_aim > goal_tolerance_) motion.speed = speed_ * std::min(1.0, to_aim / slowdown_distance_);
  state_ = ConflictState::kIdle;
  face_ = robot;
  face_set_ = true;
  return walk(world, dt, motion, self);
}

}  // namespace hanav::plugins
