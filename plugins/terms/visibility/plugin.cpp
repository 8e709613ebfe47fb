#include "hanav/register.hpp"
#include "visibility_term.hpp"

namespace {
void register_visibility(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::VisibilityTerm>(
      "visibility", "1.0.0", "keeps the robot from coming close behind a human unseen (CoHAN EdgeHumanRobotVisibility)",
      hanav::plugins::VisibilityTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_visibility)
