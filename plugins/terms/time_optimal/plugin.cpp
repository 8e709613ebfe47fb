#include "hanav/register.hpp"
#include "time_optimal_term.hpp"

namespace {
void register_time_optimal(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::TimeOptimalTerm>(
      "time_optimal", "1.0.0", "prefer short time steps: cost weight * sum of dt^2 (TEB EdgeTimeOptimal)",
      hanav::plugins::TimeOptimalTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_time_optimal)
