#include "fixed_mode_policy.hpp"
#include "hanav/register.hpp"

namespace {
void register_fixed_mode(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::FixedModePolicy>(
      "fixed_mode", "1.0.0",
      "always one planning mode (SingleBand, DualBand or VelObs) with bands for the nearest humans in front; "
      "for A/B runs against cohan_modes",
      hanav::plugins::FixedModePolicy::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_fixed_mode)
