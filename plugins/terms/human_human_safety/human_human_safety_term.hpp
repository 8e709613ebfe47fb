// `human_human_safety` term: keeps two planned humans' discs apart at the same knot index (CoHAN
// EdgeHumanHumanSafety, [CP] `g2o_types/edge_human_human_safety.h`; mission_spec.md §2.3.2).
//
// What it is for: one window per knot k = 0 … min(n1, n2) − 1 of every unordered pair of human
// bands (kHumanPair, window 1; Jacobian columns: the first human's knot, then the second's). With
// r1, r2 the two humans' radii and ε the planner's penalty_epsilon:
//
//   dist = ‖p_h1,k − p_h2,k‖ − r1 − r2
//   r0   = √weight_human_human_safety · penaltyBoundFromBelowQuad(dist, min_human_human_dist, ε)
//
// CoHAN subtracts 2 · human_radius (one radius for every human); with equal radii that is the same.
// The Jacobian is analytic (x, y of both knots).
#pragma once

#include "hanav/params.hpp"
#include "hanav/term.hpp"

namespace hanav::plugins {

class HumanHumanSafetyTerm final : public Term {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  Status prepare(const TermCycle& cycle) override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;

 private:
  double min_distance_ = 0.2;
  double sqrt_weight_ = 1.0;
  double epsilon_ = 0.1;  // TermCycle's default until the first prepare
};

}  // namespace hanav::plugins
