// Derivatives of TEB's penalty functions (hanav/sdk/penalties.hpp), for analytic Jacobians.
//
// What it is for: a term that writes r = penalty(v(x)) writes dr/dx = penalty'(v) * dv/dx. TEB's
// penalties are piecewise linear; at a kink these return the slope of the branch the value function
// takes there (teb_local_planner `g2o_types/penalties.h`, the `...Derivative` functions, which the
// SDK header does not provide), so value and derivative always describe the same branch.
#pragma once

#include <cmath>
#include <string>
#include <string_view>

#include "hanav/status.hpp"
#include "hanav/term.hpp"

namespace hanav::plugins::terms {

// d/dv penalty_bound_to_interval(v, a, epsilon), the symmetric interval [-a, a].
inline double penalty_bound_to_interval_derivative(double v, double a, double epsilon) {
  if (v < -a + epsilon) return -1.0;
  if (v <= a - epsilon) return 0.0;
  return 1.0;
}

// d/dv penalty_bound_to_interval(v, a, b, epsilon), the interval [a, b].
inline double penalty_bound_to_interval_derivative(double v, double a, double b, double epsilon) {
  if (v < a + epsilon) return -1.0;
  if (v <= b - epsilon) return 0.0;
  return 1.0;
}

// d/dv penalty_bound_from_below(v, a, epsilon).
inline double penalty_bound_from_below_derivative(double v, double a, double epsilon) {
  return v >= a + epsilon ? 0.0 : -1.0;
}

// d/dv penalty_bound_from_above(v, a, epsilon).
inline double penalty_bound_from_above_derivative(double v, double a, double epsilon) {
  return v <= a - epsilon ? 0.0 : 1.0;
}

// term.hpp allows 1..hanav::kMaxTermResiduals (16) residuals per window; terms with a variable number of parts (obstacles,
// humans) size their slots against this.
inline constexpr int kMaxTermResiduals = hanav::kMaxTermResiduals;

// Configuration check shared by the clearance terms (obstacle, dynamic_obstacle): a usable robot
// radius, and `max_slots` obstacles per knot (two residuals each when inflated) fitting one window.
inline Status check_clearance_setup(std::string_view instance, double robot_radius, int max_slots, bool inflated,
                                    const char* slots_key, const char* per_what) {
  if (!std::isfinite(robot_radius) || robot_radius < 0.0) {
    return Status::invalid(std::string(instance) + ": the robot's footprint_radius must be a finite number >= 0");
  }
  if (max_slots < 1 || max_slots * (inflated ? 2 : 1) > kMaxTermResiduals) {
    return Status::invalid(std::string(instance) + ": " + slots_key + " must be 1..8 (two residuals per " + per_what +
                           " with inflation, at most 16 per window)");
  }
  return Status::ok();
}

}  // namespace hanav::plugins::terms
