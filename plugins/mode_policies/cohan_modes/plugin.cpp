#include "cohan_modes_policy.hpp"
#include "hanav/register.hpp"

namespace {
void register_cohan_modes(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::CohanModesPolicy>(
      "cohan_modes", "1.0.0",
      "CoHAN's situation assessment and planning modes: human states, visible candidates, SingleBand / "
      "DualBand / VelObs / Backoff with stuck detection and backoff recovery (mission_spec.md §3)",
      hanav::plugins::CohanModesPolicy::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_cohan_modes)
