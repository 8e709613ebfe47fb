#include "dds_goal_source.hpp"

#include <cmath>

#include "common/dds_source.hpp"
#include "hanav/dds/ros_conversions.hpp"

namespace hanav::plugins {

ParamSchema DdsGoalSource::schema() {
  ParamSchema schema;
  sources::add_connection_params(schema, "rt/goal_pose", true);
  schema.add(ParamSpec::string("frame_id", "map").doc("goals in another frame are refused"));
  sources::add_stamp_params(schema);
  return schema;
}

Status DdsGoalSource::configure(const Params& params, PluginHost& host) {
  instance_ = std::string(host.instance_name());
  frame_id_ = params.string("frame_id");
  if (Status s = stamps_.configure(params, instance_); !s) return s;
  return sources::open_connection(params, instance_, participant_, reader_);
}

Status DdsGoalSource::poll(double /*now*/, WorldSnapshot& world) {
  if (!reader_.is_open()) return {StatusCode::kFailedPrecondition, instance_ + ": poll before configure"};
  std::int64_t refused = 0;
  const char* why = "";
  reader_.take_all([&](const geometry_msgs_msg_dds__PoseStamped_& msg) {
    const auto& p = msg.pose_.position_;
    const double yaw = dds::yaw_of(msg.pose_.orientation_);  // roll and pitch are ignored
    if (msg.header_.frame_id_ == nullptr || frame_id_ != msg.header_.frame_id_) {
      why = "a goal in another frame";
    } else if (!std::isfinite(p.x_) || !std::isfinite(p.y_)) {
      why = "a goal position that is not finite";
    } else if (!std::isfinite(yaw)) {
      why = "an orientation that is not a finite non-zero quaternion";
    } else if (const char* stamp = stamps_.problem(msg.header_.stamp_); stamp != nullptr) {
      why = stamp;
    } else {
      goal_ = Pose2D{p.x_, p.y_, yaw};
      ++accepted_;
      return;
    }
    ++refused;
  });
  rejected_ += refused;
  if (goal_) world.goal = goal_;
  if (refused > 0) {
    return Status::invalid(instance_ + ": refused " + std::to_string(refused) + " goal sample(s) (" +
                           std::to_string(rejected_) + " in all), the last for " + why + " (frame_id must be '" +
                           frame_id_ + "')");
  }
  return Status::ok();
}

}  // namespace hanav::plugins
