#include "hanav/register.hpp"
#include "human_time_optimal_term.hpp"

namespace {
void register_human_time_optimal(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::HumanTimeOptimalTerm>(
      "human_time_optimal", "1.0.0",
      "prefer short time steps on human bands: cost weight_optimaltime * sum of dt^2 (HATEB EdgeTimeOptimal on "
      "human bands)",
      hanav::plugins::HumanTimeOptimalTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_human_time_optimal)
