#include "hanav/register.hpp"
#include "human_human_safety_term.hpp"

namespace {
void register_human_human_safety(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::HumanHumanSafetyTerm>(
      "human_human_safety", "1.0.0",
      "clearance between every two human bands at the same knot (CoHAN EdgeHumanHumanSafety)",
      hanav::plugins::HumanHumanSafetyTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_human_human_safety)
