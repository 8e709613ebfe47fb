// Geometry of a robot–human window, with gradients, shared by the social terms (human_robot_safety,
// ttc, ttc_plus, relative_velocity, visibility, human_human_safety).
//
// What it is for: CoHAN's social edges (mission_spec.md §2.3; [CP] `g2o_types/edge_human_robot_*.h`)
// read robot knot i (and i+1) and human knot i (and i+1) and compute, in the map frame,
//
//   P   = p_h,i − p_r,i                          (robot → human)
//   v_r = (p_r,i+1 − p_r,i) / ΔT_r,i             v_h = (p_h,i+1 − p_h,i) / ΔT_h,i
//
// `PairSegments` holds these six numbers for a window of two knots per band (kRobotAndHuman,
// window 2; Jacobian columns robot knot i, robot knot i+1, human knot i, human knot i+1, each
// (x, y, theta, dt)), and `write_pair_row` turns the gradient of a scalar over them,
// d q / d(Px, Py, v_r,x, v_r,y, v_h,x, v_h,y), into one Jacobian row of 16 columns. ΔT is clamped as
// in band_kinematics.hpp (guarded_time_step), so zero time steps give finite values.
//
// `pair_time_to_collision` is CoHAN's time to collision of such a window (C = P, V = v_r − v_h,
// discs of summed radius R; [CP] `g2o_types/edge_human_robot_ttc.h`) through the one formula of
// hanav/sdk/social.hpp, with its gradient; `scale_by_inverse_square_distance` is CoHAN's optional
// alpha / ‖C‖² scaling of a TTC penalty (scale_human_robot_ttc(plus)_c).
//
// Also here: HATEB's penaltyBoundFromBelowQuad ([CP] `g2o_types/penalties.h`, mission_spec.md §1.2)
// and its derivative, and kMinSocialDistance, the smallest distance a social term divides by.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

#include "hanav/sdk/social.hpp"
#include "hanav/term.hpp"
#include "terms/common/band_kinematics.hpp"

namespace hanav::plugins::terms {

// m, the smallest robot–human distance a social cost divides by (coincident robot and human).
inline constexpr double kMinSocialDistance = 1e-3;

// HATEB penaltyBoundFromBelowQuad: (a+ε−v)² + (a+ε−v) below a+ε, else 0.
inline double penalty_bound_from_below_quad(double v, double a, double epsilon) {
  if (v >= a + epsilon) return 0.0;
  const double gap = a + epsilon - v;
  return gap * gap + gap;
}
inline double penalty_bound_from_below_quad_derivative(double v, double a, double epsilon) {
  if (v >= a + epsilon) return 0.0;
  return -(2.0 * (a + epsilon - v) + 1.0);
}

// The six quantities of a window-2 robot–human window (see the header comment), and the guarded
// time steps they were divided by.
struct PairSegments {
  double px = 0.0;
  double py = 0.0;
  double vrx = 0.0;
  double vry = 0.0;
  double vhx = 0.0;
  double vhy = 0.0;
  GuardedTimeStep robot_dt;
  GuardedTimeStep human_dt;
  // False if a knot held NaN or inf (a term then reports a numeric failure).
  [[nodiscard]] bool finite() const {
    return std::isfinite(px) && std::isfinite(py) && std::isfinite(vrx) && std::isfinite(vry) && std::isfinite(vhx) &&
           std::isfinite(vhy);
  }
};

// `robot` and `human` hold knots i, i+1 of each band. The same arithmetic whether or not a
// gradient is written later, so residuals are bit for bit the same with and without a Jacobian.
inline PairSegments pair_segments(std::span<const Knot> robot, std::span<const Knot> human) {
  PairSegments s;
  s.robot_dt = guarded_time_step(robot[0].dt);
  s.human_dt = guarded_time_step(human[0].dt);
  s.px = human[0].x - robot[0].x;
  s.py = human[0].y - robot[0].y;
  s.vrx = (robot[1].x - robot[0].x) / s.robot_dt.value;
  s.vry = (robot[1].y - robot[0].y) / s.robot_dt.value;
  s.vhx = (human[1].x - human[0].x) / s.human_dt.value;
  s.vhy = (human[1].y - human[0].y) / s.human_dt.value;
  return s;
}

// Gradient of a scalar q over the pair quantities, in the order of PairSegments.
struct PairGradient {
  double px = 0.0;
  double py = 0.0;
  double vrx = 0.0;
  double vry = 0.0;
  double vhx = 0.0;
  double vhy = 0.0;
};

inline constexpr int kPairColumns = 4 * kKnotSize;  // robot i, robot i+1, human i, human i+1

// Writes scale · d q / d(knot variables) as row `row` of a row-major Jacobian of 16 columns.
inline void write_pair_row(double* jacobian, int row, double scale, const PairSegments& s, const PairGradient& g) {
  double* out = jacobian + static_cast<std::ptrdiff_t>(row) * kPairColumns;
  std::fill_n(out, kPairColumns, 0.0);
  const double inv_r = 1.0 / s.robot_dt.value;
  const double inv_h = 1.0 / s.human_dt.value;
  out[column(0, kX)] = scale * (-g.px - g.vrx * inv_r);
  out[column(0, kY)] = scale * (-g.py - g.vry * inv_r);
  out[column(0, kDt)] = scale * (-(g.vrx * s.vrx + g.vry * s.vry) * inv_r * s.robot_dt.derivative);
  out[column(1, kX)] = scale * (g.vrx * inv_r);
  out[column(1, kY)] = scale * (g.vry * inv_r);
  out[column(2, kX)] = scale * (g.px - g.vhx * inv_h);
  out[column(2, kY)] = scale * (g.py - g.vhy * inv_h);
  out[column(2, kDt)] = scale * (-(g.vhx * s.vhx + g.vhy * s.vhy) * inv_h * s.human_dt.derivative);
  out[column(3, kX)] = scale * (g.vhx * inv_h);
  out[column(3, kY)] = scale * (g.vhy * inv_h);
}

// CoHAN's TTC of the window: 0 if the discs overlap, +inf if they never touch. `gradient`, if not
// null, receives its gradient over the pair quantities (zero where it is 0 or +inf).
inline double pair_time_to_collision(const PairSegments& s, double combined_radius, PairGradient* gradient) {
  // hanav::sdk::disc_time_to_collision takes r = p_r − p_h = −C and v = v_r − v_h = V.
  double g[4];
  const double t = sdk::disc_time_to_collision(-s.px, -s.py, s.vrx - s.vhx, s.vry - s.vhy, combined_radius,
                                               sdk::DiscOverlap::kZero, gradient != nullptr ? g : nullptr);
  if (gradient != nullptr) *gradient = {-g[0], -g[1], g[2], g[3], -g[2], -g[3]};
  return t;
}

// q · alpha / ‖P‖² (‖P‖ floored at kMinSocialDistance), and, if `gradient` is not null, its
// gradient from q's, `dq`.
inline double scale_by_inverse_square_distance(double q, double alpha, const PairSegments& s, PairGradient* gradient,
                                               PairGradient dq) {
  const double floor_sq = kMinSocialDistance * kMinSocialDistance;
  const double raw_sq = s.px * s.px + s.py * s.py;
  const double distance_sq = std::max(raw_sq, floor_sq);
  const double k = alpha / distance_sq;
  if (gradient != nullptr) {
    // d(q k) = k dq + q dk, dk/dP = −2 alpha P / ‖P‖⁴ (0 on the floor)
    const double dk = raw_sq > floor_sq ? -2.0 * k / distance_sq : 0.0;
    *gradient = {k * dq.px + q * dk * s.px, k * dq.py + q * dk * s.py, k * dq.vrx, k * dq.vry, k * dq.vhx, k * dq.vhy};
  }
  return q * k;
}

}  // namespace hanav::plugins::terms
