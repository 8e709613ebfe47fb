#include "hanav/register.hpp"
#include "human_kinematics_term.hpp"

namespace {
void register_human_kinematics(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::HumanKinematicsTerm>(
      "human_kinematics", "1.0.0",
      "differential-drive arc condition and forward-walking preference on human bands (HATEB "
      "EdgeKinematicsDiffDrive on human bands)",
      hanav::plugins::HumanKinematicsTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_human_kinematics)
