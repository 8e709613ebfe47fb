// `human_acceleration`, `human_acceleration_start` terms: keep a human's linear and angular
// acceleration within human limits (HATEB EdgeAccelerationHuman(+Start) and
// EdgeAccelerationHolonomicHuman(+Start); mission_spec.md §2.2; CoHAN `g2o_types/edge_acceleration.h`).
//
// What it is for: the robot `acceleration` terms on every human band, from the same implementation
// (terms::AccelerationPenalty) with the limits of this term's parameters (CoHAN human_acc_lim_*):
//
//   human_acceleration        window 3, every window of a human band: a = 2 (v2 − v1) / (ΔT_i + ΔT_i+1)
//   human_acceleration_start  window 2 at knot 0: a = (v2 − v1) / ΔT_0, v1 = the human's start velocity
//
// The start velocity is BandedHuman::start_velocity (map frame), turned in prepare into the body frame
// of the band's first knot (fixed), as the penalty wants it. There is no goal form: CoHAN never
// constrains a human's goal velocity. `variant: auto` is holonomic iff max_human_vel_y > 0 and
// human_acc_lim_y > 0 (CoHAN AddEdgesAccelerationForHumans). The weights are this term's (CoHAN
// weight_human_acc_lim_*); CoHAN's holonomic human edges use the robot's weight_acc_lim_* instead
// (mission_spec.md §2.6 Q2) — set weight_x/_y/_theta to those to reproduce it.
#pragma once

#include <vector>

#include "hanav/params.hpp"
#include "hanav/term.hpp"
#include "terms/common/acceleration_penalty.hpp"

namespace hanav::plugins {

class HumanAccelerationTerm : public Term {
 public:
  using Variant = terms::MotionVariant;

  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  Status prepare(const TermCycle& cycle) override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;
  bool evaluate_constraints(const TermInput& input, std::span<double> g, double* jacobian) const override;

  [[nodiscard]] Variant variant() const { return penalty_.variant(); }
  [[nodiscard]] terms::AccelerationPart part() const { return part_; }
  // The start velocity of human band `human_index` in the body frame of its first knot, as the last
  // prepare saw it (zero for an unknown band).
  [[nodiscard]] Twist2D start_velocity(int human_index) const;

 protected:
  explicit HumanAccelerationTerm(terms::AccelerationPart part) : part_(part) {}

 private:
  terms::AccelerationPart part_;
  terms::AccelerationPenalty penalty_;  // with this term's limits
  std::vector<Twist2D> start_body_;     // per human band: start velocity in the first knot's frame
};

// HATEB EdgeAccelerationHuman / EdgeAccelerationHolonomicHuman: every three consecutive knots.
class HumanAccelerationInteriorTerm final : public HumanAccelerationTerm {
 public:
  HumanAccelerationInteriorTerm() : HumanAccelerationTerm(terms::AccelerationPart::kInterior) {}
};

// HATEB EdgeAccelerationHumanStart / EdgeAccelerationHolonomicHumanStart: from the start velocity.
class HumanAccelerationStartTerm final : public HumanAccelerationTerm {
 public:
  HumanAccelerationStartTerm() : HumanAccelerationTerm(terms::AccelerationPart::kStart) {}
};

}  // namespace hanav::plugins
