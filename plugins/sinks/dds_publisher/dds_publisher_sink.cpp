#include "dds_publisher_sink.hpp"

#include <cmath>
#include <string>

#include "ros_conversions.hpp"

namespace hanav::plugins {

namespace {
constexpr std::int32_t kLineStrip = 4;  // visualization_msgs/Marker constants
constexpr std::int32_t kAdd = 0;
constexpr std::int32_t kDeleteAll = 3;

// The idlc structs hold `char*`; the serialiser only reads them.
char* text(std::string& s) { return s.data(); }
}  // namespace

ParamSchema DdsPublisherSink::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::integer("domain", 0)
                 .range(0, static_cast<double>(dds::kMaxDomainId))
                 .doc("DDS domain id (ROS_DOMAIN_ID; ROS 2's default is 0)"));
  schema.add(ParamSpec::string("config", "")
                 .doc("Cyclone DDS configuration (XML text or a file:// URI); empty: loopback only (configs/dds/loopback.xml)"));
  schema.add(ParamSpec::string("frame_id", "map").doc("frame of every stamped message"));
  schema.add(ParamSpec::string("cmd_vel_topic", "rt/cmd_vel").doc("geometry_msgs/Twist; empty: off"));
  schema.add(ParamSpec::string("local_plan_topic", "rt/hanav/local_plan").doc("nav_msgs/Path; empty: off"));
  schema.add(ParamSpec::string("global_plan_topic", "rt/hanav/global_plan").doc("nav_msgs/Path; empty: off"));
  schema.add(ParamSpec::string("human_plans_topic", "rt/hanav/human_plans")
                 .doc("visualization_msgs/MarkerArray of the humans' planned / predicted trajectories; empty: off"));
  schema.add(ParamSpec::string("status_topic", "rt/hanav/status").doc("hanav_msgs/PlannerStatus; empty: off"));
  schema.add(ParamSpec::boolean("reliable", true).doc("RELIABLE (ROS 2 default) or BEST_EFFORT"));
  schema.add(ParamSpec::integer("depth", 10).range(1, 1000).doc("KEEP_LAST history depth (ROS 2 default 10)"));
  schema.add(ParamSpec::real("colour_span_s", 5.0)
                 .unit("s")
                 .range(0.01, 1000.0)
                 .doc("human plans: a vertex planned this far ahead gets the last colour of the time scale"));
  schema.add(ParamSpec::real("line_width", 0.05).unit("m").range(0.001, 10.0).doc("human plans: line width"));
  return schema;
}

Status DdsPublisherSink::configure(const Params& params, PluginHost& host) {
  instance_ = std::string(host.instance_name());
  const auto fail = [&](const Status& s) { return Status(s.code(), instance_ + ": " + s.message()); };
  const std::int64_t domain = params.integer("domain");
  if (domain < 0 || domain > dds::kMaxDomainId) {
    return Status::invalid(instance_ + ": domain must be in 0.." + std::to_string(dds::kMaxDomainId));
  }
  const std::int64_t depth = params.integer("depth");
  if (depth < 1 || depth > 1000) return Status::invalid(instance_ + ": depth must be in 1..1000");
  colour_span_s_ = params.real("colour_span_s");
  line_width_ = params.real("line_width");
  if (!(colour_span_s_ > 0.0) || !std::isfinite(colour_span_s_) || !(line_width_ > 0.0) || !std::isfinite(line_width_)) {
    return Status::invalid(instance_ + ": colour_span_s and line_width must be finite and > 0");
  }
  frame_id_ = params.string("frame_id");
  const std::string config = params.string("config");
  if (Status s = participant_.open(static_cast<std::uint32_t>(domain), config.empty() ? dds::kLoopbackConfig : config);
      !s) {
    return fail(s);
  }
  const dds::QosProfile qos{params.boolean("reliable"), static_cast<std::int32_t>(depth), false};
  const auto open = [&](auto& writer, const char* key) -> Status {
    const std::string topic = params.string(key);
    if (topic.empty()) return Status::ok();
    Status s = writer.open(participant_, topic, qos);
    return s ? s : Status(s.code(), instance_ + ": " + key + " '" + topic + "': " + s.message());
  };
  for (Status s : {open(cmd_vel_, "cmd_vel_topic"), open(local_plan_, "local_plan_topic"),
                   open(global_plan_, "global_plan_topic"), open(human_plans_, "human_plans_topic"),
                   open(status_, "status_topic")}) {
    if (!s) return s;
  }
  return Status::ok();
}

void DdsPublisherSink::count(const Status& s, Status& first_failure) {
  if (s) return;
  ++failed_writes_;
  if (first_failure) first_failure = Status(s.code(), instance_ + ": " + s.message());
}

namespace {
const Pose2D& pose_of(const Pose2D& p) { return p; }
const Pose2D& pose_of(const TimedPose& p) { return p.pose; }
double offset_of(const Pose2D&) { return 0.0; }
double offset_of(const TimedPose& p) { return p.t; }
}  // namespace

// A Path of `poses` (a global path, or a band whose pose i is stamped time + t_i) into `msg`,
// backed by `store`.
template <class Poses>
void DdsPublisherSink::fill_path(const Poses* poses, double time, std::vector<geometry_msgs_msg_dds__PoseStamped_>& store,
                                 nav_msgs_msg_dds__Path_& msg) {
  msg.header_.stamp_ = ros::to_time(time);
  msg.header_.frame_id_ = text(frame_id_);
  store.clear();
  if (poses != nullptr) {
    for (const auto& p : *poses) {
      geometry_msgs_msg_dds__PoseStamped_ pose{};
      pose.header_.stamp_ = ros::to_time(time + offset_of(p));
      pose.header_.frame_id_ = text(frame_id_);
      pose.pose_ = ros::to_pose(pose_of(p));
      store.push_back(pose);
    }
  }
  msg.poses_._buffer = store.data();
  msg.poses_._length = msg.poses_._maximum = static_cast<std::uint32_t>(store.size());
  msg.poses_._release = false;
}

void DdsPublisherSink::fill_human_plans(const CycleOutput& cycle) {
  const std::size_t n = cycle.human_trajectories.size();
  markers_.assign(n + 1, visualization_msgs_msg_dds__Marker_{});
  if (marker_points_.size() < n) marker_points_.resize(n);
  if (marker_colours_.size() < n) marker_colours_.resize(n);
  for (std::size_t m = 0; m <= n; ++m) {
    visualization_msgs_msg_dds__Marker_& marker = markers_[m];
    marker.header_.stamp_ = ros::to_time(cycle.time);
    marker.header_.frame_id_ = text(frame_id_);
    marker.ns_ = text(ns_);
    marker.texture_resource_ = marker.text_ = marker.mesh_resource_ = text(empty_);
    marker.texture_.header_.frame_id_ = marker.texture_.format_ = marker.mesh_file_.filename_ = text(empty_);
    marker.pose_.orientation_.w_ = 1.0;
    if (m == 0) {  // clears the previous cycle's lines (RViz: DELETEALL in this namespace)
      marker.action_ = kDeleteAll;
      continue;
    }
    const HumanPrediction& human = cycle.human_trajectories[m - 1];
    std::vector<geometry_msgs_msg_dds__Point_>& points = marker_points_[m - 1];
    std::vector<std_msgs_msg_dds__ColorRGBA_>& colours = marker_colours_[m - 1];
    points.clear();
    colours.clear();
    for (const TimedPose& p : human.path) {
      points.push_back({p.pose.x, p.pose.y, 0.0});
      colours.push_back(ros::time_colour(p.t, colour_span_s_));
    }
    marker.id_ = human.human_id;
    marker.type_ = kLineStrip;
    marker.action_ = kAdd;
    marker.scale_.x_ = line_width_;
    marker.color_ = {1.0f, 1.0f, 1.0f, 1.0f};
    marker.points_._buffer = points.data();
    marker.points_._length = marker.points_._maximum = static_cast<std::uint32_t>(points.size());
    marker.colors_._buffer = colours.data();
    marker.colors_._length = marker.colors_._maximum = static_cast<std::uint32_t>(colours.size());
  }
}

Status DdsPublisherSink::consume(const CycleOutput& cycle) {
  if (!participant_.is_open()) return {StatusCode::kFailedPrecondition, instance_ + ": consume before configure"};
  Status first_failure;
  if (cmd_vel_.is_open()) count(cmd_vel_.write(ros::to_twist(cycle.command)), first_failure);
  if (local_plan_.is_open()) {
    nav_msgs_msg_dds__Path_ msg{};
    fill_path(cycle.robot_trajectory, cycle.time, local_poses_, msg);
    count(local_plan_.write(msg), first_failure);
  }
  if (global_plan_.is_open()) {
    nav_msgs_msg_dds__Path_ msg{};
    fill_path(cycle.global_path, cycle.time, global_poses_, msg);
    count(global_plan_.write(msg), first_failure);
  }
  if (human_plans_.is_open()) {
    fill_human_plans(cycle);
    visualization_msgs_msg_dds__MarkerArray_ msg{};
    msg.markers_._buffer = markers_.data();
    msg.markers_._length = msg.markers_._maximum = static_cast<std::uint32_t>(markers_.size());
    count(human_plans_.write(msg), first_failure);
  }
  if (status_.is_open()) {
    hanav_msgs_msg_dds__PlannerStatus_ msg{};
    msg.header_.stamp_ = ros::to_time(cycle.time);
    msg.header_.frame_id_ = text(frame_id_);
    mode_text_ = to_string(cycle.mode);
    status_text_ = to_string(cycle.status.code());
    message_text_ = cycle.status ? std::string(cycle.mode_reason) : cycle.status.message();
    msg.mode_ = text(mode_text_);
    msg.status_ = text(status_text_);
    msg.message_ = text(message_text_);
    banded_.assign(cycle.banded_humans.begin(), cycle.banded_humans.end());
    msg.banded_human_ids_._buffer = banded_.data();
    msg.banded_human_ids_._length = msg.banded_human_ids_._maximum = static_cast<std::uint32_t>(banded_.size());
    msg.solver_iterations_ = -1;  // not in CycleOutput yet
    msg.cycle_time_ms_ = cycle.solve_time_ms;
    msg.overruns_ = 0;
    count(status_.write(msg), first_failure);
  }
  ++cycles_;
  return first_failure;
}

}  // namespace hanav::plugins
