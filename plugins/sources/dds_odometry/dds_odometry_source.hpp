// `dds_odometry` source: the robot's pose and velocity from a nav_msgs/Odometry topic (rt/odom: what
// a ROS 2 base or its EKF publishes), so a live hanav knows where the robot is and how it moves.
//
// `poll` takes every sample waiting and keeps the last valid one. A sample is refused, and counted,
// when its header's frame is not `frame_id`, its position is not finite, its orientation is not a
// finite non-zero quaternion, or its velocity is not finite, faster than `max_speed` (planar) or
// turning faster than `max_turn_rate`; a poll that refused samples returns kInvalidArgument naming
// how many and why (the last), and the accepted ones are used. child_frame_id is not checked.
// The pose is the odometry pose p (x, y, the quaternion's yaw; z, roll, pitch ignored) composed
// with `origin_x`, `origin_y`, `origin_yaw`, the pose of the odometry frame in the planner's map
// frame: origin ∘ p. The velocity is the message's twist as it is (linear.x, linear.y, angular.z):
// ROS's Odometry twist is in child_frame_id, the body, and so is hanav's RobotState velocity. The
// world's robot becomes that pose and velocity, stamped with the host time `now` of the poll that
// received the sample. When no valid sample has arrived for `stale_after_s` (or none yet), the
// world's robot is left as the caller gave it and `poll` returns kDeadlineExceeded ("stale
// odometry (last 0.8 s ago)", "no odometry yet"): the planner must not take an old pose for the
// current one. The age is `now` minus the `now` of the poll that received the sample: host time,
// simulated in `hanav run`; a clock going back is stale too.
// Stamps further ahead of this machine's clock than max_future_s or older than max_age_s are
// refused (zero: unstamped, accepted); with two publishers the first heard is followed while it talks.
#pragma once

#include <cstdint>
#include <string>

#include "common/dds_source.hpp"
#include "hanav/dds/dds.hpp"
#include "hanav/params.hpp"
#include "hanav/source.hpp"

namespace hanav::plugins {

class DdsOdometrySource final : public Source {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status poll(double now, WorldSnapshot& world) override;

  [[nodiscard]] std::int64_t accepted() const { return accepted_; }
  [[nodiscard]] std::int64_t rejected() const { return rejected_; }

 private:
  // Why `msg` is refused, or nullptr when it is valid (then its state in the map frame is in `out`).
  const char* check(const nav_msgs_msg_dds__Odometry_& msg, RobotState& out) const;

  dds::Participant participant_;
  dds::Reader<nav_msgs_msg_dds__Odometry_> reader_;
  sources::StampCheck stamps_;
  sources::WriterLock writers_;
  std::string frame_id_;
  std::string instance_;
  Pose2D origin_;
  double origin_cos_ = 1.0;
  double origin_sin_ = 0.0;
  double stale_after_s_ = 0.5;
  double max_speed_ = 5.0;
  double max_turn_rate_ = 10.0;
  RobotState latest_;  // map-frame pose, body-frame velocity, stamp = received_at_
  double received_at_ = 0.0;
  bool received_ = false;
  std::int64_t accepted_ = 0;
  std::int64_t rejected_ = 0;
};

}  // namespace hanav::plugins
