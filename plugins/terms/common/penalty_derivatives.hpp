// Derivatives of TEB's penalty functions (hanav/sdk/penalties.hpp), for analytic Jacobians.
//
// What it is for: a term that writes r = penalty(v(x)) writes dr/dx = penalty'(v) * dv/dx. TEB's
// penalties are piecewise linear; at a kink these return the slope of the branch the value function
// takes there (teb_local_planner `g2o_types/penalties.h`, the `...Derivative` functions, which the
// SDK header does not provide), so value and derivative always describe the same branch.
#pragma once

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

}  // namespace hanav::plugins::terms
