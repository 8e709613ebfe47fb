#include "terms/common/velocity_penalty.hpp"

#include <algorithm>
#include <cmath>

#include "hanav/sdk/penalties.hpp"
#include "terms/common/penalty_derivatives.hpp"

namespace hanav::plugins::terms {

namespace {
bool finite_limit(double v) { return std::isfinite(v) && v >= 0.0; }
}  // namespace

bool VelocityLimits::valid() const {
  return finite_limit(max_x) && finite_limit(max_x_backwards) && finite_limit(max_y) && finite_limit(max_theta);
}

void VelocityPenalty::configure(MotionVariant variant, const VelocityLimits& limits, const ComponentWeights& weights,
                                bool exact_arc_length) {
  variant_ = variant;
  limits_ = limits;
  exact_arc_length_ = exact_arc_length;
  sqrt_weight_x_ = std::sqrt(weights.x);
  sqrt_weight_y_ = std::sqrt(weights.y);
  sqrt_weight_theta_ = std::sqrt(weights.theta);
}

// Upper and lower bound of each speed as g <= 0, for constrained solvers (e.g. ipopt).
bool VelocityPenalty::evaluate_constraints(const Knot& a, const Knot& b, std::span<double> g, double* jacobian) const {
  int row = 0;
  const auto bound = [&](const SegmentValue& value, double upper, double lower) {
    g[static_cast<std::size_t>(row)] = value.value - upper;  // value <= upper
    if (jacobian != nullptr) write_row(jacobian, row, 1.0, value);
    ++row;
    g[static_cast<std::size_t>(row)] = lower - value.value;  // value >= lower
    if (jacobian != nullptr) write_row(jacobian, row, -1.0, value);
    ++row;
  };
  if (variant_ == MotionVariant::kDiffDrive) {
    bound(signed_speed(a, b, exact_arc_length_), limits_.max_x, -limits_.max_x_backwards);
  } else {
    const BodyVelocity v = body_velocity(a, b);
    bound(v.vx, limits_.max_x, -limits_.max_x_backwards);
    bound(v.vy, limits_.max_y, -limits_.max_y);
  }
  bound(turn_rate(a, b), limits_.max_theta, -limits_.max_theta);
  for (const double v : g)
    if (!std::isfinite(v)) return false;
  return true;
}

bool VelocityPenalty::evaluate(const Knot& a, const Knot& b, const Heading& heading_a, std::span<double> residuals,
                               double* jacobian) const {
  if (!evaluate_values(a, b, heading_a, residuals)) return false;
  if (jacobian == nullptr) return true;
  // A penalty is zero exactly where its slope is: only rows with a non-zero residual have a gradient
  // (the speed and turn rate are recomputed with it, to the same values); the others are zero rows.
  std::fill_n(jacobian, residuals.size() * static_cast<std::size_t>(kColumns), 0.0);
  const double epsilon = epsilon_;
  const int theta_row = variant_ == MotionVariant::kHolonomic ? 2 : 1;
  if (residuals[static_cast<std::size_t>(theta_row)] != 0.0) {
    const SegmentValue omega = turn_rate(a, b);
    write_row(jacobian, theta_row,
              sqrt_weight_theta_ * penalty_bound_to_interval_derivative(omega.value, limits_.max_theta, epsilon),
              omega);
  }
  if (variant_ == MotionVariant::kDiffDrive) {
    if (residuals[0] == 0.0) return true;
    const SegmentValue v = signed_speed(a, b, exact_arc_length_, heading_a);
    write_row(jacobian, 0,
              sqrt_weight_x_ *
                  penalty_bound_to_interval_derivative(v.value, -limits_.max_x_backwards, limits_.max_x, epsilon),
              v);
  } else {
    if (residuals[0] == 0.0 && residuals[1] == 0.0) return true;
    const BodyVelocity v = body_velocity(a, b, heading_a);
    if (residuals[0] != 0.0) {
      write_row(jacobian, 0,
                sqrt_weight_x_ *
                    penalty_bound_to_interval_derivative(v.vx.value, -limits_.max_x_backwards, limits_.max_x, epsilon),
                v.vx);
    }
    if (residuals[1] != 0.0) {
      write_row(jacobian, 1, sqrt_weight_y_ * penalty_bound_to_interval_derivative(v.vy.value, limits_.max_y, 0.0),
                v.vy);
    }
  }
  return true;
}

// The residuals alone (and all of them for a trial step): the same values as the gradient forms give.
bool VelocityPenalty::evaluate_values(const Knot& a, const Knot& b, const Heading& heading_a,
                                      std::span<double> residuals) const {
  const double omega = turn_rate_value(a, b);
  const int theta_row = variant_ == MotionVariant::kHolonomic ? 2 : 1;
  residuals[static_cast<std::size_t>(theta_row)] =
      sqrt_weight_theta_ * sdk::penalty_bound_to_interval(omega, limits_.max_theta, epsilon_);
  if (variant_ == MotionVariant::kDiffDrive) {
    const double v = signed_speed_value(a, b, exact_arc_length_, heading_a);
    residuals[0] =
        sqrt_weight_x_ * sdk::penalty_bound_to_interval(v, -limits_.max_x_backwards, limits_.max_x, epsilon_);
  } else {
    const BodyVelocityValue v = body_velocity_value(a, b, heading_a);
    residuals[0] =
        sqrt_weight_x_ * sdk::penalty_bound_to_interval(v.vx, -limits_.max_x_backwards, limits_.max_x, epsilon_);
    residuals[1] = sqrt_weight_y_ * sdk::penalty_bound_to_interval(v.vy, limits_.max_y, 0.0);
  }
  for (const double r : residuals)
    if (!std::isfinite(r)) return false;
  return true;
}

}  // namespace hanav::plugins::terms
