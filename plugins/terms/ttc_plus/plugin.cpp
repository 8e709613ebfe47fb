#include "hanav/register.hpp"
#include "ttc_plus_term.hpp"

namespace {
void register_ttc_plus(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::TtcPlusTerm>(
      "ttc_plus", "1.0.0",
      "time to collision or near miss with a moving human, once the conflict lasts (CoHAN EdgeHumanRobotTTCplus)",
      hanav::plugins::TtcPlusTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_ttc_plus)
