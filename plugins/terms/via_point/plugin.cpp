#include "hanav/register.hpp"
#include "via_point_term.hpp"

namespace {
void register_via_point(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::ViaPointTerm>(
      "via_point", "1.0.0", "pull the nearest knot through each via point of the global plan (TEB EdgeViaPoint)",
      hanav::plugins::ViaPointTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_via_point)
