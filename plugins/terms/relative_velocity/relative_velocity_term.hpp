// `relative_velocity` term: CoHAN's relative-velocity ("directional") cost between the robot and a
// planned human (EdgeHumanRobotRelVelocity, [CP] `g2o_types/edge_human_robot_rel_velocity.h`;
// mission_spec.md §2.3.5; the CoHAN paper's relative-velocity equation).
//
// What it is for: one window per segment pair i = 0 … min(n_r, n_h) − 2 (kRobotAndHuman, window 2).
// With P = p_h,i − p_r,i (not normalised), v_r, v_h the segment velocities and V = v_r − v_h
// (terms/common/social_geometry.hpp):
//
//   cost = (max(V·P, 0) + ‖v_r‖ + 1) / ‖P‖        = max(V·P̂, 0) + (‖v_r‖ + 1)/‖P‖
//   r0   = √weight_human_robot_rel_vel · penaltyBoundFromAbove(cost, rel_vel_cost_threshold, ε)
//
// ‖P‖ is floored at terms::kMinSocialDistance (coincident robot and human: finite). The Jacobian is
// analytic; max(·, 0) and ‖v_r‖ at v_r = 0 are kinks (the gradient of the branch taken).
#pragma once

#include "hanav/params.hpp"
#include "hanav/term.hpp"

namespace hanav::plugins {

class RelativeVelocityTerm final : public Term {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  Status prepare(const TermCycle& cycle) override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;

 private:
  double threshold_ = 1.5;
  double sqrt_weight_ = 1.0;
  double epsilon_ = 0.1;  // TermCycle's default until the first prepare
};

}  // namespace hanav::plugins
