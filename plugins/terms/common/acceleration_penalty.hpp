// The acceleration limits of a band window as TEB penalties, shared by the robot's `acceleration`
// terms and the humans' `human_acceleration` terms: one implementation, the limits and the boundary
// velocity handed in by the term (the robot profile and TermCycle, or a human term's parameters and
// BandedHuman::start_velocity).
//
// What it is for: TEB EdgeAcceleration / EdgeAccelerationStart / EdgeAccelerationGoal and their
// Holonomic variants (mission_spec.md §1.5; CoHAN `g2o_types/edge_acceleration.h`), and HATEB's
// EdgeAccelerationHuman(+Start) / EdgeAccelerationHolonomicHuman (§2.2), which are the same edges
// with the human limits:
//
//   interior  window 3 (s_i, s_i+1, s_i+2, ΔT_i, ΔT_i+1): a = 2 (v2 − v1) / (ΔT_i + ΔT_i+1)
//   start     window 2 at knot 0 (s_0, s_1, ΔT_0), v1 = the boundary velocity: a = (v2 − v1) / ΔT_0
//   goal      window 2 ending at the last knot, v2 = the boundary velocity: a = (v2 − v1) / ΔT_n−2
//
// v and ω per segment are signed_speed and turn_rate (band_kinematics.hpp); α is the same quotient
// of ω. With ε the planner's penalty_epsilon:
//
//   diff_drive  r0 = √weight_x · pBTI(a, limit_x, ε), r1 = √weight_theta · pBTI(α, limit_theta, ε)
//   holonomic   body-frame vx, vy of each segment in its own first knot's frame (body_velocity):
//               r0 = √weight_x · pBTI(a_x, limit_x, ε), r1 = √weight_y · pBTI(a_y, limit_y, ε),
//               r2 = √weight_theta · pBTI(α, limit_theta, ε)
//
// The boundary velocity is a body-frame twist (vx, vy, omega) of the band's first (start) or last
// (goal) knot; the diff-drive form uses vx and omega. Residuals always come from the value forms;
// with a Jacobian only rows with a non-zero residual get a gradient (a TEB penalty is zero exactly
// where its slope is), so residuals are bit for bit the same with and without one.
#pragma once

#include <cstdint>
#include <span>

#include "hanav/term.hpp"
#include "terms/common/band_kinematics.hpp"
#include "terms/common/velocity_penalty.hpp"

namespace hanav::plugins::terms {

enum class AccelerationPart : std::uint8_t { kInterior, kStart, kGoal };

struct AccelerationLimits {
  double x = 0.0;      // m/s² forward
  double y = 0.0;      // m/s² sideways (holonomic)
  double theta = 0.0;  // rad/s²
  // All finite and >= 0.
  [[nodiscard]] bool valid() const;
};

class AccelerationPenalty {
 public:
  void configure(AccelerationPart part, MotionVariant variant, const AccelerationLimits& limits,
                 const ComponentWeights& weights, bool exact_arc_length);
  void set_epsilon(double epsilon) { epsilon_ = epsilon; }

  [[nodiscard]] AccelerationPart part() const { return part_; }
  [[nodiscard]] MotionVariant variant() const { return variant_; }
  [[nodiscard]] int window() const { return part_ == AccelerationPart::kInterior ? 3 : 2; }
  [[nodiscard]] int rows() const { return variant_ == MotionVariant::kHolonomic ? 3 : 2; }
  [[nodiscard]] int constraint_rows() const { return 2 * rows(); }

  // Hot. `knots`: window() consecutive knots of one band; `boundary`: the start or goal velocity
  // (unused inside the band); `residuals.size() == rows()`; `jacobian` null or rows() x
  // 4·window() doubles. False if a residual is not finite.
  bool evaluate(std::span<const Knot> knots, const Twist2D& boundary, std::span<double> residuals,
                double* jacobian) const;
  // Each limit as two signed constraints g <= 0 (no ε, no weights); `g.size() == constraint_rows()`.
  bool evaluate_constraints(std::span<const Knot> knots, const Twist2D& boundary, std::span<double> g,
                            double* jacobian) const;

 private:
  // `constraint`: write the signed form (two rows per limit) instead of the penalties. `rows`: bit r
  // set = compute limit r (theta is the last); the others are left untouched.
  // `headings`: heading_of the window's first knots (two inside the band, one at its ends).
  static constexpr unsigned kAllRows = ~0u;
  bool evaluate_interior(std::span<const Knot> knots, const Heading* headings, std::span<double> residuals,
                         double* jacobian, bool constraint, unsigned rows = kAllRows) const;
  bool evaluate_boundary(std::span<const Knot> knots, const Twist2D& boundary, const Heading* headings,
                         std::span<double> residuals, double* jacobian, bool constraint,
                         unsigned rows = kAllRows) const;
  // The penalty residuals alone (evaluate with a null Jacobian), bit for bit those of the above.
  void evaluate_interior_values(std::span<const Knot> knots, const Heading* headings,
                                std::span<double> residuals) const;
  void evaluate_boundary_values(std::span<const Knot> knots, const Twist2D& boundary, const Heading* headings,
                                std::span<double> residuals) const;

  AccelerationPart part_ = AccelerationPart::kInterior;
  MotionVariant variant_ = MotionVariant::kDiffDrive;
  bool exact_arc_length_ = false;
  double acc_lim_x_ = 0.0;
  double acc_lim_y_ = 0.0;
  double acc_lim_theta_ = 0.0;
  double sqrt_weight_x_ = 1.0;
  double sqrt_weight_y_ = 1.0;
  double sqrt_weight_theta_ = 1.0;
  double epsilon_ = 0.1;  // TermCycle's default until the first prepare
  HeadingMemo heading_;   // heading_of, remembering the last knot's (see band_kinematics.hpp)
};

}  // namespace hanav::plugins::terms
