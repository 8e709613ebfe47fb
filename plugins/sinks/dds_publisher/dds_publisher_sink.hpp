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
// Stamps: the cycle's time (`stamps: cycle`, simulated time in `hanav run`) or this machine's wall
// clock at consume (`stamps: wall`, what ROS 2 tools expect of a live robot; configs/pipelines/pepper.yaml).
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
// `configure` may wait `wait_for_readers_s` for readers. `consume` copies what the cycle publishes
// (the band, a changed global path, the human bands, the status, a costmap that is due) into a
// frame and hands it to the sink's publishing thread, which converts and writes the samples: the
// control cycle pays for the copy, not for the serialisation (issue #11: publishing adds at most
// 0.2 ms to a cycle). A writer never waits (a full history of unacknowledged samples refuses the
// sample). `queue` frames may wait; when the thread is that far behind, `consume` waits for a slot
// (`when_behind: wait`, the default: nothing lost, the same output on every machine) or drops the
// cycle and counts it (`drop`, for live use; a due costmap or a changed global path is then sent
// with the next cycle). An exception while publishing is counted as a failed write. `consume` never
// throws and returns the first failure the thread met since the last call; `flush` waits until
// every frame is written and reports the failures of the run. Frames and message buffers grow to
// the largest cycle and are reused.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "hanav/dds/dds.hpp"
#include "hanav/params.hpp"
#include "hanav/sink.hpp"

namespace hanav::plugins {

class DdsPublisherSink final : public Sink {
 public:
  DdsPublisherSink() = default;
  DdsPublisherSink(const DdsPublisherSink&) = delete;
  DdsPublisherSink& operator=(const DdsPublisherSink&) = delete;
  ~DdsPublisherSink() override;

  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status consume(const CycleOutput& cycle) override;
  Status flush() override;

  [[nodiscard]] std::int64_t cycles_published() const;
  [[nodiscard]] std::int64_t failed_writes() const;
  [[nodiscard]] std::int64_t dropped_cycles() const;

 private:
  // One cycle as the publishing thread writes it: copies, so the runner may change its data at once.
  struct CostmapTopic;
  struct Grid {
    CostmapTopic* topic = nullptr;
    GridGeometry geometry;
    std::vector<std::uint8_t> cells;
  };
  struct Frame {
    double time = 0.0;
    Twist2D command;
    TimedPath band;
    bool global_changed = false;
    Path global;
    std::vector<HumanPrediction> human_bands;
    std::string mode, status, message;
    std::vector<std::int32_t> banded;
    std::int32_t solver_iterations = 0;
    double cycle_time_ms = 0.0;
    std::int64_t overruns = 0;
    std::vector<Grid> grids;  // the first `grid_count` are this cycle's
    std::size_t grid_count = 0;
  };

  void copy_costmaps(const CycleOutput& cycle, Frame& frame);
  void run_thread();
  void publish(const Frame& frame);
  void publish_grid(const Frame& frame, const Grid& grid);
  void fill_human_plans(const Frame& frame);
  void count(const Status& s);

  struct CostmapTopic {
    std::string name;  // the costmap node id
    dds::Writer<nav_msgs_msg_dds__OccupancyGrid_> writer;
    std::uint64_t version = 0;  // last handed to the thread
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
  bool wall_stamps_ = false;  // `stamps: wall`
  std::string empty_;
  std::string ns_ = "human_plans";
  double colour_span_s_ = 5.0;
  double line_width_ = 0.05;
  std::string instance_;
  std::string costmap_prefix_;
  dds::QosProfile latched_;  // transient local, depth 1, reliability as `reliable`
  double costmap_period_s_ = 1.0;

  // The control thread's side: what was last handed over.
  std::vector<Pose2D> last_global_;
  bool global_sent_ = false;

  // The publishing thread's message storage (the idlc structs point into these).
  std::vector<geometry_msgs_msg_dds__PoseStamped_> poses_;
  std::vector<visualization_msgs_msg_dds__Marker_> markers_;
  std::vector<std::vector<geometry_msgs_msg_dds__Point_>> marker_points_;
  std::vector<std::vector<std_msgs_msg_dds__ColorRGBA_>> marker_colours_;
  std::vector<std::int8_t> grid_;

  // The control thread opens a costmap's writer before it queues the first frame that needs it;
  // the entries never move (the publishing thread holds pointers) and only it writes on them.
  std::vector<std::unique_ptr<CostmapTopic>> costmap_topics_;

  // Shared with the publishing thread, under mutex_.
  mutable std::mutex mutex_;
  std::condition_variable wake_;      // a frame queued, or stop
  std::condition_variable idle_;      // the queue drained
  std::condition_variable space_;     // a frame left the queue
  std::deque<std::unique_ptr<Frame>> queued_;
  std::vector<std::unique_ptr<Frame>> spare_;
  std::size_t queue_limit_ = 8;
  bool drop_when_behind_ = false;  // `when_behind: drop`
  bool busy_ = false;  // the thread holds a frame
  bool stop_ = false;
  Status pending_failure_;  // the first failure since the last consume
  std::int64_t cycles_ = 0;
  std::int64_t failed_writes_ = 0;
  std::int64_t dropped_ = 0;
  std::thread thread_;  // last: joined before the writers close
};

}  // namespace hanav::plugins
