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
  schema.add(ParamSpec::string("stamps", "cycle")
                 .doc("header stamps: 'cycle' (the cycle's time: simulated in hanav run) or 'wall' (this machine's "
                      "clock at consume, as ROS 2 nodes stamp: RViz2 and tf expect it live)"));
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
  schema.add(ParamSpec::integer("queue", 8)
                 .range(1, 1000)
                 .doc("cycles that may wait for the publishing thread"));
  schema.add(ParamSpec::string("when_behind", "wait")
                 .doc("when `queue` cycles wait: 'wait' for a free slot (nothing lost, deterministic: simulation) or "
                      "'drop' the cycle and count it (the control loop never waits: live)"));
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
  const std::string when_behind = params.string("when_behind");
  if (when_behind != "wait" && when_behind != "drop") {
    return Status::invalid(instance_ + ": when_behind must be 'wait' or 'drop' (got '" + when_behind + "')");
  }
  drop_when_behind_ = when_behind == "drop";
  const std::int64_t queue = params.integer("queue");
  if (queue < 1 || queue > 1000) return Status::invalid(instance_ + ": queue must be in 1..1000");
  if (thread_.joinable()) return {StatusCode::kFailedPrecondition, instance_ + ": configured twice"};
  queue_limit_ = static_cast<std::size_t>(queue);
  frame_id_ = params.string("frame_id");
  const std::string stamps = params.string("stamps");
  if (stamps != "cycle" && stamps != "wall") {
    return Status::invalid(instance_ + ": stamps must be 'cycle' or 'wall' (got '" + stamps + "')");
  }
  wall_stamps_ = stamps == "wall";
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
  thread_ = std::thread([this] { run_thread(); });
  return Status::ok();
}

DdsPublisherSink::~DdsPublisherSink() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;  // the thread writes what is queued, then ends
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

std::int64_t DdsPublisherSink::cycles_published() const {
  const std::lock_guard lock(mutex_);
  return cycles_;
}

std::int64_t DdsPublisherSink::failed_writes() const {
  const std::lock_guard lock(mutex_);
  return failed_writes_;
}

std::int64_t DdsPublisherSink::dropped_cycles() const {
  const std::lock_guard lock(mutex_);
  return dropped_;
}

Status DdsPublisherSink::flush() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return (queued_.empty() && !busy_) || !thread_.joinable(); });
  pending_failure_ = Status::ok();
  if (failed_writes_ == 0 && dropped_ == 0) return Status::ok();
  return Status::internal(instance_ + ": " + std::to_string(failed_writes_) + " samples could not be written and " +
                          std::to_string(dropped_) + " cycles were dropped (publishing thread behind) in " +
                          std::to_string(cycles_ + dropped_) + " cycles");
}

// On the publishing thread, under no lock.
void DdsPublisherSink::count(const Status& s) {
  if (s) return;
  const std::lock_guard lock(mutex_);
  ++failed_writes_;
  if (pending_failure_) pending_failure_ = Status(s.code(), instance_ + ": " + s.message());
}

namespace {
const Pose2D& pose_of(const Pose2D& p) { return p; }
const Pose2D& pose_of(const TimedPose& p) { return p.pose; }
double offset_of(const Pose2D&) { return 0.0; }
double offset_of(const TimedPose& p) { return p.t; }

// A Path of `poses` (a global path, or a band whose pose i is stamped time + t_i) in `frame_id`
// into `msg`, backed by `store`.
template <class Poses>
void fill_path(const Poses& poses, double time, std::string& frame_id,
               std::vector<geometry_msgs_msg_dds__PoseStamped_>& store, nav_msgs_msg_dds__Path_& msg) {
  msg.header_.stamp_ = dds::to_time(time);
  msg.header_.frame_id_ = text(frame_id);
  store.clear();
  for (const auto& p : poses) {
    geometry_msgs_msg_dds__PoseStamped_ pose{};
    pose.header_.stamp_ = dds::to_time(time + offset_of(p));
    pose.header_.frame_id_ = text(frame_id);
    pose.pose_ = dds::to_pose(pose_of(p));
    store.push_back(pose);
  }
  msg.poses_._buffer = store.data();
  msg.poses_._length = msg.poses_._maximum = static_cast<std::uint32_t>(store.size());
  msg.poses_._release = false;
}
}  // namespace

void DdsPublisherSink::fill_human_plans(const Frame& frame) {
  // A LINE_STRIP needs two points: shorter trajectories get no marker.
  std::size_t n = 0;
  for (const HumanPrediction& h : frame.human_bands) n += h.path.size() >= 2 ? 1 : 0;
  markers_.assign(n + 1, visualization_msgs_msg_dds__Marker_{});
  if (marker_points_.size() < n) marker_points_.resize(n);
  if (marker_colours_.size() < n) marker_colours_.resize(n);
  std::size_t next = 0;  // the next human trajectory to look at
  for (std::size_t m = 0; m <= n; ++m) {
    visualization_msgs_msg_dds__Marker_& marker = markers_[m];
    marker.header_.stamp_ = dds::to_time(frame.time);
    marker.header_.frame_id_ = text(frame_id_);
    marker.ns_ = text(ns_);
    marker.texture_resource_ = marker.text_ = marker.mesh_resource_ = text(empty_);
    marker.texture_.header_.frame_id_ = marker.texture_.format_ = marker.mesh_file_.filename_ = text(empty_);
    marker.pose_.orientation_.w_ = 1.0;
    if (m == 0) {  // clears the previous cycle's lines (RViz2 deletes every marker of the topic)
      marker.action_ = kDeleteAll;
      continue;
    }
    while (frame.human_bands[next].path.size() < 2) ++next;
    const HumanPrediction& human = frame.human_bands[next++];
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
  if (!thread_.joinable()) return {StatusCode::kFailedPrecondition, instance_ + ": consume before configure"};
  std::unique_ptr<Frame> frame;
  Status failure;
  {
    std::unique_lock lock(mutex_);
    // `when_behind: wait` (the default): nothing is lost and a simulated run's output is the
    // same on every machine; the thread frees a slot within one frame's publishing time.
    if (!drop_when_behind_) space_.wait(lock, [&] { return queued_.size() < queue_limit_; });
    failure = std::move(pending_failure_);
    pending_failure_ = Status::ok();
    if (queued_.size() >= queue_limit_) {
      ++dropped_;
      const Status dropped(StatusCode::kDeadlineExceeded,
                           instance_ + ": publishing thread " + std::to_string(queued_.size()) +
                               " cycles behind, cycle dropped (" + std::to_string(dropped_) + " so far)");
      return failure ? dropped : failure;
    }
    if (!spare_.empty()) {
      frame = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  if (!frame) frame = std::make_unique<Frame>();  // warm-up: at most queue + 2 frames exist
  Frame& f = *frame;
  // The stamp; the band's poses are stamped this + their time along the band.
  f.time = wall_stamps_ ? hanav::dds::wall_seconds() : cycle.time;
  f.command = cycle.command;
  if (cycle.robot_trajectory != nullptr) {
    f.band.assign(cycle.robot_trajectory->begin(), cycle.robot_trajectory->end());
  } else {
    f.band.clear();
  }
  // The global path when it changed (as Nav2's planner publishes /plan): it is re-planned every
  // few seconds, and a 300-pose path is the largest message of a cycle. Transient local, so a
  // viewer that starts later gets the current one.
  const bool has_global = cycle.global_path != nullptr && !cycle.global_path->empty();
  f.global_changed = global_plan_.is_open() &&
                     (!global_sent_ || has_global != !last_global_.empty() ||
                      (has_global && !std::equal(cycle.global_path->begin(), cycle.global_path->end(),
                                                 last_global_.begin(), last_global_.end(),
                                                 [](const Pose2D& a, const Pose2D& b) {
                                                   return a.x == b.x && a.y == b.y && a.theta == b.theta;
                                                 })));
  if (f.global_changed) {
    if (has_global) {
      last_global_.assign(cycle.global_path->begin(), cycle.global_path->end());
    } else {
      last_global_.clear();
    }
    f.global = last_global_;
    global_sent_ = true;
  }
  if (human_plans_.is_open()) {
    f.human_bands.resize(cycle.human_trajectories.size());
    for (std::size_t i = 0; i < cycle.human_trajectories.size(); ++i) {
      f.human_bands[i].human_id = cycle.human_trajectories[i].human_id;
      f.human_bands[i].path.assign(cycle.human_trajectories[i].path.begin(), cycle.human_trajectories[i].path.end());
    }
  }
  if (status_.is_open()) {
    f.mode = to_string(cycle.mode);
    f.status = to_string(cycle.status.code());
    f.message.assign(cycle.status ? cycle.mode_reason : std::string_view(cycle.status.message()));
    // What the sources and the base reported (ABI 1.3): stale humans, refused samples, a watchdog stop.
    if (!cycle.sources.empty()) f.message.append(" | sources: ").append(cycle.sources);
    if (!cycle.driver.empty()) f.message.append(" | driver: ").append(cycle.driver);
    f.banded.assign(cycle.banded_humans.begin(), cycle.banded_humans.end());
    f.solver_iterations = cycle.solver_iterations;
    f.cycle_time_ms = cycle.solve_time_ms;  // the cycle before the sinks
    f.overruns = cycle.overruns;
  }
  f.grid_count = 0;
  if (!costmap_prefix_.empty()) copy_costmaps(cycle, f);
  {
    const std::lock_guard lock(mutex_);
    queued_.push_back(std::move(frame));
  }
  wake_.notify_one();
  return failure;
}

// The costmaps that are due into `frame`, each copied (a cell copy is what the cycle pays; the
// translation and serialisation run on the publishing thread).
void DdsPublisherSink::copy_costmaps(const CycleOutput& cycle, Frame& frame) {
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
        const std::lock_guard lock(mutex_);
        ++failed_writes_;
        if (pending_failure_) {
          pending_failure_ = Status(s.code(), instance_ + ": costmap topic '" + costmap_prefix_ + topic->name +
                                                  "': " + s.message());
        }
      }
    }
    if (topic->open_failed || snapshot.version == topic->version) continue;
    if (topic->version != 0 && cycle.time - topic->published_at < costmap_period_s_) continue;
    if (frame.grids.size() <= frame.grid_count) frame.grids.resize(frame.grid_count + 1);
    Grid& grid = frame.grids[frame.grid_count++];
    grid.topic = topic;
    grid.geometry = snapshot.costmap->geometry();
    grid.cells.assign(snapshot.costmap->cells().begin(), snapshot.costmap->cells().end());
    topic->version = snapshot.version;
    topic->published_at = cycle.time;
  }
}

void DdsPublisherSink::run_thread() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || !queued_.empty(); });
    if (queued_.empty()) return;  // stopped, everything written
    std::unique_ptr<Frame> frame = std::move(queued_.front());
    queued_.pop_front();
    busy_ = true;
    space_.notify_one();
    lock.unlock();
    try {
      publish(*frame);
    } catch (const std::exception& e) {  // e.g. out of memory growing a buffer: counted, not fatal
      count(Status::internal(std::string("publishing threw: ") + e.what()));
    }
    lock.lock();
    ++cycles_;
    spare_.push_back(std::move(frame));
    busy_ = false;
    if (queued_.empty()) idle_.notify_all();
  }
}

// On the publishing thread: one frame's samples, in the order of the topic table.
void DdsPublisherSink::publish(const Frame& f) {
  if (cmd_vel_.is_open()) count(cmd_vel_.write(dds::to_twist(f.command)));
  if (local_plan_.is_open()) {
    nav_msgs_msg_dds__Path_ msg{};
    fill_path(f.band, f.time, frame_id_, poses_, msg);
    count(local_plan_.write(msg));
  }
  if (f.global_changed) {
    nav_msgs_msg_dds__Path_ msg{};
    fill_path(f.global, f.time, frame_id_, poses_, msg);
    count(global_plan_.write(msg));
  }
  if (human_plans_.is_open()) {
    fill_human_plans(f);
    visualization_msgs_msg_dds__MarkerArray_ msg{};
    msg.markers_._buffer = markers_.data();
    msg.markers_._length = msg.markers_._maximum = static_cast<std::uint32_t>(markers_.size());
    count(human_plans_.write(msg));
  }
  if (status_.is_open()) {
    hanav_msgs_msg_dds__PlannerStatus_ msg{};
    msg.header_.stamp_ = dds::to_time(f.time);
    msg.header_.frame_id_ = text(frame_id_);
    // The serialiser only reads the strings; the frame is this thread's until it is returned.
    msg.mode_ = const_cast<char*>(f.mode.c_str());
    msg.status_ = const_cast<char*>(f.status.c_str());
    msg.message_ = const_cast<char*>(f.message.c_str());
    msg.banded_human_ids_._buffer = const_cast<std::int32_t*>(f.banded.data());
    msg.banded_human_ids_._length = msg.banded_human_ids_._maximum = static_cast<std::uint32_t>(f.banded.size());
    msg.solver_iterations_ = f.solver_iterations;
    msg.cycle_time_ms_ = f.cycle_time_ms;
    msg.overruns_ = f.overruns;
    count(status_.write(msg));
  }
  for (std::size_t i = 0; i < f.grid_count; ++i) publish_grid(f, f.grids[i]);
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

void DdsPublisherSink::publish_grid(const Frame& frame, const Grid& grid) {
  grid_.resize(grid.cells.size());
  for (std::size_t i = 0; i < grid.cells.size(); ++i) grid_[i] = occupancy_of(grid.cells[i]);
  nav_msgs_msg_dds__OccupancyGrid_ msg{};
  msg.header_.stamp_ = dds::to_time(frame.time);
  msg.header_.frame_id_ = text(frame_id_);
  msg.info_.map_load_time_ = msg.header_.stamp_;
  msg.info_.resolution_ = static_cast<float>(grid.geometry.resolution);
  msg.info_.width_ = grid.geometry.size_x;
  msg.info_.height_ = grid.geometry.size_y;
  msg.info_.origin_ = dds::to_pose({grid.geometry.origin_x, grid.geometry.origin_y, 0.0});
  msg.data_._buffer = grid_.data();
  msg.data_._length = msg.data_._maximum = static_cast<std::uint32_t>(grid_.size());
  count(grid.topic->writer.write(msg));
}

}  // namespace hanav::plugins
