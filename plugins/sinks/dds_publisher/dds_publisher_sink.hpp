// `dds_publisher` sink: each control cycle on Cyclone DDS, as ROS 2 topics (ARCHITECTURE.md §10;
// ecosystem.md §4), so that a robot base, a viewer or `ros2 topic echo` can use hanav's output
// without linking hanav.
//
// Topics (names are parameters; an empty name turns that topic off), all with the frame `frame_id`
// and the cycle's time as stamp:
//   rt/hanav/cmd_vel      geometry_msgs/Twist         the command sent to the driver (body frame); not
//                         rt/cmd_vel by default: that topic drives a base, it is the driver's
//   rt/hanav/local_plan   nav_msgs/Path               the robot's band; pose i stamped time + t_i
//   rt/hanav/global_plan  nav_msgs/Path               the global path (no poses when there is none),
//                         when it changed; transient local, depth 1 (a late viewer gets it)
//   rt/hanav/human_plans  visualization_msgs/MarkerArray  a DELETEALL, then one LINE_STRIP per human
//                         band the planner optimised this cycle (ns "human_plans", id = human id; two
//                         points or more), each vertex coloured by its time (viridis over
//                         `colour_span_s`), as the paper's figures
//   rt/hanav/status       hanav_msgs/PlannerStatus    mode, banded human ids, the cycle status and its
//                         message (or the mode policy's reason), the cycle's time before the sinks
// Domain `domain` (ROS 2's default 0), configuration `config` (empty: hanav's loopback-only one,
// configs/dds/loopback.xml).
//
//   rt/hanav/<costmap node id>  nav_msgs/OccupancyGrid  every costmap node of the pipeline (e.g.
//                         rt/hanav/global_costmap), when it changed (CostmapSnapshot::version) and at
//                         most once per `costmap_period_s` of cycle time; transient local, depth 1,
//                         as Nav2, so a viewer that starts later gets the last one. Costs as Nav2
//                         publishes them: 0 -> 0, 1..252 -> 1..98, 253 -> 99, 254 -> 100, 255 -> -1.
// The status also carries the solver iterations, the overrun count (`hanav live`; 0 in simulation)
// and, after " | sources: " / " | driver: ", what the sources and the base reported.
// QoS: ROS 2's default profile (reliable, keep last `depth`, volatile) except the costmaps.
//
// `configure` may wait `wait_for_readers_s` for readers. `consume` writes the samples (a writer
// never waits: a full history of unacknowledged samples refuses the sample) and never throws; its
// buffers grow to the largest cycle and are reused. A failed write is counted and returned as the
// status; `flush` reports the count of the run.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hanav/dds/dds.hpp"
#include "hanav/params.hpp"
#include "hanav/sink.hpp"

namespace hanav::plugins {

class DdsPublisherSink final : public Sink {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status consume(const CycleOutput& cycle) override;
  Status flush() override;

  [[nodiscard]] std::int64_t cycles_published() const { return cycles_; }
  [[nodiscard]] std::int64_t failed_writes() const { return failed_writes_; }

 private:
  template <class Poses>
  void fill_path(const Poses* poses, double time, std::vector<geometry_msgs_msg_dds__PoseStamped_>& store,
                 nav_msgs_msg_dds__Path_& msg);
  void fill_human_plans(const CycleOutput& cycle);
  void count(const Status& s, Status& first_failure);
  void publish_costmaps(const CycleOutput& cycle, Status& first_failure);

  struct CostmapTopic {
    std::string name;  // the costmap node id
    dds::Writer<nav_msgs_msg_dds__OccupancyGrid_> writer;
    std::uint64_t version = 0;  // last published
    double published_at = 0.0;
    bool open_failed = false;
  };

  dds::Participant participant_;
  dds::Writer<geometry_msgs_msg_dds__Twist_> cmd_vel_;
  dds::Writer<nav_msgs_msg_dds__Path_> local_plan_;
  dds::Writer<nav_msgs_msg_dds__Path_> global_plan_;
  dds::Writer<visualization_msgs_msg_dds__MarkerArray_> human_plans_;
  dds::Writer<hanav_msgs_msg_dds__PlannerStatus_> status_;

  std::string frame_id_;
  std::string empty_;
  std::string ns_ = "human_plans";
  double colour_span_s_ = 5.0;
  double line_width_ = 0.05;
  std::string instance_;

  // Reused message storage (the structs point into these).
  std::vector<geometry_msgs_msg_dds__PoseStamped_> local_poses_, global_poses_;
  std::vector<visualization_msgs_msg_dds__Marker_> markers_;
  std::vector<std::vector<geometry_msgs_msg_dds__Point_>> marker_points_;
  std::vector<std::vector<std_msgs_msg_dds__ColorRGBA_>> marker_colours_;
  std::vector<std::int32_t> banded_;
  std::string mode_text_, status_text_, message_text_;
  std::string costmap_prefix_;
  dds::QosProfile latched_;  // transient local, depth 1, reliability as `reliable`
  double costmap_period_s_ = 1.0;
  std::vector<std::unique_ptr<CostmapTopic>> costmap_topics_;
  std::vector<std::int8_t> grid_;
  std::vector<Pose2D> last_global_;  // the global path last published
  bool global_sent_ = false;

  std::int64_t cycles_ = 0;
  std::int64_t failed_writes_ = 0;
};

}  // namespace hanav::plugins
