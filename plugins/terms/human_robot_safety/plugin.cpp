#include "hanav/register.hpp"
#include "human_robot_safety_term.hpp"

namespace {
void register_human_robot_safety(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::HumanRobotSafetyTerm>(
      "human_robot_safety", "1.0.0",
      "clearance between the robot and each human band at the same knot (CoHAN EdgeHumanRobotSafety)",
      hanav::plugins::HumanRobotSafetyTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_human_robot_safety)
