#include "acceleration_term.hpp"
#include "hanav/register.hpp"

namespace {
void register_acceleration(hanav::Registrar& registrar) {
  using hanav::plugins::AccelerationTerm;
  registrar.add(hanav::describe<hanav::plugins::AccelerationInteriorTerm>(
      "acceleration", "1.0.0", "robot acceleration within its limits over every three knots (TEB EdgeAcceleration)",
      AccelerationTerm::schema()));
  registrar.add(hanav::describe<hanav::plugins::AccelerationStartTerm>(
      "acceleration_start", "1.0.0",
      "robot acceleration from the measured velocity to the first segment (TEB EdgeAccelerationStart)",
      AccelerationTerm::schema()));
  registrar.add(hanav::describe<hanav::plugins::AccelerationGoalTerm>(
      "acceleration_goal", "1.0.0",
      "robot acceleration from the last segment to the goal velocity (TEB EdgeAccelerationGoal; omit with "
      "free_goal_vel)",
      AccelerationTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_acceleration)
