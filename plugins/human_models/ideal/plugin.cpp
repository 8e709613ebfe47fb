#include "hanav/register.hpp"
#include "ideal_human.hpp"

namespace {
void register_ideal_human(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::IdealHuman>(
      "ideal", "1.0.0", "moves along the trajectory the robot's planner predicted for it",
      hanav::plugins::IdealHuman::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_ideal_human)
