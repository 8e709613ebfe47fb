// `dds_odometry` source: the robot's pose and velocity from a nav_msgs/Odometry topic (rt/odom: what
// a ROS 2 base or its EKF publishes), so a live hanav knows where the robot is and how it moves.
//
// `poll` takes every sample waiting and keeps the last valid one. A sample is refused, and counted,
// when its header's frame is not `frame_id`, its position is not finite, its orientation is not a
// finite non-zero quaternion, or its velocity is not finite, faster than `max_speed` (planar) or
// turning faster than `max_turn_rate`, when its stamp is further ahead of this machine's clock than
// max_future_s or older than max_age_s (zero: unstamped, accepted), or when it comes from a second
// publisher while the first one talks; a poll that refused samples returns kInvalidArgument naming
// how many (this poll and in all) and why (the last), and the accepted ones are used. The pose and
// the velocity: common/odometry.hpp (origin ∘ p; the twist as it is, body frame). The world's
// robot becomes them, stamped with the host time `now` of the poll that received the sample. When
// no valid sample has arrived for `stale_after_s` (or none yet), the world's robot is left as the
// caller gave it and `poll` returns kDeadlineExceeded ("stale odometry (last 0.8 s ago)", "no
// odometry yet"): the planner must not take an old pose for the current one. The age is `now`
// minus the `now` of the poll that received the sample: host time, simulated in `hanav run`; a
// clock going back is stale too.
#pragma once

#include <cstdint>
#include <string>

#include "common/odometry.hpp"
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
  dds::Participant participant_;
  dds::Reader<nav_msgs_msg_dds__Odometry_> reader_;
  sources::OdometryFilter filter_;
  std::string instance_;
  double stale_after_s_ = 0.5;
  RobotState latest_;  // map-frame pose, body-frame velocity, stamp = received_at_
  double received_at_ = 0.0;
  bool received_ = false;
  std::int64_t accepted_ = 0;
  std::int64_t rejected_ = 0;
};

}  // namespace hanav::plugins
