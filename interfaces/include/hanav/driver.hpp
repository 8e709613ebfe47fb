// kind `driver`: the robot base (simulated `sim_base`, or real, e.g. `pepper`).
//
// What it is for: sends velocity commands and reads odometry. A driver enforces its own watchdog:
// when no command arrives for its timeout it stops the base.
// Lifecycle: configure -> reset(initial state) -> {read_state, send, step}* -> stop.
// `send`, `read_state` and `step` are hot: no allocation, no throw, no logging. `stop` must always
// succeed in bringing the base to a zero-velocity command.
// Health: `send` returns a non-ok status when the base is not doing what it is told (a watchdog
// stop, stale odometry, a suspected safety reflex) and `read_state` false when odometry is stale;
// `hanav live` publishes both (CycleOutput::driver). Threading: the host calls every method from one
// thread; a driver may run its own watchdog thread and must then guard its state against it.
#pragma once

#include "hanav/plugin.hpp"

namespace hanav {

class Driver : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kDriver;
  [[nodiscard]] PluginKind kind() const final { return kKind; }

  // Cold. Simulated drivers place the robot; live drivers may return kNotImplemented.
  virtual Status reset(const RobotState& initial) = 0;
  // Body-frame velocity command at host time `now` (s).
  virtual Status send(const Twist2D& command, double now) = 0;
  // Latest odometry; false when none is available (e.g. the robot stopped reporting).
  virtual bool read_state(RobotState& state) = 0;
  // Simulated drivers integrate the base over `dt` (s); live drivers ignore it.
  virtual void step(double dt) = 0;
  // Safe state: zero velocity.
  virtual void stop() = 0;
};

}  // namespace hanav
