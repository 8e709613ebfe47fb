#include "dds_publisher_sink.hpp"
#include "hanav/register.hpp"

namespace {
void register_dds_publisher(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::DdsPublisherSink>(
      "dds_publisher", "0.1.0",
      "publishes each cycle on Cyclone DDS as ROS 2 topics: cmd_vel, local and global plan, human plans, status",
      hanav::plugins::DdsPublisherSink::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_dds_publisher)
