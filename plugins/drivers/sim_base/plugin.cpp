#include "hanav/register.hpp"
#include "sim_base_driver.hpp"

namespace {
void register_sim_base(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::SimBaseDriver>(
      "sim_base", "1.0.0", "simulated differential-drive / holonomic base with acceleration limits and a watchdog",
      hanav::plugins::SimBaseDriver::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_sim_base)
