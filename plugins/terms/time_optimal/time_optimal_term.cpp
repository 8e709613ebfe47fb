#include "time_optimal_term.hpp"

#include <algorithm>
#include <cmath>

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
  residuals[0] = input.robot[0].dt;
  if (jacobian != nullptr) {
    std::fill_n(jacobian, 2 * kKnotSize, 0.0);
    jacobian[3] = 1.0;  // d r / d ΔT_i
  }
  return std::isfinite(residuals[0]);
}

}  // namespace hanav::plugins
