#include "hanav/register.hpp"
#include "static_map_layer.hpp"

namespace {
void register_static_map(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::StaticMapLayer>(
      "static_map", "1.0.0", "map_server map (YAML + PGM) as the costmap's base layer",
      hanav::plugins::StaticMapLayer::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_static_map)
