// `pepper` driver: a SoftBank Pepper through naoqi_driver2 over DDS (ecosystem.md §5).
//
// What it is for: `hanav live` drives a real Pepper (or tools/fake_pepper) with it. naoqi_driver2
// subscribes `/cmd_vel` (geometry_msgs/Twist) and calls ALMotion.move with it, and publishes
// `/naoqi_driver/odom` (nav_msgs/Odometry, frame `odom`, child `base_link`, 15 Hz). It has no
// command timeout: whatever was sent last keeps the robot moving. So this driver:
//
// - `send(cmd, now)`: the command, limited to the move-config limits it is configured with (planar
//   speed max_vel_xy, turn rate max_vel_theta) and to the accelerations max_acc_xy / max_acc_theta
//   from the last command sent (hanav::sdk::approach_twist over the time since that command, at
//   most plan_timeout_s), is written to `cmd_topic`. A non-finite command writes zero and returns
//   kInvalidArgument. Before the first odometry sample and when odometry is stale the command is
//   not sent: zero is, and send returns kDeadlineExceeded. When the commands have been non-zero for reflex_time_s while odometry says
//   the robot stands still, send returns kStalled "suspected safety-reflex stop" (Pepper's
//   external-collision avoidance stops a move when something enters its 0.4 m security zone,
//   ALMotion/MoveFailed; naoqi_driver2 does not report it) and counts it once per episode.
// - A watchdog thread (started by configure, joined by the destructor) checks every
//   watchdog_period_s: when no command was sent for plan_timeout_s (the planner stopped: a crash, a
//   hang, an overrun) or odometry is older than odom_timeout_s, it writes a zero twist, and again
//   every zero_repeat_s while that lasts. The next `send` resumes and returns kDeadlineExceeded
//   "watchdog: no command for … s, zero was sent; resumed" (once).
// - `read_state`: the latest odometry as a map-frame pose (the odometry pose composed with the
//   pose of the odometry frame in the map, origin_x/y/yaw: hanav has no localisation, so the map
//   frame is where odometry started unless told), body velocity, stamp = the message's stamp
//   (`hanav live` stamps it with its own clock). False before the first sample and when odometry
//   is stale. Samples are checked as the dds_odometry source checks them (common/odometry.hpp):
//   another frame, non-finite or zero-length values, faster than twice the limits, a stamp from
//   the future or the far past (max_future_s, max_age_s), or a second publisher while the first
//   talks: refused and counted, and the next healthy `send` returns kInvalidArgument "refused N
//   odometry sample(s) (M in all) since the last command, the last for …".
// - `stop()`: writes zero now (shutdown, faults); `reset` returns kNotImplemented (a real base
//   cannot be placed; simulations use sim_base); `step` does nothing.
//
// Threading: every method and the watchdog take one mutex; `send` and `read_state` do not allocate
// on their healthy path (Cyclone's write may; error messages are built). Times inside are the steady clock's, not `now` (the watchdog has no other).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "common/odometry.hpp"
#include "hanav/dds/dds.hpp"
#include "hanav/driver.hpp"
#include "hanav/params.hpp"
#include "hanav/sdk/kinematics.hpp"

namespace hanav::plugins {

class PepperDriver final : public Driver {
 public:
  using Clock = std::chrono::steady_clock;

  static ParamSchema schema();
  PepperDriver() = default;
  PepperDriver(const PepperDriver&) = delete;
  PepperDriver& operator=(const PepperDriver&) = delete;
  ~PepperDriver() override;

  Status configure(const Params& params, PluginHost& host) override;
  Status reset(const RobotState& initial) override;
  Status send(const Twist2D& command, double now) override;
  bool read_state(RobotState& state) override;
  void step(double /*dt*/) override {}
  void stop() override;

  // Counters (for tests and the status line).
  [[nodiscard]] std::int64_t watchdog_stops() const;
  [[nodiscard]] std::int64_t reflex_suspicions() const;
  [[nodiscard]] std::int64_t rejected_odometry() const;
  [[nodiscard]] Twist2D last_sent() const;

 private:
  void watchdog_loop();
  // Takes the odometry waiting (mutex held).
  void drain_odometry(Clock::time_point now);
  [[nodiscard]] bool odometry_stale(Clock::time_point now) const;
  // kInvalidArgument naming the odometry refused since the last report, or ok (mutex held).
  Status refusals();
  void write(const Twist2D& twist);  // mutex held

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool quit_ = false;
  std::thread watchdog_;

  dds::Participant participant_;
  dds::Writer<geometry_msgs_msg_dds__Twist_> cmd_;
  dds::Reader<nav_msgs_msg_dds__Odometry_> odom_;
  std::string instance_ = "pepper";
  sources::OdometryFilter odometry_;
  sdk::PlanarLimits limits_;
  double plan_timeout_s_ = 0.5;
  double odom_timeout_s_ = 0.5;
  double watchdog_period_s_ = 0.05;
  double zero_repeat_s_ = 1.0;
  double reflex_time_s_ = 1.0;
  double still_speed_ = 0.02;
  double still_turn_rate_ = 0.05;

  Clock::time_point configured_at_;
  Twist2D last_sent_;
  std::optional<Clock::time_point> last_send_;
  std::optional<Clock::time_point> last_zero_;  // watchdog's last zero while stale
  std::optional<Clock::time_point> moving_since_;  // commands non-zero and odometry still since
  bool reflex_reported_ = false;
  RobotState latest_;
  std::optional<Clock::time_point> odom_arrival_;
  std::int64_t watchdog_stops_ = 0;
  std::int64_t watchdog_stops_seen_ = 0;  // by send: the next send after a watchdog stop reports it
  std::int64_t reflex_suspicions_ = 0;
  std::int64_t rejected_odometry_ = 0;
  std::int64_t refused_since_send_ = 0;  // reported by the next send
  const char* last_refusal_ = "";
};

}  // namespace hanav::plugins
