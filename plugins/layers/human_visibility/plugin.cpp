#include "hanav/register.hpp"
#include "human_visibility_layer.hpp"

namespace {
void register_human_visibility(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::HumanVisibilityLayer>(
      "human_visibility", "1.0.0", "CoHAN HumanVisibilityLayer: a half-Gaussian cost behind every standing human",
      hanav::plugins::HumanVisibilityLayer::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_human_visibility)
