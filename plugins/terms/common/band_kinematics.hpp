// Kinematics of one band segment, with gradients, shared by the velocity and acceleration terms.
//
// What it is for: TEB's velocity and acceleration edges (mission_spec.md §1.2 and §1.5;
// teb_local_planner `g2o_types/edge_velocity.h`, `edge_acceleration.h`) compute the same few
// quantities from two consecutive knots a, b of a band: the signed speed, the turn rate and the
// body-frame velocity. Each helper here returns the value and its gradient over the eight variables
// of the segment, in the Jacobian column order of hanav/term.hpp:
//
//   (a.x, a.y, a.theta, a.dt, b.x, b.y, b.theta, b.dt)        (b.dt never enters: the step is a.dt)
//
// With Δs = (b.x − a.x, b.y − a.y), Δθ = normalize(b.theta − a.theta) and ΔT = a.dt:
//
//   signed_speed  v  = (L / ΔT) · fast_sigmoid(100 · (Δs · (cos a.theta, sin a.theta)))
//                  L = ‖Δs‖, or with exact_arc_length L = ‖Δs‖ · |Δθ / (2 sin(Δθ/2))|
//   turn_rate     ω  = Δθ / ΔT
//   body_velocity vx = ( cos a.theta · Δx + sin a.theta · Δy) / ΔT
//                 vy = (−sin a.theta · Δx + cos a.theta · Δy) / ΔT
//
// Degenerate knots give finite values and gradients: ΔT is clamped to kMinTimeStep before dividing
// (its derivative is then 0, which is also what central differences of the clamped function give),
// and the gradient of ‖Δs‖ at Δs = 0 is taken as 0. The wrap of Δθ at ±π is a jump of the value,
// as in TEB; the gradient is that of the branch.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "hanav/sdk/penalties.hpp"
#include "hanav/term.hpp"
#include "hanav/types.hpp"

namespace hanav::plugins::terms {

inline constexpr double kMinTimeStep = 1e-6;  // s, the smallest ΔT any term divides by

// A value with its gradient over the variables of `Knots` consecutive knots (term.hpp order).
template <int Knots>
struct WindowValue {
  static constexpr int kColumns = kKnotSize * Knots;
  double value = 0.0;
  std::array<double, kColumns> gradient{};
};

using SegmentValue = WindowValue<2>;

// Column of a knot variable inside a window.
enum KnotVariable : int { kX = 0, kY = 1, kTheta = 2, kDt = 3 };
constexpr int column(int knot, KnotVariable variable) { return kKnotSize * knot + variable; }

// A time step used as a divisor: `value` = max(dt, kMinTimeStep); `derivative` = d value / d dt.
struct GuardedTimeStep {
  double value = kMinTimeStep;
  double derivative = 0.0;
};
inline GuardedTimeStep guarded_time_step(double dt) {
  if (dt > kMinTimeStep) return {dt, 1.0};
  return {kMinTimeStep, 0.0};
}

// ‖Δs‖ (or the arc length through both headings, see the header comment).
inline SegmentValue segment_length(const Knot& a, const Knot& b, bool exact_arc_length) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double chord = planar_norm(dx, dy);
  SegmentValue length;
  length.value = chord;
  if (chord > 0.0) {
    length.gradient[column(0, kX)] = -dx / chord;
    length.gradient[column(0, kY)] = -dy / chord;
    length.gradient[column(1, kX)] = dx / chord;
    length.gradient[column(1, kY)] = dy / chord;
  }
  const double turn = normalize_angle(b.theta - a.theta);
  if (!exact_arc_length || turn == 0.0) return length;
  // L = chord · g(Δθ) with g = u / sin u, u = Δθ/2 (TEB: |Δθ · chord / (2 sin(Δθ/2))|; g > 0 for
  // |u| ≤ π/2). g'(Δθ) = (sin u − u cos u) / (2 sin² u); near 0 the series g ≈ 1 + u²/6, g' ≈ u/6.
  const double u = 0.5 * turn;
  double g = 1.0;
  double g_prime = 0.0;
  if (std::abs(u) < 1e-4) {
    g = 1.0 + u * u / 6.0;
    g_prime = u / 6.0;
  } else {
    const double s = std::sin(u);
    g = u / s;
    g_prime = (s - u * std::cos(u)) / (2.0 * s * s);
  }
  for (double& entry : length.gradient) entry *= g;
  length.gradient[column(0, kTheta)] -= chord * g_prime;
  length.gradient[column(1, kTheta)] += chord * g_prime;
  length.value = chord * g;
  return length;
}

// TEB's signed speed: the length over the time step, signed by a steep sigmoid of the forward
// component of Δs in a's heading.
inline SegmentValue signed_speed(const Knot& a, const Knot& b, bool exact_arc_length) {
  const SegmentValue length = segment_length(a, b, exact_arc_length);
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double c = std::cos(a.theta);
  const double s = std::sin(a.theta);
  const double forward = dx * c + dy * s;
  const double sigmoid = sdk::fast_sigmoid(100.0 * forward);
  const double denominator = 1.0 + std::abs(100.0 * forward);
  const double d_sigmoid = 100.0 / (denominator * denominator);  // d sigmoid / d forward
  std::array<double, 8> d_forward{};
  d_forward[column(0, kX)] = -c;
  d_forward[column(0, kY)] = -s;
  d_forward[column(0, kTheta)] = -dx * s + dy * c;
  d_forward[column(1, kX)] = c;
  d_forward[column(1, kY)] = s;

  const GuardedTimeStep dt = guarded_time_step(a.dt);
  SegmentValue speed;
  speed.value = length.value * sigmoid / dt.value;
  for (int k = 0; k < SegmentValue::kColumns; ++k) {
    speed.gradient[k] = (length.gradient[k] * sigmoid + length.value * d_sigmoid * d_forward[k]) / dt.value;
  }
  speed.gradient[column(0, kDt)] = -speed.value / dt.value * dt.derivative;
  return speed;
}

// ω = normalize(b.theta − a.theta) / a.dt.
inline SegmentValue turn_rate(const Knot& a, const Knot& b) {
  const GuardedTimeStep dt = guarded_time_step(a.dt);
  SegmentValue omega;
  omega.value = normalize_angle(b.theta - a.theta) / dt.value;
  omega.gradient[column(0, kTheta)] = -1.0 / dt.value;
  omega.gradient[column(1, kTheta)] = 1.0 / dt.value;
  omega.gradient[column(0, kDt)] = -omega.value / dt.value * dt.derivative;
  return omega;
}

// Velocity in a's body frame (holonomic robots): forward vx, left vy.
struct BodyVelocity {
  SegmentValue vx;
  SegmentValue vy;
};
inline BodyVelocity body_velocity(const Knot& a, const Knot& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double c = std::cos(a.theta);
  const double s = std::sin(a.theta);
  const double forward = c * dx + s * dy;
  const double left = -s * dx + c * dy;
  const GuardedTimeStep dt = guarded_time_step(a.dt);
  const double inv = 1.0 / dt.value;
  BodyVelocity v;
  v.vx.value = forward * inv;
  v.vx.gradient[column(0, kX)] = -c * inv;
  v.vx.gradient[column(0, kY)] = -s * inv;
  v.vx.gradient[column(0, kTheta)] = left * inv;
  v.vx.gradient[column(0, kDt)] = -v.vx.value * inv * dt.derivative;
  v.vx.gradient[column(1, kX)] = c * inv;
  v.vx.gradient[column(1, kY)] = s * inv;
  v.vy.value = left * inv;
  v.vy.gradient[column(0, kX)] = s * inv;
  v.vy.gradient[column(0, kY)] = -c * inv;
  v.vy.gradient[column(0, kTheta)] = -forward * inv;
  v.vy.gradient[column(0, kDt)] = -v.vy.value * inv * dt.derivative;
  v.vy.gradient[column(1, kX)] = -s * inv;
  v.vy.gradient[column(1, kY)] = c * inv;
  return v;
}

// A segment value placed in a wider window, its first knot at `first_knot`.
template <int Knots>
WindowValue<Knots> embed(const SegmentValue& segment, int first_knot) {
  WindowValue<Knots> out;
  out.value = segment.value;
  for (int k = 0; k < SegmentValue::kColumns; ++k) out.gradient[kKnotSize * first_knot + k] = segment.gradient[k];
  return out;
}

// Writes `scale · derivative · gradient` as one row of a term's row-major Jacobian.
template <int Knots>
void write_row(double* jacobian, int row, double scale, const WindowValue<Knots>& value) {
  double* out = jacobian + static_cast<std::ptrdiff_t>(row) * WindowValue<Knots>::kColumns;
  for (int k = 0; k < WindowValue<Knots>::kColumns; ++k) out[k] = scale * value.gradient[k];
}

}  // namespace hanav::plugins::terms
