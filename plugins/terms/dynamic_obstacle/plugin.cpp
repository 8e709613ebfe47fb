#include "dynamic_obstacle_term.hpp"
#include "hanav/register.hpp"

namespace {
void register_dynamic_obstacle(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::DynamicObstacleTerm>(
      "dynamic_obstacle", "1.0.0",
      "clearance from humans moving at constant velocity, at each knot's time (TEB EdgeDynamicObstacle)",
      hanav::plugins::DynamicObstacleTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_dynamic_obstacle)
