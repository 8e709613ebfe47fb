#include "sim_base_driver.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hanav/sdk/kinematics.hpp"

namespace hanav::plugins {

using sdk::finite;

ParamSchema SimBaseDriver::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("command_timeout", 0.5)
                 .unit("s")
                 .range(1e-3, 1e6)
                 .doc("watchdog: when the last command is older than this the command becomes zero"));
  schema.add(ParamSpec::boolean("stop_immediately", false)
                 .doc("stop() zeroes the velocity at once instead of decelerating within the limits"));
  return schema;
}

Status SimBaseDriver::configure(const Params& params, PluginHost& host) {
  command_timeout_ = params.real("command_timeout");
  stop_immediately_ = params.boolean("stop_immediately");
  if (!std::isfinite(command_timeout_) || command_timeout_ <= 0.0)
    return Status::invalid("sim_base: command_timeout must be a finite number > 0 s");
  const RobotLimits& l = host.robot();
  const struct {
    const char* name;
    double value;
    bool positive;  // must be > 0 (otherwise >= 0)
  } checks[] = {
      {"max_vel_x", l.max_vel_x, false},         {"max_vel_x_backwards", l.max_vel_x_backwards, false},
      {"max_vel_y", l.max_vel_y, false},         {"max_vel_theta", l.max_vel_theta, false},
      {"acc_lim_x", l.acc_lim_x, true},          {"acc_lim_theta", l.acc_lim_theta, true},
      {"acc_lim_y", l.acc_lim_y, l.holonomic()},
  };
  std::string problems;
  for (const auto& c : checks) {
    if (!std::isfinite(c.value) || c.value < 0.0 || (c.positive && c.value == 0.0)) {
      problems += std::string(problems.empty() ? "" : "; ") + "robot limit " + c.name + " = " +
                  std::to_string(c.value) + " must be finite and " + (c.positive ? "> 0" : ">= 0");
      if (c.positive && std::string(c.name) == "acc_lim_y") problems += " (the robot is holonomic: max_vel_y > 0)";
    }
  }
  if (!problems.empty()) return Status::invalid("sim_base: " + problems);
  limits_ = l;
  configured_ = true;
  reset_done_ = false;
  return Status::ok();
}

Twist2D SimBaseDriver::clamp_to_limits(const Twist2D& twist) const {
  Twist2D out;
  out.vx = std::clamp(twist.vx, -limits_.max_vel_x_backwards, limits_.max_vel_x);
  out.vy = limits_.holonomic() ? std::clamp(twist.vy, -limits_.max_vel_y, limits_.max_vel_y) : 0.0;
  out.omega = std::clamp(twist.omega, -limits_.max_vel_theta, limits_.max_vel_theta);
  return out;
}

Status SimBaseDriver::reset(const RobotState& initial) {
  if (!configured_) return {StatusCode::kFailedPrecondition, "sim_base: reset before configure"};
  const Pose2D& p = initial.pose;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta) || !finite(initial.velocity) ||
      !std::isfinite(initial.stamp))
    return Status::invalid("sim_base: the initial robot state is not finite");
  state_.pose = {p.x, p.y, normalize_angle(p.theta)};
  state_.velocity = clamp_to_limits(initial.velocity);
  state_.stamp = initial.stamp;
  command_ = Twist2D{};
  last_command_time_ = initial.stamp;
  reset_done_ = true;
  return Status::ok();
}

Status SimBaseDriver::send(const Twist2D& command, double now) {
  if (!reset_done_) return {StatusCode::kFailedPrecondition, "sim_base: send before reset"};
  last_command_time_ = now;
  if (!finite(command) || !std::isfinite(now)) {
    command_ = Twist2D{};
    return Status::invalid("sim_base: non-finite command (stored as zero)");
  }
  command_ = clamp_to_limits(command);
  return Status::ok();
}

bool SimBaseDriver::read_state(RobotState& state) {
  if (!reset_done_) return false;
  state = state_;
  return true;
}

void SimBaseDriver::step(double dt) {
  if (!reset_done_ || !std::isfinite(dt) || dt <= 0.0) return;
  if (state_.stamp - last_command_time_ > command_timeout_) command_ = Twist2D{};
  Twist2D& v = state_.velocity;
  v.vx = sdk::approach(v.vx, command_.vx, limits_.acc_lim_x * dt);
  v.vy = limits_.holonomic() ? sdk::approach(v.vy, command_.vy, limits_.acc_lim_y * dt) : 0.0;
  v.omega = sdk::approach(v.omega, command_.omega, limits_.acc_lim_theta * dt);
  state_.pose = sdk::integrate_twist(state_.pose, v, dt);
  state_.stamp += dt;
}

void SimBaseDriver::stop() {
  command_ = Twist2D{};
  if (stop_immediately_) state_.velocity = Twist2D{};
}

}  // namespace hanav::plugins
