// `human_velocity` term: keeps a human's speed and turn rate within human limits and its speed near
// the human's nominal speed (HATEB EdgeVelocityHuman / EdgeVelocityHolonomicHuman; mission_spec.md
// §2.2; CoHAN `g2o_types/edge_velocity.h`).
//
// What it is for: one window per segment of every human band (knots i, i+1 and ΔT_i). The limit
// residuals are the robot `velocity` term's (terms::VelocityPenalty) with the limits of this term's
// parameters (CoHAN max_human_vel_*); after them, with `use_elastic_velocity`, one more residual
// pulls the speed towards the nominal speed of the window's human:
//
//   diff_drive  r0, r1 as `velocity`;            r2 = √weight_nominal · |nominal − v|     (v signed)
//   holonomic   r0, r1, r2 as `velocity`;         r3 = √weight_nominal · |nominal − ‖Δs‖ / ΔT|
//
// nominal = max(min_nominal_speed, BandedHuman::nominal_speed) of cycle.banded_humans[human_index],
// read in prepare (CoHAN: the moving average of the tracked speed, floored at 0.3). `variant: auto`
// is holonomic iff max_human_vel_y > 0 (CoHAN AddEdgesVelocityForHumans). The Jacobian is analytic
// (CoHAN's is numeric); |·| takes its + branch at 0.
#pragma once

#include <span>
#include <vector>

#include "hanav/params.hpp"
#include "hanav/term.hpp"
#include "terms/common/velocity_penalty.hpp"

namespace hanav::plugins {

class HumanVelocityTerm final : public Term {
 public:
  using Variant = terms::MotionVariant;

  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  Status prepare(const TermCycle& cycle) override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;

  [[nodiscard]] Variant variant() const { return penalty_.variant(); }
  // The nominal speed the last prepare gave the human band `human_index` (the floor for an unknown one).
  [[nodiscard]] double nominal_speed(int human_index) const;

 private:
  terms::VelocityPenalty penalty_;  // the limit rows, with this term's limits
  bool elastic_ = true;
  double sqrt_weight_nominal_ = 1.0;
  double min_nominal_speed_ = 0.3;
  std::vector<double> nominal_;  // per human band (TermCycle::banded_humans order)
};

}  // namespace hanav::plugins
