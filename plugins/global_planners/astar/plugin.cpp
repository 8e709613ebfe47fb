#include "astar_planner.hpp"
#include "hanav/register.hpp"

namespace {
void register_astar(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::AStarPlanner>(
      "astar", "1.0.0", "cost-aware 8-connected A* on the costmap", hanav::plugins::AStarPlanner::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_astar)
