#include "terms/common/acceleration_penalty.hpp"

#include <algorithm>
#include <cmath>

#include "hanav/sdk/penalties.hpp"
#include "terms/common/penalty_derivatives.hpp"

namespace hanav::plugins::terms {

namespace {
template <int Knots>
WindowValue<Knots> constant(double value) {
  WindowValue<Knots> c;
  c.value = value;
  return c;
}

// The time a difference quotient divides by: Σ ΔT of the window's first `steps` knots, clamped
// like every divisor (band_kinematics.hpp).
template <int Knots>
WindowValue<Knots> duration(std::span<const Knot> knots, int steps) {
  double sum = 0.0;
  for (int k = 0; k < steps; ++k) sum += knots[static_cast<std::size_t>(k)].dt;
  const GuardedTimeStep guarded = guarded_time_step(sum);
  WindowValue<Knots> t;
  t.value = guarded.value;
  for (int k = 0; k < steps; ++k) t.gradient[column(k, kDt)] = guarded.derivative;
  return t;
}

// factor · (second − first) / time, with its gradient.
template <int Knots>
WindowValue<Knots> rate_of_change(const WindowValue<Knots>& first, const WindowValue<Knots>& second, double factor,
                                  const WindowValue<Knots>& time) {
  WindowValue<Knots> out;
  out.value = factor * (second.value - first.value) / time.value;
  for (int k = 0; k < WindowValue<Knots>::kColumns; ++k) {
    out.gradient[k] =
        factor * (second.gradient[k] - first.gradient[k]) / time.value - out.value / time.value * time.gradient[k];
  }
  return out;
}

// r = scale · penalty_bound_to_interval(value, limit, epsilon), and its Jacobian row.
template <int Knots>
void bound(const WindowValue<Knots>& value, double limit, double epsilon, double scale, int row,
           std::span<double> residuals, double* jacobian, bool constraint) {
  if (constraint) {
    // Signed hard-constraint form (evaluate_constraints): -limit <= value <= limit, no epsilon.
    residuals[static_cast<std::size_t>(2 * row)] = value.value - limit;
    residuals[static_cast<std::size_t>(2 * row + 1)] = -limit - value.value;
    if (jacobian != nullptr) {
      write_row(jacobian, 2 * row, 1.0, value);
      write_row(jacobian, 2 * row + 1, -1.0, value);
    }
    return;
  }
  residuals[static_cast<std::size_t>(row)] = scale * sdk::penalty_bound_to_interval(value.value, limit, epsilon);
  if (jacobian != nullptr) {
    write_row(jacobian, row, scale * penalty_bound_to_interval_derivative(value.value, limit, epsilon), value);
  }
}

// rate_of_change(...).value alone, the same arithmetic: factor · (second − first) / time.
double rate_of_change_value(double first, double second, double factor, double time) {
  return factor * (second - first) / time;
}

bool finite_limit(double v) { return std::isfinite(v) && v >= 0.0; }
}  // namespace

bool AccelerationLimits::valid() const { return finite_limit(x) && finite_limit(y) && finite_limit(theta); }

void AccelerationPenalty::configure(AccelerationPart part, MotionVariant variant, const AccelerationLimits& limits,
                                    const ComponentWeights& weights, bool exact_arc_length) {
  part_ = part;
  variant_ = variant;
  exact_arc_length_ = exact_arc_length;
  acc_lim_x_ = limits.x;
  acc_lim_y_ = limits.y;
  acc_lim_theta_ = limits.theta;
  sqrt_weight_x_ = std::sqrt(weights.x);
  sqrt_weight_y_ = std::sqrt(weights.y);
  sqrt_weight_theta_ = std::sqrt(weights.theta);
}

bool AccelerationPenalty::evaluate(std::span<const Knot> knots, const Twist2D& boundary, std::span<double> residuals,
                                   double* jacobian) const {
  const bool interior = part_ == AccelerationPart::kInterior;
  // The segments' first headings, shared by the values and the gradients (and, through the memo,
  // with the next window: its first knot is this window's second).
  const Heading headings[2] = {heading_(knots[0]), interior ? heading_(knots[1]) : Heading{}};
  if (interior) {
    evaluate_interior_values(knots, headings, residuals);
  } else {
    evaluate_boundary_values(knots, boundary, headings, residuals);
  }
  for (const double r : residuals)
    if (!std::isfinite(r)) return false;
  if (jacobian == nullptr) return true;
  // A penalty is zero exactly where its slope is, so only the rows with a non-zero residual have a
  // gradient to compute (rewriting their residuals with the same values); the others are zero rows.
  std::fill_n(jacobian, residuals.size() * static_cast<std::size_t>(kKnotSize * (interior ? 3 : 2)), 0.0);
  unsigned active = 0;
  for (std::size_t r = 0; r < residuals.size(); ++r)
    if (residuals[r] != 0.0) active |= 1u << r;
  if (active == 0) return true;
  return interior ? evaluate_interior(knots, headings, residuals, jacobian, false, active)
                  : evaluate_boundary(knots, boundary, headings, residuals, jacobian, false, active);
}

bool AccelerationPenalty::evaluate_constraints(std::span<const Knot> knots, const Twist2D& boundary,
                                               std::span<double> g, double* jacobian) const {
  const bool interior = part_ == AccelerationPart::kInterior;
  const Heading headings[2] = {heading_of(knots[0]), interior ? heading_of(knots[1]) : Heading{}};
  const bool ok = interior ? evaluate_interior(knots, headings, g, jacobian, true)
                           : evaluate_boundary(knots, boundary, headings, g, jacobian, true);
  if (!ok) return false;
  for (const double v : g)
    if (!std::isfinite(v)) return false;
  return true;
}

bool AccelerationPenalty::evaluate_interior(std::span<const Knot> knots, const Heading* headings,
                                            std::span<double> residuals, double* jacobian, bool constraint,
                                            unsigned rows) const {
  const Knot& k0 = knots[0];
  const Knot& k1 = knots[1];
  const Knot& k2 = knots[2];
  const WindowValue<3> time = duration<3>(knots, 2);
  const int theta_row = variant_ == MotionVariant::kHolonomic ? 2 : 1;
  const auto wanted = [rows](int row) { return (rows >> row & 1u) != 0; };
  if (wanted(theta_row)) {
    const WindowValue<3> alpha =
        rate_of_change(embed<3>(turn_rate(k0, k1), 0), embed<3>(turn_rate(k1, k2), 1), 2.0, time);
    bound(alpha, acc_lim_theta_, epsilon_, sqrt_weight_theta_, theta_row, residuals, jacobian, constraint);
  }
  if (variant_ == MotionVariant::kDiffDrive) {
    if (!wanted(0)) return true;
    const WindowValue<3> a =
        rate_of_change(embed<3>(signed_speed(k0, k1, exact_arc_length_, headings[0]), 0),
                       embed<3>(signed_speed(k1, k2, exact_arc_length_, headings[1]), 1), 2.0, time);
    bound(a, acc_lim_x_, epsilon_, sqrt_weight_x_, 0, residuals, jacobian, constraint);
  } else {
    if (!wanted(0) && !wanted(1)) return true;
    const BodyVelocity v1 = body_velocity(k0, k1, headings[0]);
    const BodyVelocity v2 = body_velocity(k1, k2, headings[1]);
    if (wanted(0)) {
      bound(rate_of_change(embed<3>(v1.vx, 0), embed<3>(v2.vx, 1), 2.0, time), acc_lim_x_, epsilon_, sqrt_weight_x_, 0,
            residuals, jacobian, constraint);
    }
    if (wanted(1)) {
      bound(rate_of_change(embed<3>(v1.vy, 0), embed<3>(v2.vy, 1), 2.0, time), acc_lim_y_, epsilon_, sqrt_weight_y_, 1,
            residuals, jacobian, constraint);
    }
  }
  return true;
}

bool AccelerationPenalty::evaluate_boundary(std::span<const Knot> knots, const Twist2D& boundary,
                                            const Heading* headings, std::span<double> residuals, double* jacobian,
                                            bool constraint, unsigned rows) const {
  const Knot& k0 = knots[0];
  const Knot& k1 = knots[1];
  const WindowValue<2> time = duration<2>(knots, 1);
  const bool start = part_ == AccelerationPart::kStart;
  // Start: from the measured velocity to the segment's; goal: from the segment's to the goal velocity.
  const auto quotient = [&](const SegmentValue& segment, double at_boundary) {
    return start ? rate_of_change(constant<2>(at_boundary), segment, 1.0, time)
                 : rate_of_change(segment, constant<2>(at_boundary), 1.0, time);
  };
  const int theta_row = variant_ == MotionVariant::kHolonomic ? 2 : 1;
  const auto wanted = [rows](int row) { return (rows >> row & 1u) != 0; };
  if (wanted(theta_row)) {
    bound(quotient(turn_rate(k0, k1), boundary.omega), acc_lim_theta_, epsilon_, sqrt_weight_theta_, theta_row,
          residuals, jacobian, constraint);
  }
  if (variant_ == MotionVariant::kDiffDrive) {
    if (!wanted(0)) return true;
    bound(quotient(signed_speed(k0, k1, exact_arc_length_, headings[0]), boundary.vx), acc_lim_x_, epsilon_,
          sqrt_weight_x_, 0, residuals, jacobian, constraint);
  } else {
    if (!wanted(0) && !wanted(1)) return true;
    const BodyVelocity v = body_velocity(k0, k1, headings[0]);
    if (wanted(0)) {
      bound(quotient(v.vx, boundary.vx), acc_lim_x_, epsilon_, sqrt_weight_x_, 0, residuals, jacobian, constraint);
    }
    if (wanted(1)) {
      bound(quotient(v.vy, boundary.vy), acc_lim_y_, epsilon_, sqrt_weight_y_, 1, residuals, jacobian, constraint);
    }
  }
  return true;
}

// The residuals of evaluate_interior / evaluate_boundary (penalty form) alone, for trial steps: the
// same values in the same order of operations, without the 12-column gradients.
void AccelerationPenalty::evaluate_interior_values(std::span<const Knot> knots, const Heading* headings,
                                                   std::span<double> residuals) const {
  const Knot& k0 = knots[0];
  const Knot& k1 = knots[1];
  const Knot& k2 = knots[2];
  const double time = guarded_time_step(0.0 + k0.dt + k1.dt).value;  // duration<3>(knots, 2)
  const int theta_row = variant_ == MotionVariant::kHolonomic ? 2 : 1;
  const auto penalty = [&](double value, double limit, double scale) {
    return scale * sdk::penalty_bound_to_interval(value, limit, epsilon_);
  };
  const double alpha = rate_of_change_value(turn_rate_value(k0, k1), turn_rate_value(k1, k2), 2.0, time);
  residuals[static_cast<std::size_t>(theta_row)] = penalty(alpha, acc_lim_theta_, sqrt_weight_theta_);
  if (variant_ == MotionVariant::kDiffDrive) {
    const double a = rate_of_change_value(signed_speed_value(k0, k1, exact_arc_length_, headings[0]),
                                          signed_speed_value(k1, k2, exact_arc_length_, headings[1]), 2.0, time);
    residuals[0] = penalty(a, acc_lim_x_, sqrt_weight_x_);
  } else {
    const BodyVelocityValue v1 = body_velocity_value(k0, k1, headings[0]);
    const BodyVelocityValue v2 = body_velocity_value(k1, k2, headings[1]);
    residuals[0] = penalty(rate_of_change_value(v1.vx, v2.vx, 2.0, time), acc_lim_x_, sqrt_weight_x_);
    residuals[1] = penalty(rate_of_change_value(v1.vy, v2.vy, 2.0, time), acc_lim_y_, sqrt_weight_y_);
  }
}

void AccelerationPenalty::evaluate_boundary_values(std::span<const Knot> knots, const Twist2D& boundary,
                                                   const Heading* headings, std::span<double> residuals) const {
  const Knot& k0 = knots[0];
  const Knot& k1 = knots[1];
  const double time = guarded_time_step(0.0 + k0.dt).value;  // duration<2>(knots, 1)
  const bool start = part_ == AccelerationPart::kStart;
  const auto quotient = [&](double segment, double at_boundary) {
    return start ? rate_of_change_value(at_boundary, segment, 1.0, time)
                 : rate_of_change_value(segment, at_boundary, 1.0, time);
  };
  const auto penalty = [&](double value, double limit, double scale) {
    return scale * sdk::penalty_bound_to_interval(value, limit, epsilon_);
  };
  const int theta_row = variant_ == MotionVariant::kHolonomic ? 2 : 1;
  residuals[static_cast<std::size_t>(theta_row)] =
      penalty(quotient(turn_rate_value(k0, k1), boundary.omega), acc_lim_theta_, sqrt_weight_theta_);
  if (variant_ == MotionVariant::kDiffDrive) {
    residuals[0] = penalty(quotient(signed_speed_value(k0, k1, exact_arc_length_, headings[0]), boundary.vx),
                           acc_lim_x_, sqrt_weight_x_);
  } else {
    const BodyVelocityValue v = body_velocity_value(k0, k1, headings[0]);
    residuals[0] = penalty(quotient(v.vx, boundary.vx), acc_lim_x_, sqrt_weight_x_);
    residuals[1] = penalty(quotient(v.vy, boundary.vy), acc_lim_y_, sqrt_weight_y_);
  }
}

}  // namespace hanav::plugins::terms
