// `visibility` term: penalises the robot close behind a human, out of the human's sight, heading
// the same way (CoHAN EdgeHumanRobotVisibility, [CP] `g2o_types/edge_human_robot_visibility.h`;
// mission_spec.md §2.3.6).
//
// What it is for: one window per knot pair i = 0 … min(n_r, n_h) − 1 (kRobotAndHuman, window 1).
// With h = (cos θ_h, sin θ_h), r = (cos θ_r, sin θ_r), P = p_h − p_r, d = ‖P‖ and ΔΨ the angle
// between h and the human→robot direction −P/d:
//
//   c  = 5 · 2^(−d²)  if ΔΨ ≥ fov and h·r ≥ 0 (behind the human, heading its way), else 0
//   r0 = √weight_human_robot_visibility · penaltyBoundFromAbove(c, visibility_cost_threshold, ε)
//
// ΔΨ ≥ fov is tested as h·(−P) ≤ cos(fov)·d (acos is decreasing), so no acos is needed. The
// condition is a discontinuity of the cost (it jumps from 0 to 5 · 2^(−d²) across the edge of the
// field of view and across h·r = 0); the Jacobian is that of the active branch (x, y of both knots;
// the headings enter only the condition). A robot exactly on the human (d = 0) gets c = 0, as in
// CoHAN (whose acos of 0/0 is NaN and fails the comparison).
#pragma once

#include "hanav/params.hpp"
#include "hanav/term.hpp"

namespace hanav::plugins {

class VisibilityTerm final : public Term {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  Status prepare(const TermCycle& cycle) override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;

 private:
  double cos_fov_ = 0.0;
  double threshold_ = 2.5;
  double sqrt_weight_ = 1.0;
  double epsilon_ = 0.1;  // TermCycle's default until the first prepare
};

}  // namespace hanav::plugins
