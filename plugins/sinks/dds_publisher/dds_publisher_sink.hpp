// `dds_publisher` sink: each control cycle on Cyclone DDS, as ROS 2 topics (ARCHITECTURE.md §10;
// ecosystem.md §4), so that a robot base, a viewer or `ros2 topic echo` can use hanav's output
// without linking hanav.
//
// Topics (names are parameters; an empty name turns that topic off), all with the frame `frame_id`
// and the cycle's time as stamp:
//   rt/hanav/cmd_vel      geometry_msgs/Twist         the command sent to the driver (body frame); not
//                         rt/cmd_vel by default: that topic drives a base, it is the driver's
//   rt/hanav/local_plan   nav_msgs/Path               the robot's band; pose i stamped time + t_i
//   rt/hanav/global_plan  nav_msgs/Path               the global path (empty when there is none)
//   rt/hanav/human_plans  visualization_msgs/MarkerArray  a DELETEALL, then one LINE_STRIP per human
//                         band the planner optimised this cycle (ns "human_plans", id = human id; two
//                         points or more), each vertex coloured by its time (viridis over
//                         `colour_span_s`), as the paper's figures
//   rt/hanav/status       hanav_msgs/PlannerStatus    mode, banded human ids, the cycle status and its
//                         message (or the mode policy's reason), the cycle's time before the sinks
// QoS: ROS 2's default profile (reliable, keep last `depth`, volatile). Domain `domain` (ROS 2's
// default 0), configuration `config` (empty: hanav's loopback-only one, configs/dds/loopback.xml).
//
// Not yet (issue #11): the costmaps (CycleOutput does not carry them yet), the solver's iteration
// count (PlannerStatus.solver_iterations is -1: not known) and the overrun count (0 outside
// `hanav live`, which does not exist yet).
//
// `configure` may wait `wait_for_readers_s` for readers. `consume` writes the samples (a writer
// never waits: a full history of unacknowledged samples refuses the sample) and never throws; its
// buffers grow to the largest cycle and are reused. A failed write is counted and returned as the
// status; `flush` reports the count of the run.
#pragma once

#include <cstdint>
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

  std::int64_t cycles_ = 0;
  std::int64_t failed_writes_ = 0;
};

}  // namespace hanav::plugins
