// The navigation conflict manager of the `conflict_aware` model (conflict_aware_model.hpp): who
// blocks the path, the IDLE / APPROACH / BLOCKED state machine and the cooperative step aside.
#include <algorithm>
#include <cmath>

#include "conflict_aware_model.hpp"

namespace hanav::plugins {

using human_models::position_of;
using human_models::Vector2;

ConflictAwareModel::Blocker ConflictAwareModel::find_blocker(const HumanWorldView& world,
                                                             const HumanTrack& self) const {
  Blocker best;
  const Vector2 x = position_of(self.pose);
  // The tests from the cheapest to the dearest (the line of sight walks the map; issue #12's profile
  // of 200 humans): all must hold, so their order does not change who is found.
  const auto consider = [&](bool robot, int id, Vector2 centre, Vector2 velocity, double radius, auto&& visible) {
    const double distance = (centre - x).norm();
    if (best.found && distance >= best.distance) return;
    if (tracking_.first_contact(centre, self.radius + radius + corridor_margin_, look_ahead_) < 0.0) return;
    if (!visible()) return;
    best = {true, robot, id, centre, velocity, radius, distance};
  };
  if (robot_aware_) {
    consider(true, -1, position_of(world.robot.pose), human_models::robot_map_velocity(world.robot), world.robot_radius,
             [] { return true; });  // remembered for forget_after s: no sight needed
  }
  const int wall_cost = walker_.parameters().wall_cost;
  for (const HumanTrack& other : world.humans) {
    if (other.id == self.id) continue;
    const Vector2 centre = position_of(other.pose);
    if (!human_models::in_field_of_view(x, self.pose.theta, centre, field_of_view_, vision_range_)) continue;
    consider(false, other.id, centre, {other.velocity.vx, other.velocity.vy}, other.radius,
             [&] { return human_models::line_of_sight(world.map, x, centre, wall_cost); });
  }
  return best;
}

bool ConflictAwareModel::choose_aside(const HumanWorldView& world, const HumanTrack& self, const Blocker& blocker) {
  // Leave the blocker's corridor around the path (both radii + the margin, plus a little) if the
  // walls allow it, else as far as they allow down to both radii + 5 cm. A spot counts as free when
  // the nearest wall is >= kWallGap beyond the body: nearer, the wall force (10 exp(-gap / 0.2))
  // would out-push the walk to the spot, so the human could not stand there.
  constexpr double kWallGap = 0.4;  // m
  constexpr double kStep = 0.05;    // m between the offsets tried
  const Vector2 along = tracking_.direction();
  if (along.norm() < 0.5) return false;
  const Vector2 right{along.y, -along.x};
  const double wanted = self.radius + blocker.radius + corridor_margin_ + step_aside_clearance_;
  const double least = self.radius + blocker.radius + 0.05;
  const Vector2 from = tracking_.progress_point();
  const int wall_cost = walker_.parameters().wall_cost;
  for (double offset = wanted; offset >= least - 1e-9; offset -= kStep) {
    for (const double side : {1.0, -1.0}) {  // to its right first, as pedestrians keep right
      const Vector2 spot = from + (side * offset) * right;
      if (world.map != nullptr) {
        if (world.map->cost_at(spot.x, spot.y) >= wall_cost) continue;
        if (human_models::nearest_wall(*world.map, spot, self.radius + kWallGap, wall_cost).found) continue;
        if (!human_models::line_of_sight(world.map, position_of(self.pose), spot, wall_cost)) continue;
      }
      aside_target_ = spot;
      return true;
    }
  }
  return false;
}

ConflictAwareModel::Motion ConflictAwareModel::manage_conflict(const HumanWorldView& world, const HumanTrack& self,
                                                               Motion walk) {
  const Blocker blocker = find_blocker(world, self);
  blocker_ = blocker;
  if (!blocker.found) {
    state_ = ConflictState::kIdle;
    stepping_aside_ = false;
    still_since_ = -1.0;
    return walk;
  }
  const double gap = blocker.distance - approach_dist_;
  if (blocker.robot) {
    walk.interactions.robot = human_models::RobotInteraction::kContactOnly;
  } else {
    walk.interactions.contact_only_human = blocker.id;
  }
  if (state_ != ConflictState::kBlocked) {
    state_ = gap <= approach_tolerance_ ? ConflictState::kBlocked : ConflictState::kApproach;
  } else if (!stepping_aside_ && gap > resume_distance_) {
    state_ = ConflictState::kApproach;  // it moved off but still blocks: close up again
  }
  if (state_ == ConflictState::kApproach) {
    still_since_ = -1.0;
    walk.speed = speed_ * std::clamp(gap / slowdown_distance_, 0.0, 1.0);
    return walk;
  }

  // BLOCKED: wait, facing the blocker; a cooperative human yields to a blocker that waits too.
  face_ = blocker.position;
  face_set_ = true;
  if (blocker.velocity.norm() < still_speed_) {
    if (still_since_ < 0.0) still_since_ = world.time;
  } else {
    still_since_ = -1.0;
  }
  if (step_aside_ && !stepping_aside_ && still_since_ >= 0.0 && world.time - still_since_ + 1e-9 >= yield_after_) {
    stepping_aside_ = choose_aside(world, self, blocker);
  }
  if (stepping_aside_) {
    const double left = (aside_target_ - position_of(self.pose)).norm();
    return {aside_target_, left > 0.05 ? speed_ * std::min(1.0, left / 0.25) : 0.0, walk.interactions};
  }
  return {position_of(self.pose), 0.0, walk.interactions};
}

}  // namespace hanav::plugins
