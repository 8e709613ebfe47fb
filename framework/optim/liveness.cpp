#include "framework/optim/liveness.hpp"

#include <fmt/format.h>

#include <cmath>

namespace hanav::framework::optim {

namespace {

int sign(double x, double eps) { return x > eps ? 1 : (x < -eps ? -1 : 0); }

}  // namespace

void LivenessMonitor::configure(const LivenessSettings& settings, const RobotLimits& robot) {
  settings_ = settings;
  robot_ = robot;
  reset();
}

void LivenessMonitor::reset() {
  started_ = false;
  commands_.clear();
}

Status LivenessMonitor::oscillation(double time) const {
  // Judged once half of the window is observed (the oldest kept command is that old).
  if (commands_.empty() || time - commands_.front().t < 0.5 * settings_.oscillation_window_s) return Status::ok();
  double v = 0.0, omega = 0.0;
  int v_changes = 0, omega_changes = 0;
  int last_v = 0, last_omega = 0;
  for (const Sample& s : commands_) {
    v += s.v;
    omega += s.omega;
    // Signs of commands that are not numerically zero; a change is a flip between + and -.
    const int sv = sign(s.v, 1e-6), so = sign(s.omega, 1e-6);
    if (sv != 0) {
      if (last_v != 0 && sv != last_v) ++v_changes;
      last_v = sv;
    }
    if (so != 0) {
      if (last_omega != 0 && so != last_omega) ++omega_changes;
      last_omega = so;
    }
  }
  const double n = static_cast<double>(commands_.size());
  v /= n;
  omega /= n;
  const int changes = std::max(v_changes, omega_changes);
  if (std::abs(v) < settings_.oscillation_v_eps && std::abs(omega) < settings_.oscillation_omega_eps &&
      changes >= settings_.oscillation_sign_changes) {
    return {StatusCode::kOscillating,
            fmt::format("oscillating: over the last {:.1f} s the commands changed sign {} times (speed) and {} times "
                        "(turn) with mean {:.3f} / {:.3f} of the limits",
                        time - commands_.front().t, v_changes, omega_changes, v, omega)};
  }
  return Status::ok();
}

Status LivenessMonitor::observe(double time, const Pose2D& goal, double remaining_m, const Twist2D& command,
                                bool reason_to_wait) {
  if (!settings_.enabled) return Status::ok();
  if (!started_ || planar_norm(goal.x - goal_.x, goal.y - goal_.y) > 1e-6 ||
      std::abs(normalize_angle(goal.theta - goal_.theta)) > 1e-6) {
    started_ = true;
    goal_ = goal;
    best_remaining_ = remaining_m;
    last_progress_time_ = time;
    commands_.clear();
  }
  if (reason_to_wait || best_remaining_ - remaining_m >= settings_.progress_distance) {
    best_remaining_ = std::min(best_remaining_, remaining_m);
    last_progress_time_ = time;
  }
  const double v_limit = command.vx >= 0.0 ? robot_.max_vel_x : robot_.max_vel_x_backwards;
  commands_.push_back({time, v_limit > 0.0 ? command.vx / v_limit : 0.0,
                       robot_.max_vel_theta > 0.0 ? command.omega / robot_.max_vel_theta : 0.0});
  while (!commands_.empty() && commands_.front().t < time - settings_.oscillation_window_s) commands_.pop_front();

  Status status = Status::ok();
  if (time - last_progress_time_ >= settings_.stall_timeout_s) {
    status = {StatusCode::kStalled,
              fmt::format("stalled: the remaining path ({:.2f} m) has not shrunk by {:.2f} m for {:.1f} s and no human "
                          "is within {:.1f} m",
                          remaining_m, settings_.progress_distance, time - last_progress_time_, settings_.wait_distance)};
  } else if (!reason_to_wait) {
    status = oscillation(time);
  }
  if (!status) reset();
  return status;
}

}  // namespace hanav::framework::optim
