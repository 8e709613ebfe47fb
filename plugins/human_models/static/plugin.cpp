#include "hanav/register.hpp"
#include "static_human.hpp"

namespace {
void register_static_human(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::StaticHuman>("static", "1.0.0",
                                                             "a human who stands at its start pose for the whole run",
                                                             hanav::plugins::StaticHuman::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_static_human)
