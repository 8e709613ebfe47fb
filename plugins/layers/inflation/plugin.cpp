#include "hanav/register.hpp"
#include "inflation_layer.hpp"

namespace {
void register_inflation(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::InflationLayer>(
      "inflation", "1.0.0", "Nav2 exponential cost decay around lethal cells",
      hanav::plugins::InflationLayer::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_inflation)
