// `sim_base` driver: the simulated robot base (differential drive or holonomic).
//
// What it is for: the simulator moves the robot through this driver exactly as a real base would be
// moved by its driver: the planner `send`s body-frame velocity commands, the simulator calls
// `step(sim_dt)`, everyone reads odometry with `read_state`. Limits come from the robot profile
// (`host.robot()`); the base is holonomic when max_vel_y > 0, otherwise vy is always 0.
//
// - `send(cmd, now)`: stores the command clamped to the velocity limits
//   (vx in [-max_vel_x_backwards, max_vel_x], |vy| <= max_vel_y, |omega| <= max_vel_theta) and
//   remembers `now` for the watchdog. A non-finite command is refused and stored as zero.
// - `step(dt)`: the watchdog first: when the last `send` is older than `command_timeout` on the
//   base's own clock, the command becomes zero. Then each body velocity axis moves toward the
//   command by at most acc_lim_{x,y,theta} * dt, and the pose integrates that new body twist,
//   constant over dt, exactly (an arc; see `hanav::sdk::integrate_twist`). The clock advances by dt.
// - `stop()`: the command becomes zero; the base then decelerates within its acceleration limits
//   over the next steps (as a real base does), unless `stop_immediately`, which also zeroes the
//   velocity at once. A later `send` resumes.
// - `read_state`: pose (map frame), body velocity, stamp = the base's clock, which starts at the
//   stamp of the `reset` state and grows by each dt. False before the first `reset`.
//
// The hot methods (send, step, read_state, stop) do not allocate, throw or log, except that a
// refused non-finite command returns an error status (rare path).
#pragma once

#include "hanav/driver.hpp"
#include "hanav/params.hpp"

namespace hanav::plugins {

class SimBaseDriver final : public Driver {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status reset(const RobotState& initial) override;
  Status send(const Twist2D& command, double now) override;
  bool read_state(RobotState& state) override;
  void step(double dt) override;
  void stop() override;

  // The command currently applied (after clamping and the watchdog).
  [[nodiscard]] const Twist2D& command() const { return command_; }

 private:
  [[nodiscard]] Twist2D clamp_to_limits(const Twist2D& twist) const;

  RobotLimits limits_;
  double command_timeout_ = 0.5;
  bool stop_immediately_ = false;
  bool configured_ = false;

  RobotState state_;
  Twist2D command_;
  double last_command_time_ = 0.0;
  bool reset_done_ = false;
};

}  // namespace hanav::plugins
