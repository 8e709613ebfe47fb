#include "dds_odometry_source.hpp"
#include "hanav/register.hpp"

namespace {
void register_dds_odometry(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::DdsOdometrySource>(
      "dds_odometry", "0.1.0", "the robot's pose and body velocity from an Odometry topic (rt/odom); stale means unchanged",
      hanav::plugins::DdsOdometrySource::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_dds_odometry)
