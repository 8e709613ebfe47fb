// `velocity` term: keeps the robot's speed and turn rate within its limits (TEB EdgeVelocity and
// EdgeVelocityHolonomic; mission_spec.md §1.5).
//
// What it is for: one window per band segment (knots i, i+1 and the time step ΔT_i), every segment
// of the robot band. With v, ω, vx, vy of hanav::plugins::terms (band_kinematics.hpp) and
// ε = the planner's penalty_epsilon:
//
//   diff_drive  r0 = √weight_x     · penalty_bound_to_interval(v, −max_vel_x_backwards, max_vel_x, ε)
//               r1 = √weight_theta · penalty_bound_to_interval(ω, max_vel_theta, ε)
//   holonomic   r0 = √weight_x     · penalty_bound_to_interval(vx, −max_vel_x_backwards, max_vel_x, ε)
//               r1 = √weight_y     · penalty_bound_to_interval(vy, max_vel_y, 0)
//               r2 = √weight_theta · penalty_bound_to_interval(ω, max_vel_theta, ε)
//
// The limits are the robot profile's (PluginHost::robot()). The holonomic form is CoHAN's, with ε
// on vx and none on vy; upstream TEB later dropped ε on vx and added max_vel_trans (not modelled).
// CoHAN adds this edge once per human band (mission_spec.md §2.6 Q1); hanav adds it once, as TEB.
// The Jacobian is analytic (TEB's is numeric). The penalty itself is terms::VelocityPenalty, shared
// with `human_velocity`.
#pragma once

#include "hanav/params.hpp"
#include "hanav/term.hpp"
#include "terms/common/velocity_penalty.hpp"

namespace hanav::plugins {

class VelocityTerm final : public Term {
 public:
  using Variant = terms::MotionVariant;

  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  Status prepare(const TermCycle& cycle) override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;
  bool evaluate_constraints(const TermInput& input, std::span<double> g, double* jacobian) const override;

  [[nodiscard]] Variant variant() const { return penalty_.variant(); }

 private:
  terms::VelocityPenalty penalty_;  // the limits of the robot profile (terms/common/velocity_penalty.hpp)
};

}  // namespace hanav::plugins
