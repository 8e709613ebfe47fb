#include "scripted_human.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace hanav::plugins {

namespace {

bool finite(const Point2D& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// A goal closer than this to the last waypoint is that waypoint (not a second target).
constexpr double kSamePoint = 1e-9;

}  // namespace

ParamSchema ScriptedHuman::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::boolean("loop", false)
                 .doc("after the last point walk back to the first waypoint and round again (never finishes)"));
  return schema;
}

Status ScriptedHuman::configure(const Params& params, PluginHost& /*host*/) {
  loop_configured_ = params.boolean("loop");
  return Status::ok();
}

Status ScriptedHuman::reset(const HumanAgent& agent, std::uint64_t /*seed*/) {
  const std::string who = "scripted: human " + std::to_string(agent.id);
  if (!finite(Point2D{agent.start.x, agent.start.y}) || !std::isfinite(agent.start.theta))
    return Status::invalid(who + " has a start pose that is not finite");
  if (agent.waypoints.empty() && !agent.goal)
    return Status::invalid(who + " has neither waypoints nor a goal to walk to");
  if (!std::isfinite(agent.speed) || agent.speed <= 0.0)
    return Status::invalid(who + " needs a speed > 0 m/s (got " + std::to_string(agent.speed) + ")");

  route_.clear();
  for (std::size_t i = 0; i < agent.waypoints.size(); ++i) {
    if (!finite(agent.waypoints[i])) return Status::invalid(who + ": waypoint " + std::to_string(i) + " is not finite");
    route_.push_back(agent.waypoints[i]);
  }
  if (agent.goal) {
    const Point2D goal{agent.goal->x, agent.goal->y};
    if (!finite(goal)) return Status::invalid(who + ": the goal is not finite");
    if (route_.empty() || distance(route_.back(), goal) > kSamePoint) route_.push_back(goal);
  }

  pauses_.clear();
  for (std::size_t i = 0; i < agent.pauses.size(); ++i) {
    const HumanPause& p = agent.pauses[i];
    if (!std::isfinite(p.at) || !std::isfinite(p.duration) || p.at < 0.0 || p.duration < 0.0)
      return Status::invalid(who + ": pause " + std::to_string(i) + " needs finite at >= 0 s and duration >= 0 s");
    if (p.duration > 0.0) pauses_.push_back({p.at, p.at + p.duration});
  }
  std::sort(pauses_.begin(), pauses_.end(), [](const Interval& a, const Interval& b) { return a.begin < b.begin; });
  std::size_t merged = 0;
  for (std::size_t i = 0; i < pauses_.size(); ++i) {
    if (merged > 0 && pauses_[i].begin <= pauses_[merged - 1].end)
      pauses_[merged - 1].end = std::max(pauses_[merged - 1].end, pauses_[i].end);
    else
      pauses_[merged++] = pauses_[i];
  }
  pauses_.resize(merged);

  cycle_length_ = 0.0;
  for (std::size_t i = 0; i < route_.size(); ++i) cycle_length_ += distance(route_[i], route_[(i + 1) % route_.size()]);
  loop_ = loop_configured_ && cycle_length_ > 0.0;
  next_ = 0;
  speed_ = agent.speed;
  position_ = {agent.start.x, agent.start.y};
  heading_ = normalize_angle(agent.start.theta);
  finished_ = false;
  reset_done_ = true;
  return Status::ok();
}

double ScriptedHuman::paused_time(double t0, double t1) const {
  double total = 0.0;
  for (const Interval& p : pauses_) total += std::max(0.0, std::min(t1, p.end) - std::max(t0, p.begin));
  return total;
}

bool ScriptedHuman::paused_at(double t) const {
  for (const Interval& p : pauses_)
    if (p.begin <= t && t < p.end) return true;
  return false;
}

void ScriptedHuman::arrive() {
  if (next_ + 1 < route_.size()) {
    ++next_;
  } else if (loop_) {
    next_ = 0;
  } else {
    finished_ = true;
  }
}

void ScriptedHuman::advance(double length) {
  double remaining = length;
  while (remaining > 0.0 && !finished_) {
    const Point2D target = route_[next_];
    const double dx = target.x - position_.x;
    const double dy = target.y - position_.y;
    const double d = planar_norm(dx, dy);
    if (d > 0.0) heading_ = std::atan2(dy, dx);
    if (d > remaining) {
      position_.x += dx * (remaining / d);
      position_.y += dy * (remaining / d);
      return;
    }
    position_ = target;
    remaining -= d;
    const bool at_first = next_ == 0;
    arrive();
    if (loop_ && at_first) {
      // From route_[0] a whole cycle comes back to route_[0]: skip whole cycles (bounds the loop).
      remaining = std::fmod(remaining, cycle_length_);
    }
  }
}

bool ScriptedHuman::step(const HumanWorldView& world, double dt, HumanTrack& self) {
  if (!reset_done_ || !std::isfinite(dt) || dt < 0.0 || !std::isfinite(world.time)) return false;
  const double t0 = world.time;
  const double t1 = t0 + dt;
  const double heading_before = heading_;
  const double moving_time = std::max(0.0, dt - paused_time(t0, t1));
  if (!finished_ && moving_time > 0.0) advance(speed_ * moving_time);

  self.pose = {position_.x, position_.y, heading_};
  self.velocity = Twist2D{};
  if (!finished_ && !paused_at(t1)) {
    const Point2D target = route_[next_];
    const double dx = target.x - position_.x;
    const double dy = target.y - position_.y;
    const double d = planar_norm(dx, dy);
    if (d > 0.0) {
      self.velocity.vx = speed_ * dx / d;
      self.velocity.vy = speed_ * dy / d;
    }
  }
  if (dt > 0.0) self.velocity.omega = normalize_angle(heading_ - heading_before) / dt;
  return true;
}

}  // namespace hanav::plugins
