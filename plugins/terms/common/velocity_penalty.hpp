// The velocity limits of one band segment as TEB penalties, shared by the robot's `velocity` term
// and the humans' `human_velocity` term: one implementation, the limits handed in by the term (the
// robot profile, or a human term's parameters).
//
// What it is for: TEB EdgeVelocity / EdgeVelocityHolonomic (mission_spec.md §1.5; CoHAN
// `g2o_types/edge_velocity.h`) and the limit part of HATEB EdgeVelocityHuman /
// EdgeVelocityHolonomicHuman (§2.2). On the segment a → b (ΔT = a.dt), with v, ω, vx, vy of
// band_kinematics.hpp and ε the planner's penalty_epsilon:
//
//   diff_drive  r0 = √weight_x     · penalty_bound_to_interval(v, −max_x_backwards, max_x, ε)
//               r1 = √weight_theta · penalty_bound_to_interval(ω, max_theta, ε)
//   holonomic   r0 = √weight_x     · penalty_bound_to_interval(vx, −max_x_backwards, max_x, ε)
//               r1 = √weight_y     · penalty_bound_to_interval(vy, max_y, 0)
//               r2 = √weight_theta · penalty_bound_to_interval(ω, max_theta, ε)
//
//   VelocityPenalty penalty;
//   penalty.configure(MotionVariant::kDiffDrive, limits, weights, /*exact_arc_length=*/false);  // cold
//   penalty.set_epsilon(cycle.penalty_epsilon);                                                  // prepare
//   penalty.evaluate(a, b, heading_of(a), residuals.first(penalty.rows()), jacobian);           // hot
//
// The Jacobian rows have the 8 columns of one segment (term.hpp order); a term that appends rows of
// its own (human_velocity's nominal speed) writes them after rows(). Without a Jacobian only the
// value forms run, so residuals are bit for bit the same with and without one.
#pragma once

#include <cstdint>
#include <span>

#include "hanav/term.hpp"
#include "terms/common/band_kinematics.hpp"

namespace hanav::plugins::terms {

// Differential drive (signed speed along the heading) or holonomic (body-frame vx, vy).
enum class MotionVariant : std::uint8_t { kDiffDrive, kHolonomic };

struct VelocityLimits {
  double max_x = 0.0;            // m/s forward
  double max_x_backwards = 0.0;  // m/s, a positive number
  double max_y = 0.0;            // m/s sideways (holonomic)
  double max_theta = 0.0;        // rad/s
  // All finite and >= 0.
  [[nodiscard]] bool valid() const;
};

// Relative weights of the components (TEB weight_max_vel_x / _y / _theta).
struct ComponentWeights {
  double x = 1.0;
  double y = 1.0;
  double theta = 1.0;
};

class VelocityPenalty {
 public:
  static constexpr int kColumns = 2 * kKnotSize;  // one segment

  void configure(MotionVariant variant, const VelocityLimits& limits, const ComponentWeights& weights,
                 bool exact_arc_length);
  void set_epsilon(double epsilon) { epsilon_ = epsilon; }

  [[nodiscard]] MotionVariant variant() const { return variant_; }
  [[nodiscard]] bool exact_arc_length() const { return exact_arc_length_; }
  [[nodiscard]] int rows() const { return variant_ == MotionVariant::kHolonomic ? 3 : 2; }
  [[nodiscard]] int constraint_rows() const { return 2 * rows(); }

  // Hot. `residuals.size() == rows()`; `jacobian` null or rows() x kColumns. `heading_a` =
  // heading_of(a). False if a residual is not finite.
  bool evaluate(const Knot& a, const Knot& b, const Heading& heading_a, std::span<double> residuals,
                double* jacobian) const;
  // The limits as signed constraints g <= 0 (upper and lower bound of each speed, no ε, no
  // weights), `g.size() == constraint_rows()`.
  bool evaluate_constraints(const Knot& a, const Knot& b, std::span<double> g, double* jacobian) const;

 private:
  bool evaluate_values(const Knot& a, const Knot& b, const Heading& heading_a, std::span<double> residuals) const;

  MotionVariant variant_ = MotionVariant::kDiffDrive;
  bool exact_arc_length_ = false;
  VelocityLimits limits_;
  double sqrt_weight_x_ = 1.0;
  double sqrt_weight_y_ = 1.0;
  double sqrt_weight_theta_ = 1.0;
  double epsilon_ = 0.1;  // TermCycle's default until the first prepare
};

}  // namespace hanav::plugins::terms
