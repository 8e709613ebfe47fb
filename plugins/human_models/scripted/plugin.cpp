#include "hanav/register.hpp"
#include "scripted_human.hpp"

namespace {
void register_scripted_human(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::ScriptedHuman>(
      "scripted", "1.0.0", "walks its waypoints at constant speed with pauses, ignoring everyone",
      hanav::plugins::ScriptedHuman::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_scripted_human)
