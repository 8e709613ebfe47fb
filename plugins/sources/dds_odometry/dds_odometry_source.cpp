#include "dds_odometry_source.hpp"

#include <cmath>
#include <cstdio>

#include "common/dds_source.hpp"
#include "hanav/dds/ros_conversions.hpp"

namespace hanav::plugins {

ParamSchema DdsOdometrySource::schema() {
  ParamSchema schema;
  sources::add_connection_params(schema, "rt/odom", true);
  schema.add(ParamSpec::string("frame_id", "odom").doc("samples whose header is in another frame are refused"));
  schema.add(ParamSpec::real("origin_x", 0.0).unit("m").doc("x of the odometry frame's origin in the map frame"));
  schema.add(ParamSpec::real("origin_y", 0.0).unit("m").doc("y of the odometry frame's origin in the map frame"));
  schema.add(ParamSpec::real("origin_yaw", 0.0).unit("rad").doc("heading of the odometry frame in the map frame"));
  schema.add(ParamSpec::real("stale_after_s", 0.5)
                 .unit("s")
                 .range(0.0, 60.0)
                 .doc("no valid sample for this long (> 0): the robot is left unchanged (kDeadlineExceeded)"));
  schema.add(ParamSpec::real("max_speed", 5.0).unit("m/s").range(0.0, 100.0).doc("faster samples (planar) are refused"));
  schema.add(ParamSpec::real("max_turn_rate", 10.0)
                 .unit("rad/s")
                 .range(0.0, 100.0)
                 .doc("samples turning faster are refused"));
  sources::add_stamp_params(schema);
  return schema;
}

Status DdsOdometrySource::configure(const Params& params, PluginHost& host) {
  instance_ = std::string(host.instance_name());
  frame_id_ = params.string("frame_id");
  origin_ = {params.real("origin_x"), params.real("origin_y"), params.real("origin_yaw")};
  if (!std::isfinite(origin_.x) || !std::isfinite(origin_.y) || !std::isfinite(origin_.theta)) {
    return Status::invalid(instance_ + ": origin_x, origin_y and origin_yaw must be finite");
  }
  origin_cos_ = std::cos(origin_.theta);
  origin_sin_ = std::sin(origin_.theta);
  stale_after_s_ = params.real("stale_after_s");
  if (!(stale_after_s_ > 0.0 && stale_after_s_ <= 60.0)) {
    return Status::invalid(instance_ + ": stale_after_s must be in (0, 60]");
  }
  max_speed_ = params.real("max_speed");
  max_turn_rate_ = params.real("max_turn_rate");
  if (!(max_speed_ >= 0.0 && max_speed_ <= 100.0) || !(max_turn_rate_ >= 0.0 && max_turn_rate_ <= 100.0)) {
    return Status::invalid(instance_ + ": max_speed and max_turn_rate must be in [0, 100]");
  }
  if (Status s = stamps_.configure(params, instance_); !s) return s;
  return sources::open_connection(params, instance_, participant_, reader_);
}

const char* DdsOdometrySource::check(const nav_msgs_msg_dds__Odometry_& msg, RobotState& out) const {
  const auto& p = msg.pose_.pose_.position_;
  const auto& v = msg.twist_.twist_;
  const double yaw = dds::yaw_of(msg.pose_.pose_.orientation_);  // roll and pitch are ignored
  if (msg.header_.frame_id_ == nullptr || frame_id_ != msg.header_.frame_id_) return "a sample in another frame";
  if (!std::isfinite(p.x_) || !std::isfinite(p.y_)) return "a position that is not finite";
  if (!std::isfinite(yaw)) return "an orientation that is not a finite non-zero quaternion";
  if (!std::isfinite(v.linear_.x_) || !std::isfinite(v.linear_.y_) || !std::isfinite(v.angular_.z_)) {
    return "a velocity that is not finite";
  }
  if (!(planar_norm(v.linear_.x_, v.linear_.y_) <= max_speed_)) return "a speed above max_speed";
  if (!(std::fabs(v.angular_.z_) <= max_turn_rate_)) return "a turn rate above max_turn_rate";
  // origin ∘ p: rotate the odometry position into the map frame, then shift by the origin.
  out.pose.x = origin_.x + origin_cos_ * p.x_ - origin_sin_ * p.y_;
  out.pose.y = origin_.y + origin_sin_ * p.x_ + origin_cos_ * p.y_;
  out.pose.theta = normalize_angle(origin_.theta + yaw);
  // Odometry's twist is in child_frame_id (the body), as RobotState's: copied, not rotated.
  out.velocity = {v.linear_.x_, v.linear_.y_, v.angular_.z_};
  return nullptr;
}

Status DdsOdometrySource::poll(double now, WorldSnapshot& world) {
  if (!reader_.is_open()) return {StatusCode::kFailedPrecondition, instance_ + ": poll before configure"};
  std::int64_t refused = 0;
  const char* why = "";
  reader_.take_all([&](const nav_msgs_msg_dds__Odometry_& msg, const dds_sample_info_t& info) {
    RobotState state;
    const char* reason = check(msg, state);
    if (reason == nullptr) reason = stamps_.problem(msg.header_.stamp_);
    if (reason == nullptr && !writers_.accept(info.publication_handle, now, stale_after_s_)) {
      reason = "a second publisher on the topic (the first one is followed while it talks)";
    }
    if (reason != nullptr) {
      why = reason;
      ++refused;
      return;
    }
    latest_ = state;
    received_at_ = now;
    received_ = true;
    ++accepted_;
  });
  rejected_ += refused;
  // Messages are built only when something is wrong (a healthy poll does not allocate).
  const auto refusals = [&] {
    return "refused " + std::to_string(refused) + " odometry sample(s), the last for " + why + " (frame_id must be '" +
           frame_id_ + "')";
  };
  if (!received_) {
    return {StatusCode::kDeadlineExceeded,
            instance_ + ": no odometry yet" + (refused > 0 ? "; " + refusals() : std::string())};
  }
  const double age = now - received_at_;
  if (!(age >= 0.0 && age <= stale_after_s_)) {
    char when[64];
    if (age >= 0.0) {
      std::snprintf(when, sizeof when, "last %.3g s ago", age);
    } else if (age < 0.0) {
      std::snprintf(when, sizeof when, "the clock went back %.3g s before the last", -age);
    } else {
      std::snprintf(when, sizeof when, "now is not finite");
    }
    return {StatusCode::kDeadlineExceeded, instance_ + ": stale odometry (" + when + ")" +
                                               (refused > 0 ? "; " + refusals() : std::string())};
  }
  world.robot = latest_;
  world.robot.stamp = received_at_;
  if (refused > 0) return Status::invalid(instance_ + ": " + refusals());
  return Status::ok();
}

}  // namespace hanav::plugins
