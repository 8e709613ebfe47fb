#include "hanav/register.hpp"
#include "human_acceleration_term.hpp"

namespace {
void register_human_acceleration(hanav::Registrar& registrar) {
  using hanav::plugins::HumanAccelerationTerm;
  registrar.add(hanav::describe<hanav::plugins::HumanAccelerationInteriorTerm>(
      "human_acceleration", "1.0.0",
      "human acceleration within human limits over every three knots of a human band (HATEB EdgeAccelerationHuman)",
      HumanAccelerationTerm::schema()));
  registrar.add(hanav::describe<hanav::plugins::HumanAccelerationStartTerm>(
      "human_acceleration_start", "1.0.0",
      "human acceleration from the human's start velocity to its first segment (HATEB EdgeAccelerationHumanStart)",
      HumanAccelerationTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_human_acceleration)
