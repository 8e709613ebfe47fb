#include "dds_publisher_sink.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include "hanav/dds/participant_params.hpp"
#include "hanav/dds/ros_conversions.hpp"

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
  dds::add_participant_params(schema);
  schema.add(ParamSpec::string("frame_id", "map").doc("frame of every stamped message"));
  // Not rt/cmd_vel by default: that is the robot base's topic, the driver's to write (the pepper
  // driver clamps and watches it). A simulated run publishing there would drive any base listening.
  schema.add(ParamSpec::string("cmd_vel_topic", "rt/hanav/cmd_vel")
                 .doc("geometry_msgs/Twist; rt/cmd_vel drives a base that listens there (set it only without a driver "
                      "that does); empty: off"));
  schema.add(ParamSpec::string("local_plan_topic", "rt/hanav/local_plan").doc("nav_msgs/Path; empty: off"));
  schema.add(ParamSpec::string("global_plan_topic", "rt/hanav/global_plan").doc("nav_msgs/Path; empty: off"));
  schema.add(ParamSpec::string("human_plans_topic", "rt/hanav/human_plans")
                 .doc("visualization_msgs/MarkerArray of the human bands the planner optimised; empty: off"));
  schema.add(ParamSpec::string("status_topic", "rt/hanav/status").doc("hanav_msgs/PlannerStatus; empty: off"));
  schema.add(ParamSpec::string("costmap_topic_prefix", "rt/hanav/")
                 .doc("nav_msgs/OccupancyGrid of each costmap node on <prefix><node id>; empty: off"));
  schema.add(ParamSpec::real("costmap_period_s", 1.0)
                 .unit("s")
                 .range(0.0, 3600.0)
                 .doc("a changed costmap is published at most this often (cycle time; Nav2's publish_frequency 1 Hz)"));
  schema.add(ParamSpec::boolean("reliable", true).doc("RELIABLE (ROS 2 default) or BEST_EFFORT"));
  schema.add(ParamSpec::integer("depth", 10).range(1, 1000).doc("KEEP_LAST history depth (ROS 2 default 10)"));
  schema.add(ParamSpec::real("colour_span_s", 5.0)
                 .unit("s")
                 .range(0.01, 1000.0)
                 .doc("human plans: a vertex planned this far ahead gets the last colour of the time scale"));
  schema.add(ParamSpec::real("line_width", 0.05).unit("m").range(0.001, 10.0).doc("human plans: line width"));
  schema.add(ParamSpec::real("wait_for_readers_s", 0.0)
                 .unit("s")
                 .range(0.0, 60.0)
                 .doc("configure waits up to this long for a reader of every topic (0: do not wait)"));
  return schema;
}

Status DdsPublisherSink::configure(const Params& params, PluginHost& host) {
  instance_ = std::string(host.instance_name());
  const std::int64_t depth = params.integer("depth");
  if (depth < 1 || depth > 1000) return Status::invalid(instance_ + ": depth must be in 1..1000");
  colour_span_s_ = params.real("colour_span_s");
  line_width_ = params.real("line_width");
  if (!(colour_span_s_ > 0.0) || !std::isfinite(colour_span_s_) || !(line_width_ > 0.0) || !std::isfinite(line_width_)) {
    return Status::invalid(instance_ + ": colour_span_s and line_width must be finite and > 0");
  }
  frame_id_ = params.string("frame_id");
  costmap_prefix_ = params.string("costmap_topic_prefix");
  costmap_period_s_ = params.real("costmap_period_s");
  if (!(costmap_period_s_ >= 0.0) || !std::isfinite(costmap_period_s_)) {
    return Status::invalid(instance_ + ": costmap_period_s must be finite and >= 0");
  }
  if (Status s = dds::open_participant(params, instance_, participant_); !s) return s;
  const dds::QosProfile qos{params.boolean("reliable"), static_cast<std::int32_t>(depth), false};
  const auto open = [&](auto& writer, const char* key) -> Status {
    const std::string topic = params.string(key);
    if (topic.empty()) return Status::ok();
    Status s = writer.open(participant_, topic, qos);
    return s ? s : Status(s.code(), instance_ + ": " + key + " '" + topic + "': " + s.message());
  };
  latched_ = {params.boolean("reliable"), 1, true};  // the global path and the costmaps
  const auto open_latched = [&](auto& writer, const char* key) -> Status {
    const std::string topic = params.string(key);
    if (topic.empty()) return Status::ok();
    Status s = writer.open(participant_, topic, latched_);
    return s ? s : Status(s.code(), instance_ + ": " + key + " '" + topic + "': " + s.message());
  };
  for (Status s : {open(cmd_vel_, "cmd_vel_topic"), open(local_plan_, "local_plan_topic"),
                   open_latched(global_plan_, "global_plan_topic"), open(human_plans_, "human_plans_topic"),
                   open(status_, "status_topic")}) {
    if (!s) return s;
  }
  const double wait_s = params.real("wait_for_readers_s");
  if (wait_s > 0.0) {
    const auto all_read = [&] {
      const auto read = [](const auto& w) { return !w.is_open() || w.matched_readers() > 0; };
      return read(cmd_vel_) && read(local_plan_) && read(global_plan_) && read(human_plans_) && read(status_);
    };
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
    while (!all_read() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (!all_read()) host.log(LogLevel::kWarn, instance_ + ": not every topic has a reader after wait_for_readers_s");
  }
  return Status::ok();
}

Status DdsPublisherSink::flush() {
  if (failed_writes_ == 0) return Status::ok();
  return Status::internal(instance_ + ": " + std::to_string(failed_writes_) + " samples could not be written in " +
                          std::to_string(cycles_) + " cycles");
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
  msg.header_.stamp_ = dds::to_time(time);
  msg.header_.frame_id_ = text(frame_id_);
  store.clear();
  if (poses != nullptr) {
    for (const auto& p : *poses) {
      geometry_msgs_msg_dds__PoseStamped_ pose{};
      pose.header_.stamp_ = dds::to_time(time + offset_of(p));
      pose.header_.frame_id_ = text(frame_id_);
      pose.pose_ = dds::to_pose(pose_of(p));
      store.push_back(pose);
    }
  }
  msg.poses_._buffer = store.data();
  msg.poses_._length = msg.poses_._maximum = static_cast<std::uint32_t>(store.size());
  msg.poses_._release = false;
}

void DdsPublisherSink::fill_human_plans(const CycleOutput& cycle) {
  // A LINE_STRIP needs two points: shorter trajectories get no marker.
  std::size_t n = 0;
  for (const HumanPrediction& h : cycle.human_trajectories) n += h.path.size() >= 2 ? 1 : 0;
  markers_.assign(n + 1, visualization_msgs_msg_dds__Marker_{});
  if (marker_points_.size() < n) marker_points_.resize(n);
  if (marker_colours_.size() < n) marker_colours_.resize(n);
  std::size_t next = 0;  // the next human trajectory to look at
  for (std::size_t m = 0; m <= n; ++m) {
    visualization_msgs_msg_dds__Marker_& marker = markers_[m];
    marker.header_.stamp_ = dds::to_time(cycle.time);
    marker.header_.frame_id_ = text(frame_id_);
    marker.ns_ = text(ns_);
    marker.texture_resource_ = marker.text_ = marker.mesh_resource_ = text(empty_);
    marker.texture_.header_.frame_id_ = marker.texture_.format_ = marker.mesh_file_.filename_ = text(empty_);
    marker.pose_.orientation_.w_ = 1.0;
    if (m == 0) {  // clears the previous cycle's lines (RViz2 deletes every marker of the topic)
      marker.action_ = kDeleteAll;
      continue;
    }
    while (cycle.human_trajectories[next].path.size() < 2) ++next;
    const HumanPrediction& human = cycle.human_trajectories[next++];
    std::vector<geometry_msgs_msg_dds__Point_>& points = marker_points_[m - 1];
    std::vector<std_msgs_msg_dds__ColorRGBA_>& colours = marker_colours_[m - 1];
    points.clear();
    colours.clear();
    for (const TimedPose& p : human.path) {
      points.push_back({p.pose.x, p.pose.y, 0.0});
      colours.push_back(dds::time_colour(p.t, colour_span_s_));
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
  if (cmd_vel_.is_open()) count(cmd_vel_.write(dds::to_twist(cycle.command)), first_failure);
  if (local_plan_.is_open()) {
    nav_msgs_msg_dds__Path_ msg{};
    fill_path(cycle.robot_trajectory, cycle.time, local_poses_, msg);
    count(local_plan_.write(msg), first_failure);
  }
  // The global path when it changed (as Nav2's planner publishes /plan): it is re-planned every
  // few seconds, and a 300-pose path is most of what publishing costs (docs/results/live.md).
  // Transient local, so a viewer that starts later gets the current one.
  const bool has_global = cycle.global_path != nullptr && !cycle.global_path->empty();
  const bool global_changed = !global_sent_ || has_global != !last_global_.empty() ||
                              (has_global && !std::equal(cycle.global_path->begin(), cycle.global_path->end(),
                                                         last_global_.begin(), last_global_.end(),
                                                         [](const Pose2D& a, const Pose2D& b) {
                                                           return a.x == b.x && a.y == b.y && a.theta == b.theta;
                                                         }));
  if (global_plan_.is_open() && global_changed) {
    nav_msgs_msg_dds__Path_ msg{};
    fill_path(cycle.global_path, cycle.time, global_poses_, msg);
    count(global_plan_.write(msg), first_failure);
    if (has_global) {
      last_global_.assign(cycle.global_path->begin(), cycle.global_path->end());
    } else {
      last_global_.clear();
    }
    global_sent_ = true;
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
    msg.header_.stamp_ = dds::to_time(cycle.time);
    msg.header_.frame_id_ = text(frame_id_);
    mode_text_ = to_string(cycle.mode);
    status_text_ = to_string(cycle.status.code());
    message_text_.assign(cycle.status ? cycle.mode_reason : std::string_view(cycle.status.message()));
    // What the sources and the base reported (ABI 1.3): stale humans, refused samples, a watchdog stop.
    if (!cycle.sources.empty()) message_text_.append(" | sources: ").append(cycle.sources);
    if (!cycle.driver.empty()) message_text_.append(" | driver: ").append(cycle.driver);
    msg.mode_ = text(mode_text_);
    msg.status_ = text(status_text_);
    msg.message_ = text(message_text_);
    banded_.assign(cycle.banded_humans.begin(), cycle.banded_humans.end());
    msg.banded_human_ids_._buffer = banded_.data();
    msg.banded_human_ids_._length = msg.banded_human_ids_._maximum = static_cast<std::uint32_t>(banded_.size());
    msg.solver_iterations_ = cycle.solver_iterations;
    msg.cycle_time_ms_ = cycle.solve_time_ms;  // the cycle before the sinks
    msg.overruns_ = cycle.overruns;
    count(status_.write(msg), first_failure);
  }
  if (!costmap_prefix_.empty()) publish_costmaps(cycle, first_failure);
  ++cycles_;
  return first_failure;
}

namespace {
// Nav2's costmap_2d_publisher cost translation (ecosystem.md §1.2; nav2_costmap_2d
// costmap_2d_publisher.cpp): 0 free, 1..252 linearly to 1..98, 253 inscribed 99, 254 lethal 100,
// 255 unknown -1.
std::int8_t occupancy_of(std::uint8_t cost) {
  if (cost == 0) return 0;
  if (cost == 253) return 99;
  if (cost == 254) return 100;
  if (cost == 255) return -1;
  return static_cast<std::int8_t>(1 + (97 * (cost - 1)) / 251);
}
}  // namespace

void DdsPublisherSink::publish_costmaps(const CycleOutput& cycle, Status& first_failure) {
  for (const CostmapSnapshot& snapshot : cycle.costmaps) {
    if (snapshot.costmap == nullptr) continue;
    CostmapTopic* topic = nullptr;
    for (auto& t : costmap_topics_)
      if (t->name == snapshot.name) topic = t.get();
    if (topic == nullptr) {  // first sight of this costmap: its writer (warm path, once)
      costmap_topics_.push_back(std::make_unique<CostmapTopic>());
      topic = costmap_topics_.back().get();
      topic->name = std::string(snapshot.name);
      if (Status s = topic->writer.open(participant_, costmap_prefix_ + topic->name, latched_); !s) {
        topic->open_failed = true;
        count(Status(s.code(), "costmap topic '" + costmap_prefix_ + topic->name + "': " + s.message()), first_failure);
      }
    }
    if (topic->open_failed || snapshot.version == topic->version) continue;
    if (topic->version != 0 && cycle.time - topic->published_at < costmap_period_s_) continue;
    const Costmap& map = *snapshot.costmap;
    const std::vector<std::uint8_t>& cells = map.cells();
    grid_.resize(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) grid_[i] = occupancy_of(cells[i]);
    nav_msgs_msg_dds__OccupancyGrid_ msg{};
    msg.header_.stamp_ = dds::to_time(cycle.time);
    msg.header_.frame_id_ = text(frame_id_);
    msg.info_.map_load_time_ = msg.header_.stamp_;
    msg.info_.resolution_ = static_cast<float>(map.resolution());
    msg.info_.width_ = map.size_x();
    msg.info_.height_ = map.size_y();
    msg.info_.origin_ = dds::to_pose({map.geometry().origin_x, map.geometry().origin_y, 0.0});
    msg.data_._buffer = grid_.data();
    msg.data_._length = msg.data_._maximum = static_cast<std::uint32_t>(grid_.size());
    count(topic->writer.write(msg), first_failure);
    topic->version = snapshot.version;
    topic->published_at = cycle.time;
  }
}

}  // namespace hanav::plugins
