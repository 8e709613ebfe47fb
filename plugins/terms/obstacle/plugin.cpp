#include "hanav/register.hpp"
#include "obstacle_term.hpp"

namespace {
void register_obstacle(hanav::Registrar& registrar) {
  registrar.add(
      hanav::describe<hanav::plugins::ObstacleTerm>("obstacle", "1.0.0",
                                                    "clearance from the local costmap's lethal cells (TEB EdgeObstacle "
                                                    "/ EdgeInflatedObstacle, non-legacy association)",
                                                    hanav::plugins::ObstacleTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_obstacle)
