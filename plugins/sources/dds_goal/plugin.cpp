#include "dds_goal_source.hpp"
#include "hanav/register.hpp"

namespace {
void register_dds_goal(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::DdsGoalSource>(
      "dds_goal", "0.1.0", "the navigation goal from a PoseStamped topic (RViz2's 2D Goal Pose: rt/goal_pose)",
      hanav::plugins::DdsGoalSource::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_dds_goal)
