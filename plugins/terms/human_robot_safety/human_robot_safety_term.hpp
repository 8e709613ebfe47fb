// `human_robot_safety` term: keeps the robot's disc clear of each planned human's disc at the same
// knot index (CoHAN EdgeHumanRobotSafety, [CP] `g2o_types/edge_human_robot_safety.h`;
// mission_spec.md §2.3.1).
//
// What it is for: one window per knot pair i = 0 … min(n_r, n_h) − 1 of the robot band and a human
// band (kRobotAndHuman, window 1). With R the robot's footprint_radius, r_h the human's radius and
// ε the planner's penalty_epsilon:
//
//   dist = ‖p_r,i − p_h,i‖ − R − r_h
//   r0   = √weight_human_robot_safety · penaltyBoundFromBelowQuad(dist, min_human_robot_dist, ε)
//          (quadratic: false → penaltyBoundFromBelow, the HATEB-2 RO-MAN form)
//
// CoHAN adds these edges only while the robot is near a human: `prepare` compares the smallest
// distance between the start of the robot band and the start of a human band with
// active_distance (≤ 0: always active); when no human is that near, the term has 0 residuals this
// cycle (binds no window). The Jacobian is analytic (x, y of both knots).
#pragma once

#include "hanav/params.hpp"
#include "hanav/term.hpp"

namespace hanav::plugins {

class HumanRobotSafetyTerm final : public Term {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  Status prepare(const TermCycle& cycle) override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;

  [[nodiscard]] bool active() const { return active_; }

 private:
  double min_distance_ = 0.6;
  double active_distance_ = 2.0;
  bool quadratic_ = true;
  double sqrt_weight_ = 1.0;
  double robot_radius_ = 0.34;
  double epsilon_ = 0.1;  // TermCycle's default until the first prepare
  bool active_ = true;
};

}  // namespace hanav::plugins
