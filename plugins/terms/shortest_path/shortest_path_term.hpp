// `shortest_path` term: prefer short trajectories (TEB EdgeShortestPath; mission_spec.md §1.5).
//
// What it is for: r = ‖p_i+1 − p_i‖ for every segment of the robot band, so the cost is
// weight · Σ ‖Δs‖². TEB's weight_shortest_path defaults to 0 (edge not added); list the term in a
// pipeline to use it. The gradient is the unit chord (zero for coincident knots).
#pragma once

#include "hanav/params.hpp"
#include "hanav/term.hpp"

namespace hanav::plugins {

class ShortestPathTerm final : public Term {
 public:
  static ParamSchema schema() { return {}; }

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;
};

}  // namespace hanav::plugins
