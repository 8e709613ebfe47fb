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
//
// Residual-only evaluation (a term called with a null Jacobian, e.g. for a solver's trial step) uses
// the `..._value` forms: the same arithmetic in the same order without the gradient, so a residual
// is bit for bit the same with and without a Jacobian request (the term conformance suite checks it).
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>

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

// normalize_angle (hanav/types.hpp), bit for bit, without its fmod when no wrap is needed: fmod is
// exact, so fmod(angle + π, 2π) is angle + π itself whenever that lies in (0, 2π).
inline double wrapped_angle(double angle) {
  constexpr double kPi = std::numbers::pi;
  const double shifted = angle + kPi;
  if (shifted > 0.0 && shifted < 2.0 * kPi) return shifted - kPi;
  return normalize_angle(angle);
}

// cos and sin of a knot's heading: the only transcendental work of the speed helpers, so a term
// that needs a speed's value and, sometimes, its gradient computes them once and passes them to both.
struct Heading {
  double cos = 1.0;
  double sin = 0.0;
};
inline Heading heading_of(const Knot& k) { return {std::cos(k.theta), std::sin(k.theta)}; }

// heading_of with a one-entry memo, for a term whose consecutive windows share a knot (window i's
// last knot is window i + 1's first, and the band problem evaluates a term's windows in order): over
// a pass through the band, each heading is then computed once per term instead of once per window
// that reads it. The result is heading_of's, bit for bit (the key is the exact bit pattern of theta).
// It is mutable state behind a const evaluate: one term instance is not for concurrent evaluation
// (neither is the band problem that calls it).
class HeadingMemo {
 public:
  Heading operator()(const Knot& k) const {
    const auto key = std::bit_cast<std::uint64_t>(k.theta);
    if (!valid_ || key != key_) {
      key_ = key;
      value_ = heading_of(k);
      valid_ = true;
    }
    return value_;
  }

 private:
  mutable std::uint64_t key_ = 0;
  mutable Heading value_;
  mutable bool valid_ = false;
};

namespace detail {
// The arc-length factor g(Δθ) = u / sin u, u = Δθ/2, and g'(Δθ) (see segment_length).
struct ArcFactor {
  double g = 1.0;
  double g_prime = 0.0;
};
template <bool kGradient>
inline ArcFactor arc_factor(double turn) {
  const double u = 0.5 * turn;
  ArcFactor f;
  if (std::abs(u) < 1e-4) {
    f.g = 1.0 + u * u / 6.0;
    if constexpr (kGradient) f.g_prime = u / 6.0;
  } else {
    const double s = std::sin(u);
    f.g = u / s;
    if constexpr (kGradient) f.g_prime = (s - u * std::cos(u)) / (2.0 * s * s);
  }
  return f;
}
}  // namespace detail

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
  if (!exact_arc_length) return length;
  const double turn = wrapped_angle(b.theta - a.theta);
  if (turn == 0.0) return length;
  // L = chord · g(Δθ) with g = u / sin u, u = Δθ/2 (TEB: |Δθ · chord / (2 sin(Δθ/2))|; g > 0 for
  // |u| ≤ π/2). g'(Δθ) = (sin u − u cos u) / (2 sin² u); near 0 the series g ≈ 1 + u²/6, g' ≈ u/6.
  const detail::ArcFactor f = detail::arc_factor<true>(turn);
  for (double& entry : length.gradient) entry *= f.g;
  length.gradient[column(0, kTheta)] -= chord * f.g_prime;
  length.gradient[column(1, kTheta)] += chord * f.g_prime;
  length.value = chord * f.g;
  return length;
}

// segment_length(a, b, exact_arc_length).value.
inline double segment_length_value(const Knot& a, const Knot& b, bool exact_arc_length) {
  const double chord = planar_norm(b.x - a.x, b.y - a.y);
  if (!exact_arc_length) return chord;
  const double turn = wrapped_angle(b.theta - a.theta);
  if (turn == 0.0) return chord;
  return chord * detail::arc_factor<false>(turn).g;
}

// TEB's signed speed: the length over the time step, signed by a steep sigmoid of the forward
// component of Δs in a's heading.
// `heading_a` = heading_of(a).
inline SegmentValue signed_speed(const Knot& a, const Knot& b, bool exact_arc_length, const Heading& heading_a) {
  const SegmentValue length = segment_length(a, b, exact_arc_length);
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double c = heading_a.cos;
  const double s = heading_a.sin;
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

inline SegmentValue signed_speed(const Knot& a, const Knot& b, bool exact_arc_length) {
  return signed_speed(a, b, exact_arc_length, heading_of(a));
}

// signed_speed(a, b, exact_arc_length).value.
inline double signed_speed_value(const Knot& a, const Knot& b, bool exact_arc_length, const Heading& heading_a) {
  const double length = segment_length_value(a, b, exact_arc_length);
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double forward = dx * heading_a.cos + dy * heading_a.sin;
  return length * sdk::fast_sigmoid(100.0 * forward) / guarded_time_step(a.dt).value;
}
inline double signed_speed_value(const Knot& a, const Knot& b, bool exact_arc_length) {
  return signed_speed_value(a, b, exact_arc_length, heading_of(a));
}

// ω = normalize(b.theta − a.theta) / a.dt.
inline SegmentValue turn_rate(const Knot& a, const Knot& b) {
  const GuardedTimeStep dt = guarded_time_step(a.dt);
  SegmentValue omega;
  omega.value = wrapped_angle(b.theta - a.theta) / dt.value;
  omega.gradient[column(0, kTheta)] = -1.0 / dt.value;
  omega.gradient[column(1, kTheta)] = 1.0 / dt.value;
  omega.gradient[column(0, kDt)] = -omega.value / dt.value * dt.derivative;
  return omega;
}

// turn_rate(a, b).value.
inline double turn_rate_value(const Knot& a, const Knot& b) {
  return wrapped_angle(b.theta - a.theta) / guarded_time_step(a.dt).value;
}

// Velocity in a's body frame (holonomic robots): forward vx, left vy.
struct BodyVelocity {
  SegmentValue vx;
  SegmentValue vy;
};
inline BodyVelocity body_velocity(const Knot& a, const Knot& b, const Heading& heading_a) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double c = heading_a.cos;
  const double s = heading_a.sin;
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
inline BodyVelocity body_velocity(const Knot& a, const Knot& b) { return body_velocity(a, b, heading_of(a)); }

// body_velocity(a, b) without the gradients: {vx, vy}.
struct BodyVelocityValue {
  double vx = 0.0;
  double vy = 0.0;
};
inline BodyVelocityValue body_velocity_value(const Knot& a, const Knot& b, const Heading& heading_a) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double c = heading_a.cos;
  const double s = heading_a.sin;
  const double inv = 1.0 / guarded_time_step(a.dt).value;
  return {(c * dx + s * dy) * inv, (-s * dx + c * dy) * inv};
}
inline BodyVelocityValue body_velocity_value(const Knot& a, const Knot& b) {
  return body_velocity_value(a, b, heading_of(a));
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
