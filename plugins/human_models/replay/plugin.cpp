#include "hanav/register.hpp"
#include "replay_human.hpp"

namespace {
void register_replay_human(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::ReplayHuman>(
      "replay", "1.0.0", "follows one pedestrian of an ETH/UCY file, interpolated between frames",
      hanav::plugins::ReplayHuman::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_replay_human)
