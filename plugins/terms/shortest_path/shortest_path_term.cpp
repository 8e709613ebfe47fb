#include "shortest_path_term.hpp"

#include <cmath>

#include "terms/common/band_kinematics.hpp"

namespace hanav::plugins {

Status ShortestPathTerm::configure(const Params& /*params*/, PluginHost& /*host*/) { return Status::ok(); }

TermSignature ShortestPathTerm::signature() const {
  return {.bands = TermBands::kRobot,
          .window = 2,
          .residuals = 1,
          .placement = TermPlacement::kEveryWindow,
          .analytic_jacobian = true};
}

bool ShortestPathTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  const terms::SegmentValue length = terms::segment_length(input.robot[0], input.robot[1], false);
  residuals[0] = length.value;
  if (jacobian != nullptr) terms::write_row(jacobian, 0, 1.0, length);
  return std::isfinite(residuals[0]);
}

}  // namespace hanav::plugins
