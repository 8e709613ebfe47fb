#include "ideal_human.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace hanav::plugins {

namespace {

bool finite(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

// Number of leading poses of `path` usable as a timed polyline: finite, with increasing times.
std::size_t usable_prefix(const TimedPath& path) {
  std::size_t n = 0;
  for (; n < path.size(); ++n) {
    const TimedPose& p = path[n];
    if (!finite(p.pose.x, p.pose.y) || !std::isfinite(p.t)) break;
    if (n > 0 && !(p.t > path[n - 1].t)) break;
  }
  return n;
}

}  // namespace

ParamSchema IdealHuman::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("goal_tolerance", 0.2)
                 .unit("m")
                 .range(0.0, 100.0)
                 .doc("the human has finished once it is this close to its goal"));
  return schema;
}

Status IdealHuman::configure(const Params& params, PluginHost& /*host*/) {
  goal_tolerance_ = params.real("goal_tolerance");
  if (!std::isfinite(goal_tolerance_) || goal_tolerance_ < 0.0)
    return Status::invalid("ideal: goal_tolerance must be a finite number >= 0 m");
  configured_ = true;
  return Status::ok();
}

Status IdealHuman::reset(const HumanAgent& agent, std::uint64_t /*seed*/) {
  const std::string who = "ideal: human " + std::to_string(agent.id);
  if (!configured_) return {StatusCode::kFailedPrecondition, who + ": reset before configure"};
  if (!finite(agent.start.x, agent.start.y) || !std::isfinite(agent.start.theta))
    return Status::invalid(who + " has a start pose that is not finite");
  if (agent.goal && !finite(agent.goal->x, agent.goal->y)) return Status::invalid(who + ": the goal is not finite");
  if (agent.goal && (!std::isfinite(agent.speed) || agent.speed <= 0.0))
    return Status::invalid(who + " needs a speed > 0 m/s to walk to its goal (got " + std::to_string(agent.speed) +
                           ")");
  id_ = agent.id;
  goal_.reset();
  if (agent.goal) goal_ = Point2D{agent.goal->x, agent.goal->y};
  speed_ = agent.speed;
  position_ = {agent.start.x, agent.start.y};
  heading_ = normalize_angle(agent.start.theta);
  finished_ = false;
  check_goal();
  reset_done_ = true;
  return Status::ok();
}

void IdealHuman::check_goal() {
  if (goal_ && distance(position_, *goal_) <= goal_tolerance_) finished_ = true;
}

void IdealHuman::follow(const TimedPath& path, std::size_t usable, double dt, Twist2D& velocity) {
  // Nearest point: projection on each segment, clamped to it.
  std::size_t segment = 0;
  double fraction = 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < usable; ++i) {
    const Pose2D& a = path[i].pose;
    const Pose2D& b = path[i + 1].pose;
    const double ex = b.x - a.x;
    const double ey = b.y - a.y;
    const double length_sq = ex * ex + ey * ey;
    double f = length_sq > 0.0 ? ((position_.x - a.x) * ex + (position_.y - a.y) * ey) / length_sq : 0.0;
    f = std::clamp(f, 0.0, 1.0);
    const double px = a.x + f * ex - position_.x;
    const double py = a.y + f * ey - position_.y;
    const double d_sq = px * px + py * py;
    if (d_sq < best) {
      best = d_sq;
      segment = i;
      fraction = f;
    }
  }
  const double target_time = path[segment].t + fraction * (path[segment + 1].t - path[segment].t) + dt;
  // The segment holding target_time (or the end of the usable path).
  std::size_t k = segment;
  while (k + 1 < usable && path[k + 1].t < target_time) ++k;
  if (k + 1 >= usable) {
    const Pose2D& last = path[usable - 1].pose;
    position_ = {last.x, last.y};
    const Pose2D& before = path[usable - 2].pose;
    if (planar_norm(last.x - before.x, last.y - before.y) > 0.0)
      heading_ = std::atan2(last.y - before.y, last.x - before.x);
    return;  // the prediction ends here: stand (velocity stays zero)
  }
  const TimedPose& a = path[k];
  const TimedPose& b = path[k + 1];
  const double span = b.t - a.t;
  const double f = std::clamp((target_time - a.t) / span, 0.0, 1.0);
  const double ex = b.pose.x - a.pose.x;
  const double ey = b.pose.y - a.pose.y;
  position_ = {a.pose.x + f * ex, a.pose.y + f * ey};
  velocity.vx = ex / span;
  velocity.vy = ey / span;
  if (planar_norm(ex, ey) > 0.0) heading_ = std::atan2(ey, ex);
}

void IdealHuman::walk_to_goal(double dt, Twist2D& velocity) {
  if (!goal_) return;
  const double dx = goal_->x - position_.x;
  const double dy = goal_->y - position_.y;
  const double d = planar_norm(dx, dy);
  if (d <= 0.0) return;
  heading_ = std::atan2(dy, dx);
  const double step = speed_ * dt;
  if (step >= d) {
    position_ = *goal_;
    return;
  }
  position_.x += dx * (step / d);
  position_.y += dy * (step / d);
  velocity.vx = speed_ * dx / d;
  velocity.vy = speed_ * dy / d;
}

bool IdealHuman::step(const HumanWorldView& world, double dt, HumanTrack& self) {
  if (!reset_done_ || !std::isfinite(dt) || dt < 0.0) return false;
  const double heading_before = heading_;
  Twist2D velocity;
  if (!finished_ && dt > 0.0) {
    const HumanPrediction* mine = nullptr;
    for (const HumanPrediction& p : world.planner_predictions) {
      if (p.human_id == id_) {
        mine = &p;
        break;
      }
    }
    const std::size_t usable = mine != nullptr ? usable_prefix(mine->path) : 0;
    if (usable >= 2) {
      follow(mine->path, usable, dt, velocity);
    } else if (mine == nullptr || mine->path.empty()) {
      walk_to_goal(dt, velocity);
    }  // one usable pose: predicted to stay, so it stands
    check_goal();
    if (finished_) velocity = Twist2D{};
  }
  self.pose = {position_.x, position_.y, heading_};
  self.velocity = velocity;
  if (dt > 0.0) self.velocity.omega = normalize_angle(heading_ - heading_before) / dt;
  return true;
}

}  // namespace hanav::plugins
