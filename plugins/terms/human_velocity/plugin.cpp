#include "hanav/register.hpp"
#include "human_velocity_term.hpp"

namespace {
void register_human_velocity(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::HumanVelocityTerm>(
      "human_velocity", "1.0.0",
      "human speed and turn rate within human limits, and the speed near the human's nominal speed (HATEB "
      "EdgeVelocityHuman / EdgeVelocityHolonomicHuman)",
      hanav::plugins::HumanVelocityTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_human_velocity)
