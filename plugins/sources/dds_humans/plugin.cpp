#include "dds_humans_source.hpp"
#include "hanav/register.hpp"

namespace {
void register_dds_humans(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::DdsHumansSource>(
      "dds_humans", "0.1.0", "the tracked humans from a TrackedHumans topic (rt/tracked_humans); stale means absent",
      hanav::plugins::DdsHumansSource::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_dds_humans)
