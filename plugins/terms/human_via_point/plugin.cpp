#include "hanav/register.hpp"
#include "human_via_point_term.hpp"

namespace {
void register_human_via_point(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::HumanViaPointTerm>(
      "human_via_point", "1.0.0",
      "keep each human band near the human's predicted path through via points along it (HATEB EdgeViaPoint on "
      "human bands)",
      hanav::plugins::HumanViaPointTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_human_via_point)
