#include "hanav/register.hpp"
#include "velocity_term.hpp"

namespace {
void register_velocity(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::VelocityTerm>(
      "velocity", "1.0.0",
      "robot speed and turn rate within the robot's limits (TEB EdgeVelocity / EdgeVelocityHolonomic)",
      hanav::plugins::VelocityTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_velocity)
