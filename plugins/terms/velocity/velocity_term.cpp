#include "velocity_term.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hanav/sdk/penalties.hpp"
#include "terms/common/band_kinematics.hpp"
#include "terms/common/penalty_derivatives.hpp"

namespace hanav::plugins {

namespace {
using terms::penalty_bound_to_interval_derivative;
using terms::SegmentValue;
using terms::write_row;

bool finite_limit(double v) { return std::isfinite(v) && v >= 0.0; }
}  // namespace

ParamSchema VelocityTerm::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::string("variant", "auto")
                 .one_of({"auto", "diff_drive", "holonomic"})
                 .doc("auto: holonomic iff the robot's max_vel_y > 0 (TEB: EdgeVelocityHolonomic iff max_vel_y != 0)"));
  schema.add(ParamSpec::real("weight_x", 2.0)
                 .at_least(0.0)
                 .doc("relative weight of the forward-speed residual (TEB weight_max_vel_x)"));
  schema.add(ParamSpec::real("weight_y", 2.0)
                 .at_least(0.0)
                 .doc("relative weight of the sideways-speed residual, holonomic only (TEB weight_max_vel_y)"));
  schema.add(ParamSpec::real("weight_theta", 1.0)
                 .at_least(0.0)
                 .doc("relative weight of the turn-rate residual (TEB weight_max_vel_theta)"));
  schema.add(
      ParamSpec::boolean("exact_arc_length", false)
          .doc("diff_drive: speed from the arc through both headings instead of the chord (TEB exact_arc_length)"));
  return schema;
}

Status VelocityTerm::configure(const Params& params, PluginHost& host) {
  const RobotLimits& robot = host.robot();
  if (!finite_limit(robot.max_vel_x) || !finite_limit(robot.max_vel_x_backwards) || !finite_limit(robot.max_vel_y) ||
      !finite_limit(robot.max_vel_theta)) {
    return Status::invalid(std::string(host.instance_name()) +
                           ": the robot's max_vel_x, max_vel_x_backwards, max_vel_y and max_vel_theta must be finite "
                           "numbers >= 0");
  }
  const std::string& variant = params.string("variant");
  if (variant == "holonomic" || (variant == "auto" && robot.holonomic())) {
    variant_ = Variant::kHolonomic;
  } else {
    variant_ = Variant::kDiffDrive;
  }
  exact_arc_length_ = params.boolean("exact_arc_length");
  max_vel_x_ = robot.max_vel_x;
  max_vel_x_backwards_ = robot.max_vel_x_backwards;
  max_vel_y_ = robot.max_vel_y;
  max_vel_theta_ = robot.max_vel_theta;
  sqrt_weight_x_ = std::sqrt(params.real("weight_x"));
  sqrt_weight_y_ = std::sqrt(params.real("weight_y"));
  sqrt_weight_theta_ = std::sqrt(params.real("weight_theta"));
  return Status::ok();
}

TermSignature VelocityTerm::signature() const {
  return {.bands = TermBands::kRobot,
          .window = 2,
          .residuals = variant_ == Variant::kHolonomic ? 3 : 2,
          .placement = TermPlacement::kEveryWindow,
          .analytic_jacobian = true,
          .constraint_rows = variant_ == Variant::kHolonomic ? 6 : 4};
}

// Hard limits as signed constraints g <= 0 (for constrained solvers, e.g. ipopt): upper and lower
// bound of each speed, without TEB's penalty epsilon.
bool VelocityTerm::evaluate_constraints(const TermInput& input, std::span<double> g, double* jacobian) const {
  const Knot& a = input.robot[0];
  const Knot& b = input.robot[1];
  int row = 0;
  const auto bound = [&](const SegmentValue& value, double upper, double lower) {
    g[static_cast<std::size_t>(row)] = value.value - upper;  // value <= upper
    if (jacobian != nullptr) write_row(jacobian, row, 1.0, value);
    ++row;
    g[static_cast<std::size_t>(row)] = lower - value.value;  // value >= lower
    if (jacobian != nullptr) write_row(jacobian, row, -1.0, value);
    ++row;
  };
  if (variant_ == Variant::kDiffDrive) {
    bound(terms::signed_speed(a, b, exact_arc_length_), max_vel_x_, -max_vel_x_backwards_);
  } else {
    const terms::BodyVelocity v = terms::body_velocity(a, b);
    bound(v.vx, max_vel_x_, -max_vel_x_backwards_);
    bound(v.vy, max_vel_y_, -max_vel_y_);
  }
  bound(terms::turn_rate(a, b), max_vel_theta_, -max_vel_theta_);
  for (const double v : g)
    if (!std::isfinite(v)) return false;
  return true;
}

Status VelocityTerm::prepare(const TermCycle& cycle) {
  epsilon_ = cycle.penalty_epsilon;
  return Status::ok();
}

bool VelocityTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  const Knot& a = input.robot[0];
  const Knot& b = input.robot[1];
  const terms::Heading heading_a = terms::heading_of(a);  // shared by the value and the gradient
  if (!evaluate_values(a, b, heading_a, residuals)) return false;
  if (jacobian == nullptr) return true;
  // A penalty is zero exactly where its slope is: only rows with a non-zero residual have a gradient
  // (the speed and turn rate are recomputed with it, to the same values); the others are zero rows.
  std::fill_n(jacobian, residuals.size() * static_cast<std::size_t>(2 * kKnotSize), 0.0);
  const int theta_row = variant_ == Variant::kHolonomic ? 2 : 1;
  if (residuals[static_cast<std::size_t>(theta_row)] != 0.0) {
    const SegmentValue omega = terms::turn_rate(a, b);
    write_row(jacobian, theta_row,
              sqrt_weight_theta_ * penalty_bound_to_interval_derivative(omega.value, max_vel_theta_, epsilon_), omega);
  }
  if (variant_ == Variant::kDiffDrive) {
    if (residuals[0] == 0.0) return true;
    const SegmentValue v = terms::signed_speed(a, b, exact_arc_length_, heading_a);
    write_row(
        jacobian, 0,
        sqrt_weight_x_ * penalty_bound_to_interval_derivative(v.value, -max_vel_x_backwards_, max_vel_x_, epsilon_), v);
  } else {
    if (residuals[0] == 0.0 && residuals[1] == 0.0) return true;
    const terms::BodyVelocity v = terms::body_velocity(a, b, heading_a);
    if (residuals[0] != 0.0) {
      write_row(jacobian, 0,
                sqrt_weight_x_ *
                    penalty_bound_to_interval_derivative(v.vx.value, -max_vel_x_backwards_, max_vel_x_, epsilon_),
                v.vx);
    }
    if (residuals[1] != 0.0) {
      write_row(jacobian, 1, sqrt_weight_y_ * penalty_bound_to_interval_derivative(v.vy.value, max_vel_y_, 0.0), v.vy);
    }
  }
  return true;
}

// The residuals alone (and all of them for a trial step): the same values as the gradient forms give.
bool VelocityTerm::evaluate_values(const Knot& a, const Knot& b, const terms::Heading& heading_a,
                                   std::span<double> residuals) const {
  const double omega = terms::turn_rate_value(a, b);
  const int theta_row = variant_ == Variant::kHolonomic ? 2 : 1;
  residuals[theta_row] = sqrt_weight_theta_ * sdk::penalty_bound_to_interval(omega, max_vel_theta_, epsilon_);
  if (variant_ == Variant::kDiffDrive) {
    const double v = terms::signed_speed_value(a, b, exact_arc_length_, heading_a);
    residuals[0] = sqrt_weight_x_ * sdk::penalty_bound_to_interval(v, -max_vel_x_backwards_, max_vel_x_, epsilon_);
  } else {
    const terms::BodyVelocityValue v = terms::body_velocity_value(a, b, heading_a);
    residuals[0] = sqrt_weight_x_ * sdk::penalty_bound_to_interval(v.vx, -max_vel_x_backwards_, max_vel_x_, epsilon_);
    residuals[1] = sqrt_weight_y_ * sdk::penalty_bound_to_interval(v.vy, max_vel_y_, 0.0);
  }
  for (const double r : residuals)
    if (!std::isfinite(r)) return false;
  return true;
}

}  // namespace hanav::plugins
