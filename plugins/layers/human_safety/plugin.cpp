#include "hanav/register.hpp"
#include "human_safety_layer.hpp"

namespace {
void register_human_safety(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::HumanSafetyLayer>(
      "human_safety", "1.0.0", "CoHAN StaticHumanLayer: a Gaussian cost disc around every standing human",
      hanav::plugins::HumanSafetyLayer::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_human_safety)
