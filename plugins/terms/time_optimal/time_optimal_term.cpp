#include "time_optimal_term.hpp"

#include "terms/common/time_step.hpp"

namespace hanav::plugins {

Status TimeOptimalTerm::configure(const Params& /*params*/, PluginHost& /*host*/) { return Status::ok(); }

TermSignature TimeOptimalTerm::signature() const {
  return {.bands = TermBands::kRobot,
          .window = 2,
          .residuals = 1,
          .placement = TermPlacement::kEveryWindow,
          .analytic_jacobian = true};
}

bool TimeOptimalTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  return terms::time_step_residual(input.robot[0], 1.0, residuals, jacobian);
}

}  // namespace hanav::plugins
