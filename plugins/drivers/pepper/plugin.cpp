#include "hanav/register.hpp"
#include "pepper_driver.hpp"

namespace {
void register_pepper(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::PepperDriver>(
      "pepper", "0.1.0",
      "SoftBank Pepper through naoqi_driver2 over DDS: move-config clamps, watchdog, safety-reflex detection",
      hanav::plugins::PepperDriver::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_pepper)
