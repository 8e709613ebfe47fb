// One cycle of `cohan_modes` (cohan_modes_policy.hpp): assessment, stuck and backoff, the decision.
#include "cohan_modes_policy.hpp"

#include <algorithm>
#include <cmath>

#include "mode_policies/common/line_of_sight.hpp"

namespace hanav::plugins {

using cohan_modes::BackoffExit;
using mode_policies::Placement;

namespace {
std::optional<Pose2D> finite_goal(const WorldSnapshot& world) {
  if (world.goal && mode_policies::finite(*world.goal)) return world.goal;
  return std::nullopt;
}
}  // namespace

Status CohanModesPolicy::assess(const ModeInput& input, ModeDecision& decision) {
  const WorldSnapshot* world = input.world;
  mode_policies::begin_decision(decision, world != nullptr ? world->humans.size() : 0);
  text_.clear();
  if (world == nullptr || !std::isfinite(world->time) || !mode_policies::finite(world->robot.pose)) {
    text_.append("SingleBand: %s: no assessment", world == nullptr ? "no world" : "robot pose or time not finite");
    if (world != nullptr)
      for (const HumanTrack& h : world->humans) decision.humans.push_back({h.id, HumanState::kUnknown, false, false});
    mode_policies::end_bands(decision);
    text_.write_to(decision.reason);
    return Status::invalid(world == nullptr ? "cohan_modes: no world"
                                            : "cohan_modes: the robot pose or time is not finite");
  }
  const double now = world->time;
  const Pose2D& robot = world->robot.pose;
  if (!started_ || now < last_time_) start_episode(*world);
  last_time_ = now;
  const std::optional<Pose2D> goal = finite_goal(*world);

  // 1–2. Human states, candidates, visibility (mission_spec.md §3.2).
  states_.update(*world);
  // "In front" (front_reference): along the global path, or the robot's heading (CoHAN). While backing
  // off it keeps the direction the backoff began with: a robot that turns on its way back has not seen
  // the human pass (CoHAN's robot backs off without turning).
  double front = robot.theta;
  if (stuck_.backing_off()) {
    front = front_from_path_ ? backoff_frame_ : stuck_.start_heading();
  } else if (front_from_path_) {
    front = path_direction(input.global_path, robot);
  }
  const Pose2D viewpoint{robot.x, robot.y, front};
  mode_policies::collect_candidates(*world, viewpoint, planning_radius_, footprint_radius_, placements_, candidates_);
  assess_visibility(*world, input.costmap);

  // 3. Backoff exit (§3.4), or a new goal outside backoff (hanav: a new task starts afresh).
  exit_ = BackoffExit::kNone;
  const bool new_goal =
      cohan_modes::goals_differ(goal, last_goal_, stuck_options_.new_goal_distance, stuck_options_.new_goal_angle);
  last_goal_ = goal;
  if (stuck_.backing_off()) {
    exit_ = stuck_.exit_reason(now, stuck_human_near(*world), goal);
    if (exit_ != BackoffExit::kNone) leave_backoff(*world);
  } else if (new_goal) {
    stuck_.reset(now, robot);
  }

  // Stuck detection on the nearest visible candidate (§3.3 A); no goal, no stuck robot.
  stuck_.observe_robot(robot, now, goal.has_value());
  bool fired = false;
  if (!stuck_.backing_off() && goal && !visible_.empty()) {
    const mode_policies::Candidate& c = candidates_[visible_.front()];
    const cohan_modes::NearestHuman nearest{world->humans[c.index].id, c.distance, states_.still(c.index)};
    fired = stuck_.detect(now, &nearest, allowed(PlanningMode::kBackoff), goal);
    if (stuck_.backing_off()) stuck_seen_ = now;
  }

  // 4. The decision.
  if (stuck_.backing_off()) {
    // Offsets measured along the way the robot was going when the backoff began (its global path),
    // so that "back" is back along it and "left/right" off it, where the human walks, even when the
    // robot stands at an angle to the corridor (hanav; CoHAN: the robot's heading, kept straight).
    if (fired) backoff_frame_ = path_direction(input.global_path, robot);
    stuck_.seek_pose(input.costmap, robot, backoff_frame_);
    write_backoff(*world, input.costmap, decision);
  } else {
    choose_bands(*world, fired, decision);
  }
  mode_policies::end_bands(decision);  // predictors: exactly one entry per band
  append_notes(*world, goal.has_value());
  write_assessments(*world, decision);
  text_.write_to(decision.reason);
  return Status::ok();
}

void CohanModesPolicy::start_episode(const WorldSnapshot& world) {
  states_.clear();
  stuck_.reset(world.time, world.robot.pose);
  last_goal_ = finite_goal(world);
  started_ = true;
}

void CohanModesPolicy::assess_visibility(const WorldSnapshot& world, const Costmap* costmap) {
  visible_.clear();
  visible_human_.assign(world.humans.size(), 0);
  // n = 500 steps, 100 when there are ≥ 5 candidates (§3.2 step 5).
  const int steps = static_cast<int>(candidates_.size()) >= crowded_candidates_ ? ray_steps_crowded_ : ray_steps_;
  const Point2D from{world.robot.pose.x, world.robot.pose.y};
  for (std::size_t k = 0; k < candidates_.size(); ++k) {
    const HumanTrack& h = world.humans[candidates_[k].index];
    const bool seen = costmap == nullptr || mode_policies::line_of_sight(*costmap, from, {h.pose.x, h.pose.y}, steps,
                                                                         footprint_radius_, std::max(h.radius, 0.0));
    if (!seen) continue;
    visible_.push_back(k);
    visible_human_[candidates_[k].index] = 1;
  }
}

double CohanModesPolicy::path_direction(const Path* path, const Pose2D& robot) {
  constexpr double kAhead = 1.0;  // m along the path from the pose nearest the robot
  if (path == nullptr || path->size() < 2) return robot.theta;
  std::size_t nearest = 0;
  for (std::size_t i = 1; i < path->size(); ++i)
    if (distance((*path)[i], robot) < distance((*path)[nearest], robot)) nearest = i;
  std::size_t far = nearest;
  double walked = 0.0;
  while (far + 1 < path->size() && walked < kAhead) {
    walked += distance((*path)[far], (*path)[far + 1]);
    ++far;
  }
  const Pose2D& a = (*path)[nearest];
  const Pose2D& b = (*path)[far];
  if (far == nearest || !(distance(a, b) > 1e-6) || !mode_policies::finite(a) || !mode_policies::finite(b))
    return robot.theta;
  return std::atan2(b.y - a.y, b.x - a.x);
}

bool CohanModesPolicy::stuck_human_near(const WorldSnapshot& world) {
  // hanav: a stuck human the tracker stops reporting (hidden behind a pillar, say) is still there
  // for `stuck_lost_after` s; CoHAN's motion-capture tracker never lost anyone.
  const bool tracked = std::any_of(world.humans.begin(), world.humans.end(),
                                   [&](const HumanTrack& h) { return h.id == stuck_.stuck_human(); });
  if (!tracked) return world.time - stuck_seen_ < stuck_lost_after_;
  stuck_seen_ = world.time;
  // When stuck, visible = {stuck human} iff it is among the 2 nearest candidates; found = false when
  // the nearest visible human is not the stuck one (§3.2 step 5, §3.3 B1).
  const std::size_t n = std::min(candidates_.size(), static_cast<std::size_t>(stuck_nearest_rank_));
  for (std::size_t k = 0; k < n; ++k)
    if (world.humans[candidates_[k].index].id == stuck_.stuck_human()) return true;
  return false;
}

void CohanModesPolicy::leave_backoff(const WorldSnapshot& world) {
  exited_human_ = stuck_.stuck_human();
  // The reset of §3.3 B3: the blocked human → STATIC unless MOVING; counter 0, not stuck.
  for (std::size_t i = 0; i < world.humans.size(); ++i) {
    if (world.humans[i].id != exited_human_) continue;
    states_.release(world, i);
    break;
  }
  stuck_.reset(world.time, world.robot.pose);
}

PlanningMode CohanModesPolicy::band_mode() const {
  // VelObs once stuck detection has fired (change_mode ≥ 1, §3.3 B6), else DualBand; a mode not
  // allowed gives way to the other band mode, and with neither there are no bands.
  const PlanningMode wanted = stuck_.change_count() >= 1 ? PlanningMode::kVelObs : PlanningMode::kDualBand;
  const PlanningMode other = wanted == PlanningMode::kVelObs ? PlanningMode::kDualBand : PlanningMode::kVelObs;
  if (allowed(wanted)) return wanted;
  if (allowed(other)) return other;
  return PlanningMode::kSingleBand;
}

void CohanModesPolicy::choose_bands(const WorldSnapshot& world, bool fired, ModeDecision& decision) {
  const PlanningMode stage = band_mode();
  const std::string& predictor = stage == PlanningMode::kVelObs ? velobs_predictor_ : dual_band_predictor_;
  if (stage != PlanningMode::kSingleBand) {
    // The first 2 entries of visible_human_ids, those not STATIC (§3.3 B5).
    const std::size_t slots = std::min(visible_.size(), static_cast<std::size_t>(max_bands_));
    for (std::size_t s = 0; s < slots; ++s) {
      const std::size_t i = candidates_[visible_[s]].index;
      if (states_.state(i) != HumanState::kStatic) mode_policies::add_band(decision, world.humans[i].id, predictor);
    }
  }
  if (!decision.banded_humans.empty()) {
    decision.mode = stage;
  } else if (fired && allowed(PlanningMode::kVelObs)) {
    decision.mode = PlanningMode::kVelObs;  // CoHAN's isMode = 1 even when the still human has no band
  }
  const char* mode = to_string(decision.mode);
  if (fired) {
    const mode_policies::Candidate& c = candidates_[visible_.front()];
    text_.append("%s: stuck %.1f s behind human %d at %.1f m (%d/%d)", mode, stuck_.stalled_for(world.time),
                 world.humans[c.index].id, c.distance, stuck_.change_count(), stuck_options_.velobs_cycles + 1);
    if (!decision.banded_humans.empty()) text_.append(", bands ");
    text_.append_ids(decision.banded_humans);
  } else if (!decision.banded_humans.empty()) {
    text_.append("%s: humans ", mode);
    text_.append_ids(decision.banded_humans);
    text_.append(" visible within %g m", planning_radius_);
    if (decision.mode == PlanningMode::kVelObs && stuck_.change_count() >= 1)
      text_.append(" (stuck detection fired %d times)", stuck_.change_count());
  } else if (candidates_.empty()) {
    text_.append("SingleBand: no human within %g m in front", planning_radius_);
  } else if (visible_.empty()) {
    text_.append("SingleBand: %zu humans within %g m, none visible", candidates_.size(), planning_radius_);
  } else if (stage == PlanningMode::kSingleBand) {
    text_.append("SingleBand: %zu visible humans, bands not allowed (allowed_modes)", visible_.size());
  } else {
    text_.append("SingleBand: the nearest visible humans are static");
  }
}

void CohanModesPolicy::write_backoff(const WorldSnapshot& world, const Costmap* costmap, ModeDecision& decision) {
  // Backoff: no bands (§3.3 B7), the backoff pose as goal, success not reported (goal_ctrl = false).
  // With no pose free it waits where the backoff began: planning on to the real goal would drive it
  // into the human it waits for, whom Backoff does not plan around.
  decision.mode = PlanningMode::kBackoff;
  decision.goal_override = stuck_.pose() ? stuck_.pose() : std::optional<Pose2D>(stuck_.start_pose());
  decision.goal_reached_reportable = false;
  const double age = stuck_.backoff_age(world.time);
  if (const std::optional<Pose2D>& p = stuck_.pose()) {
    text_.append("Backoff: to (%.2f, %.2f) %s, waiting for human %d (%.1f of %g s)", p->x, p->y,
                 cohan_modes::to_string(stuck_.side()), stuck_.stuck_human(), age, stuck_options_.timeout);
  } else {
    text_.append("Backoff: %s, waiting in place for human %d (%.1f of %g s)",
                 costmap == nullptr ? "no costmap to check a backoff pose" : "left, right and behind are blocked",
                 stuck_.stuck_human(), age, stuck_options_.timeout);
  }
}

void CohanModesPolicy::append_notes(const WorldSnapshot& world, bool has_goal) {
  switch (exit_) {
    case BackoffExit::kNewGoal:
      text_.append("; backoff ended: new goal");
      break;
    case BackoffExit::kTimeout:
      text_.append("; backoff ended: timeout (%g s)", stuck_options_.timeout);
      break;
    case BackoffExit::kHumanGone:
      text_.append("; backoff ended: human %d passed or left", exited_human_);
      break;
    case BackoffExit::kNone:
      break;
  }
  for (std::size_t i = 0; i < world.humans.size(); ++i)
    if (placements_[i] == Placement::kInsideFootprint)
      text_.append("; human %d inside the robot footprint: ignored", world.humans[i].id);
  if (!has_goal) text_.append("; no navigation goal: stuck detection off");
}

void CohanModesPolicy::write_assessments(const WorldSnapshot& world, ModeDecision& decision) const {
  for (std::size_t i = 0; i < world.humans.size(); ++i) {
    const int id = world.humans[i].id;
    HumanAssessment a{id, states_.state(i), placements_[i] == Placement::kCandidate, visible_human_[i] != 0};
    if (stuck_.backing_off() && id == stuck_.stuck_human()) a.state = HumanState::kBlocked;
    decision.humans.push_back(a);
  }
}

}  // namespace hanav::plugins
