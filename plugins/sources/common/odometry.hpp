// nav_msgs/Odometry as hanav's RobotState: what the `dds_odometry` source and the `pepper` driver
// share - the parameters of the odometry frame, the checks of a sample (frame, finite values,
// speed limits, header stamp, one writer at a time) and the map pose.
//
// The pose is the odometry pose p (x, y, the quaternion's yaw; z, roll and pitch ignored) composed
// with the pose of the odometry frame in the planner's map frame, `origin_x`, `origin_y`,
// `origin_yaw`: origin ∘ p. The velocity is the message's twist as it is (linear.x, linear.y,
// angular.z): ROS's Odometry twist is in child_frame_id, the body, as RobotState's velocity.
// child_frame_id is not checked.
#pragma once

#include <cmath>
#include <string>

#include "common/dds_source.hpp"
#include "hanav/dds/ros_conversions.hpp"
#include "hanav/types.hpp"
#include "hanav/params.hpp"

namespace hanav::plugins::sources {

// Adds frame_id (default `frame_id`), origin_x, origin_y, origin_yaw and the stamp checks.
inline void add_odometry_params(ParamSchema& schema, const std::string& frame_id) {
  schema.add(ParamSpec::string("frame_id", frame_id).doc("odometry whose header is in another frame is refused"));
  schema.add(ParamSpec::real("origin_x", 0.0).unit("m").doc("x of the odometry frame's origin in the map frame"));
  schema.add(ParamSpec::real("origin_y", 0.0).unit("m").doc("y of the odometry frame's origin in the map frame"));
  schema.add(ParamSpec::real("origin_yaw", 0.0).unit("rad").doc("heading of the odometry frame in the map frame"));
  add_stamp_params(schema);
}

class OdometryFilter {
 public:
  // The parameters of add_odometry_params; a sample faster than `max_speed` (planar, m/s) or
  // turning faster than `max_turn_rate` (rad/s) is refused.
  Status configure(const Params& params, const std::string& instance, double max_speed, double max_turn_rate) {
    frame_id_ = params.string("frame_id");
    origin_ = {params.real("origin_x"), params.real("origin_y"), params.real("origin_yaw")};
    if (!std::isfinite(origin_.x) || !std::isfinite(origin_.y) || !std::isfinite(origin_.theta)) {
      return Status::invalid(instance + ": origin_x, origin_y and origin_yaw must be finite");
    }
    origin_cos_ = std::cos(origin_.theta);
    origin_sin_ = std::sin(origin_.theta);
    max_speed_ = max_speed;
    max_turn_rate_ = max_turn_rate;
    return stamps_.configure(params, instance);
  }

  // Why `msg`, written by `writer` and taken at host time `now` (s), is refused, or nullptr: then
  // `out` holds its map-frame pose and body-frame velocity (out.stamp is left alone). A second
  // writer is followed once the first has been silent for `stale_s`.
  const char* accept(const nav_msgs_msg_dds__Odometry_& msg, dds_instance_handle_t writer, double now, double stale_s,
                     RobotState& out) {
    const auto& p = msg.pose_.pose_.position_;
    const auto& v = msg.twist_.twist_;
    const double yaw = dds::yaw_of(msg.pose_.pose_.orientation_);  // roll and pitch are ignored
    if (msg.header_.frame_id_ == nullptr || frame_id_ != msg.header_.frame_id_) return "a sample in another frame";
    if (!std::isfinite(p.x_) || !std::isfinite(p.y_)) return "a position that is not finite";
    if (!std::isfinite(yaw)) return "an orientation that is not a finite non-zero quaternion";
    if (!std::isfinite(v.linear_.x_) || !std::isfinite(v.linear_.y_) || !std::isfinite(v.angular_.z_)) {
      return "a velocity that is not finite";
    }
    if (!(planar_norm(v.linear_.x_, v.linear_.y_) <= max_speed_)) return "a speed above the limit";
    if (!(std::fabs(v.angular_.z_) <= max_turn_rate_)) return "a turn rate above the limit";
    if (const char* why = stamps_.problem(msg.header_.stamp_); why != nullptr) return why;
    // Last: a refused sample must not take the lock.
    if (!writers_.accept(writer, now, stale_s)) {
      return "a second publisher on the topic (the first one is followed while it talks)";
    }
    // origin ∘ p: rotate the odometry position into the map frame, then shift by the origin.
    out.pose.x = origin_.x + origin_cos_ * p.x_ - origin_sin_ * p.y_;
    out.pose.y = origin_.y + origin_sin_ * p.x_ + origin_cos_ * p.y_;
    out.pose.theta = normalize_angle(origin_.theta + yaw);
    out.velocity = {v.linear_.x_, v.linear_.y_, v.angular_.z_};  // body frame: copied, not rotated
    return nullptr;
  }

  [[nodiscard]] const std::string& frame_id() const { return frame_id_; }

 private:
  StampCheck stamps_;
  WriterLock writers_;
  std::string frame_id_ = "odom";
  Pose2D origin_;
  double origin_cos_ = 1.0;
  double origin_sin_ = 0.0;
  double max_speed_ = 5.0;
  double max_turn_rate_ = 10.0;
};

}  // namespace hanav::plugins::sources
