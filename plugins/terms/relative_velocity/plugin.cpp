#include "hanav/register.hpp"
#include "relative_velocity_term.hpp"

namespace {
void register_relative_velocity(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::RelativeVelocityTerm>(
      "relative_velocity", "1.0.0",
      "slows the robot near humans: closing speed and speed over distance (CoHAN EdgeHumanRobotRelVelocity)",
      hanav::plugins::RelativeVelocityTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_relative_velocity)
