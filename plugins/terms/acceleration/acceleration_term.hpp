// `acceleration`, `acceleration_start`, `acceleration_goal` terms: keep the robot's linear and
// angular acceleration within its limits (TEB EdgeAcceleration, EdgeAccelerationStart,
// EdgeAccelerationGoal and their Holonomic variants; mission_spec.md §1.5).
//
// What it is for: three plugins from one library, one per TEB edge, so a pipeline lists exactly the
// edges TEB would add (CoHAN: no goal edge with free_goal_vel):
//
//   acceleration        window 3 (s_i, s_i+1, s_i+2, ΔT_i, ΔT_i+1), every window
//                         a = 2 (v2 − v1) / (ΔT_i + ΔT_i+1)
//   acceleration_start  window 2 at knot 0 (s_0, s_1, ΔT_0); v1 = the measured start velocity
//                         a = (v2 − v1) / ΔT_0                      (no factor 2, as TEB)
//   acceleration_goal   window 2 ending at the last knot; v2 = the goal velocity
//                         a = (v2 − v1) / ΔT_n−2
//
// v and ω per segment are hanav::plugins::terms::signed_speed and turn_rate (band_kinematics.hpp);
// the same difference quotients give α from ω. With ε = the planner's penalty_epsilon:
//
//   diff_drive  r0 = √weight_x     · penalty_bound_to_interval(a, acc_lim_x, ε)
//               r1 = √weight_theta · penalty_bound_to_interval(α, acc_lim_theta, ε)
//   holonomic   body-frame vx, vy of each segment in its own first knot's frame (body_velocity):
//               r0 = √weight_x · pBTI(a_x, acc_lim_x, ε), r1 = √weight_y · pBTI(a_y, acc_lim_y, ε),
//               r2 = √weight_theta · pBTI(α, acc_lim_theta, ε)
//
// `variant: auto` is holonomic iff the robot's max_vel_y > 0 and acc_lim_y > 0 (CoHAN
// AddEdgesAcceleration: non-holonomic if max_vel_y == 0 or acc_lim_y == 0). Start and goal velocities
// come from TermCycle (body frame: vx, vy, omega). The Jacobian is analytic (TEB's is numeric). The
// penalties are terms::AccelerationPenalty, shared with `human_acceleration`.
#pragma once

#include "hanav/params.hpp"
#include "hanav/term.hpp"
#include "terms/common/acceleration_penalty.hpp"

namespace hanav::plugins {

using AccelerationPart = terms::AccelerationPart;

class AccelerationTerm : public Term {
 public:
  using Variant = terms::MotionVariant;

  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  Status prepare(const TermCycle& cycle) override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;
  bool evaluate_constraints(const TermInput& input, std::span<double> g, double* jacobian) const override;

  [[nodiscard]] Variant variant() const { return penalty_.variant(); }
  [[nodiscard]] AccelerationPart part() const { return part_; }

 protected:
  explicit AccelerationTerm(AccelerationPart part) : part_(part) {}

 private:
  AccelerationPart part_;
  terms::AccelerationPenalty penalty_;  // the robot profile's limits (terms/common/acceleration_penalty.hpp)
  Twist2D boundary_velocity_;           // start: the measured velocity; goal: the goal velocity
};

// TEB EdgeAcceleration(Holonomic): every three consecutive knots.
class AccelerationInteriorTerm final : public AccelerationTerm {
 public:
  AccelerationInteriorTerm() : AccelerationTerm(AccelerationPart::kInterior) {}
};

// TEB EdgeAccelerationStart(Holonomic): from the measured velocity to the first segment.
class AccelerationStartTerm final : public AccelerationTerm {
 public:
  AccelerationStartTerm() : AccelerationTerm(AccelerationPart::kStart) {}
};

// TEB EdgeAccelerationGoal(Holonomic): from the last segment to the goal velocity.
class AccelerationGoalTerm final : public AccelerationTerm {
 public:
  AccelerationGoalTerm() : AccelerationTerm(AccelerationPart::kGoal) {}
};

}  // namespace hanav::plugins
