// Base kinematics shared by the drivers (sim_base, pepper) and tools/fake_pepper: finite checks,
// the exact pose reached under a constant body twist, and limiting a command to a base's velocity and
// acceleration limits. One definition, so that the simulated base, the Pepper driver's clamps and
// the fake Pepper agree.
//
//   Pose2D next = hanav::sdk::integrate_twist(pose, {0.3, 0.0, 0.5}, 0.02);
//   const hanav::sdk::PlanarLimits pepper{0.55, 2.0, 0.55, 3.0};  // speed, turn rate, their accelerations
//   velocity = hanav::sdk::approach_twist(velocity, command, pepper, dt);
//
// Hot-path safe: no allocation, no throw (ABI 1.3; inline, so a plugin owns its copy).
#pragma once

#include <algorithm>
#include <cmath>

#include "hanav/types.hpp"

namespace hanav::sdk {

// True when every component is finite (a NaN or infinite command or pose is refused, not used).
inline bool finite(const Pose2D& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }
inline bool finite(const Twist2D& t) { return std::isfinite(t.vx) && std::isfinite(t.vy) && std::isfinite(t.omega); }

// sin(h) / h, accurate near 0 (Taylor series: 1 - h^2/6 + h^4/120, error below 1e-20 for |h| < 1e-4).
inline double sinc(double h) {
  if (std::abs(h) < 1e-4) {
    const double h2 = h * h;
    return 1.0 - h2 / 6.0 + h2 * h2 / 120.0;
  }
  return std::sin(h) / h;
}

// The pose reached from `pose` after moving with the body-frame twist `twist` for `dt` seconds
// (exact for a constant twist: a straight line when omega = 0, an arc otherwise).
inline Pose2D integrate_twist(const Pose2D& pose, const Twist2D& twist, double dt) {
  // A constant body twist moves along a circular arc (or a line when omega = 0). Its chord has
  // length |v| * dt * sin(h) / h with h = omega * dt / 2 and points at heading theta + h, i.e. the
  // body-frame displacement is rotated by theta + h and scaled by sinc(h): the closed form of
  // x' = x + (vx (sin th' - sin th) + vy (cos th' - cos th)) / omega, and likewise for y
  // (e.g. Siegwart, Nourbakhsh, Scaramuzza, "Introduction to Autonomous Mobile Robots", 2nd ed.,
  // §5.2.4), written so that it stays accurate as omega -> 0.
  const double h = 0.5 * twist.omega * dt;
  const double scale = dt * sinc(h);
  const double c = std::cos(pose.theta + h);
  const double s = std::sin(pose.theta + h);
  Pose2D out;
  out.x = pose.x + scale * (c * twist.vx - s * twist.vy);
  out.y = pose.y + scale * (s * twist.vx + c * twist.vy);
  out.theta = normalize_angle(pose.theta + twist.omega * dt);
  return out;
}

// `value` moved toward `target` by at most `max_change`.
inline double approach(double value, double target, double max_change) {
  return value + std::clamp(target - value, -max_change, max_change);
}

// An omnidirectional base's limits as NAOqi's move config states them (ecosystem.md §5.1): the
// planar speed |(vx, vy)| and its change, the turn rate and its change.
struct PlanarLimits {
  double max_speed = 0.55;     // m/s, MaxVelXY
  double max_turn_rate = 2.0;  // rad/s, MaxVelTheta
  double max_accel = 0.55;     // m/s^2, MaxAccXY
  double max_turn_accel = 3.0; // rad/s^2, MaxAccTheta
};

// `command` with its planar speed clamped to max_speed (direction kept) and its turn rate to
// max_turn_rate. A non-finite command gives zero.
inline Twist2D clamp_twist(const Twist2D& command, const PlanarLimits& limits) {
  if (!std::isfinite(command.vx) || !std::isfinite(command.vy) || !std::isfinite(command.omega)) return {};
  Twist2D out = command;
  const double speed = std::hypot(out.vx, out.vy);
  if (speed > limits.max_speed && speed > 0.0) {
    out.vx *= limits.max_speed / speed;
    out.vy *= limits.max_speed / speed;
  }
  out.omega = std::clamp(out.omega, -limits.max_turn_rate, limits.max_turn_rate);
  return out;
}

// The twist after `dt` seconds of moving from `current` toward clamp_twist(`target`): the planar
// velocity vector changes by at most max_accel * dt (along the difference, so the path of the
// velocity is straight), the turn rate by at most max_turn_accel * dt.
inline Twist2D approach_twist(const Twist2D& current, const Twist2D& target, const PlanarLimits& limits, double dt) {
  const Twist2D goal = clamp_twist(target, limits);
  if (!(dt > 0.0) || !std::isfinite(dt)) return current;
  Twist2D out = current;
  const double dx = goal.vx - current.vx;
  const double dy = goal.vy - current.vy;
  const double change = std::hypot(dx, dy);
  const double allowed = limits.max_accel * dt;
  const double f = change > allowed ? allowed / change : 1.0;
  out.vx = current.vx + f * dx;
  out.vy = current.vy + f * dy;
  out.omega = approach(current.omega, goal.omega, limits.max_turn_accel * dt);
  return out;
}

}  // namespace hanav::sdk
