#include "hanav/register.hpp"
#include "human_obstacle_term.hpp"

namespace {
void register_human_obstacle(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::HumanObstacleTerm>(
      "human_obstacle", "1.0.0",
      "clearance of each human band from the local costmap's lethal cells (HATEB EdgeObstacle on human bands)",
      hanav::plugins::HumanObstacleTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_human_obstacle)
