// `dds_goal` source: the navigation goal from a geometry_msgs/PoseStamped topic (rt/goal_pose:
// what RViz2's "2D Goal Pose" tool sends), so a goal can be given to a running hanav from outside.
//
// `poll` takes every sample waiting; the last valid one is the goal from then on (a goal does not go
// stale: it holds until the next). A sample is refused, and counted, when its frame is not
// `frame_id`, its position is not finite or its orientation is not a finite non-zero quaternion;
// a poll that refused samples returns kInvalidArgument saying why, and the goal stays the last
// valid one. Before any valid sample the world's goal is left as it is. A goal stamped further
// ahead of this machine's clock than max_future_s, or older than max_age_s, is refused (a zero
// stamp is unstamped: accepted); several publishers (two RViz2 windows) are all heard.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "common/dds_source.hpp"
#include "hanav/dds/dds.hpp"
#include "hanav/params.hpp"
#include "hanav/source.hpp"

namespace hanav::plugins {

class DdsGoalSource final : public Source {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status poll(double now, WorldSnapshot& world) override;

  [[nodiscard]] std::int64_t accepted() const { return accepted_; }
  [[nodiscard]] std::int64_t rejected() const { return rejected_; }

 private:
  dds::Participant participant_;
  dds::Reader<geometry_msgs_msg_dds__PoseStamped_> reader_;
  sources::StampCheck stamps_;
  std::string frame_id_;
  std::string instance_;
  std::optional<Pose2D> goal_;
  std::int64_t accepted_ = 0;
  std::int64_t rejected_ = 0;
};

}  // namespace hanav::plugins
