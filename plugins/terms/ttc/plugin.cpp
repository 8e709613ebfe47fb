#include "hanav/register.hpp"
#include "ttc_term.hpp"

namespace {
void register_ttc(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::TtcTerm>(
      "ttc", "1.0.0", "time to collision of the robot and each human band above a threshold (CoHAN EdgeHumanRobotTTC)",
      hanav::plugins::TtcTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_ttc)
