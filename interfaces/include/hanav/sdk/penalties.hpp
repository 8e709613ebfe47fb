// TEB penalty functions (mission_spec.md §1.2, after teb_local_planner `g2o_types/penalties.h`).
// Each returns a non-negative residual that is zero inside the allowed region shrunk by `epsilon`.
#pragma once

#include <cmath>

namespace hanav::sdk {

// Symmetric interval [-a, a].
inline double penalty_bound_to_interval(double v, double a, double epsilon) {
  if (v < -a + epsilon) return -v - (a - epsilon);
  if (v <= a - epsilon) return 0.0;
  return v - (a - epsilon);
}

// Interval [a, b].
inline double penalty_bound_to_interval(double v, double a, double b, double epsilon) {
  if (v < a + epsilon) return -v + (a + epsilon);
  if (v <= b - epsilon) return 0.0;
  return v - (b - epsilon);
}

inline double penalty_bound_from_below(double v, double a, double epsilon) {
  return v >= a + epsilon ? 0.0 : -v + (a + epsilon);
}

inline double penalty_bound_from_above(double v, double a, double epsilon) {
  return v <= a - epsilon ? 0.0 : v - (a - epsilon);
}

// x / (1 + |x|), used by TEB to give speeds a sign (mission_spec.md §1.2).
inline double fast_sigmoid(double x) { return x / (1.0 + std::abs(x)); }

}  // namespace hanav::sdk
