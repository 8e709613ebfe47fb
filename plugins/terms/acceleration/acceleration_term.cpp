#include "acceleration_term.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hanav/sdk/penalties.hpp"
#include "terms/common/band_kinematics.hpp"
#include "terms/common/penalty_derivatives.hpp"

namespace hanav::plugins {

namespace {
using terms::column;
using terms::embed;
using terms::kDt;
using terms::WindowValue;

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
  const terms::GuardedTimeStep guarded = terms::guarded_time_step(sum);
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
      terms::write_row(jacobian, 2 * row, 1.0, value);
      terms::write_row(jacobian, 2 * row + 1, -1.0, value);
    }
    return;
  }
  residuals[static_cast<std::size_t>(row)] = scale * sdk::penalty_bound_to_interval(value.value, limit, epsilon);
  if (jacobian != nullptr) {
    terms::write_row(jacobian, row, scale * terms::penalty_bound_to_interval_derivative(value.value, limit, epsilon),
                     value);
  }
}

// rate_of_change(...).value alone, the same arithmetic: factor · (second − first) / time.
double rate_of_change_value(double first, double second, double factor, double time) {
  return factor * (second - first) / time;
}

bool finite_limit(double v) { return std::isfinite(v) && v >= 0.0; }
}  // namespace

ParamSchema AccelerationTerm::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::string("variant", "auto")
                 .one_of({"auto", "diff_drive", "holonomic"})
                 .doc("auto: holonomic iff the robot's max_vel_y > 0 and acc_lim_y > 0 (CoHAN AddEdgesAcceleration)"));
  schema.add(ParamSpec::real("weight_x", 1.0)
                 .at_least(0.0)
                 .doc("relative weight of the forward-acceleration residual (TEB weight_acc_lim_x)"));
  schema.add(ParamSpec::real("weight_y", 1.0)
                 .at_least(0.0)
                 .doc("relative weight of the sideways-acceleration residual, holonomic only (TEB weight_acc_lim_y)"));
  schema.add(ParamSpec::real("weight_theta", 1.0)
                 .at_least(0.0)
                 .doc("relative weight of the angular-acceleration residual (TEB weight_acc_lim_theta)"));
  schema.add(
      ParamSpec::boolean("exact_arc_length", false)
          .doc("diff_drive: speeds from the arc through both headings instead of the chord (TEB exact_arc_length)"));
  return schema;
}

Status AccelerationTerm::configure(const Params& params, PluginHost& host) {
  const RobotLimits& robot = host.robot();
  if (!finite_limit(robot.acc_lim_x) || !finite_limit(robot.acc_lim_y) || !finite_limit(robot.acc_lim_theta)) {
    return Status::invalid(std::string(host.instance_name()) +
                           ": the robot's acc_lim_x, acc_lim_y and acc_lim_theta must be finite numbers >= 0");
  }
  const std::string& variant = params.string("variant");
  const bool holonomic_robot = robot.max_vel_y > 0.0 && robot.acc_lim_y > 0.0;
  variant_ =
      variant == "holonomic" || (variant == "auto" && holonomic_robot) ? Variant::kHolonomic : Variant::kDiffDrive;
  exact_arc_length_ = params.boolean("exact_arc_length");
  acc_lim_x_ = robot.acc_lim_x;
  acc_lim_y_ = robot.acc_lim_y;
  acc_lim_theta_ = robot.acc_lim_theta;
  sqrt_weight_x_ = std::sqrt(params.real("weight_x"));
  sqrt_weight_y_ = std::sqrt(params.real("weight_y"));
  sqrt_weight_theta_ = std::sqrt(params.real("weight_theta"));
  return Status::ok();
}

TermSignature AccelerationTerm::signature() const {
  TermPlacement placement = TermPlacement::kEveryWindow;
  if (part_ == AccelerationPart::kStart) placement = TermPlacement::kStart;
  if (part_ == AccelerationPart::kGoal) placement = TermPlacement::kGoal;
  return {.bands = TermBands::kRobot,
          .window = part_ == AccelerationPart::kInterior ? 3 : 2,
          .residuals = variant_ == Variant::kHolonomic ? 3 : 2,
          .placement = placement,
          .analytic_jacobian = true,
          .constraint_rows = 2 * (variant_ == Variant::kHolonomic ? 3 : 2)};
}

Status AccelerationTerm::prepare(const TermCycle& cycle) {
  epsilon_ = cycle.penalty_epsilon;
  boundary_velocity_ = part_ == AccelerationPart::kGoal ? cycle.goal_velocity : cycle.start_velocity;
  return Status::ok();
}

bool AccelerationTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  const bool interior = part_ == AccelerationPart::kInterior;
  // The segments' first headings, shared by the values and the gradients (and, through the memo,
  // with the next window: its first knot is this window's second).
  const terms::Heading headings[2] = {heading_(input.robot[0]), interior ? heading_(input.robot[1]) : terms::Heading{}};
  if (interior) {
    evaluate_interior_values(input, headings, residuals);
  } else {
    evaluate_boundary_values(input, headings, residuals);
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
  return interior ? evaluate_interior(input, headings, residuals, jacobian, false, active)
                  : evaluate_boundary(input, headings, residuals, jacobian, false, active);
}

bool AccelerationTerm::evaluate_constraints(const TermInput& input, std::span<double> g, double* jacobian) const {
  const bool interior = part_ == AccelerationPart::kInterior;
  const terms::Heading headings[2] = {terms::heading_of(input.robot[0]),
                                      interior ? terms::heading_of(input.robot[1]) : terms::Heading{}};
  const bool ok = interior ? evaluate_interior(input, headings, g, jacobian, true)
                           : evaluate_boundary(input, headings, g, jacobian, true);
  if (!ok) return false;
  for (const double v : g)
    if (!std::isfinite(v)) return false;
  return true;
}

bool AccelerationTerm::evaluate_interior(const TermInput& input, const terms::Heading* headings,
                                         std::span<double> residuals, double* jacobian, bool constraint,
                                         unsigned rows) const {
  const Knot& k0 = input.robot[0];
  const Knot& k1 = input.robot[1];
  const Knot& k2 = input.robot[2];
  const WindowValue<3> time = duration<3>(input.robot, 2);
  const int theta_row = variant_ == Variant::kHolonomic ? 2 : 1;
  const auto wanted = [rows](int row) { return (rows >> row & 1u) != 0; };
  if (wanted(theta_row)) {
    const WindowValue<3> alpha =
        rate_of_change(embed<3>(terms::turn_rate(k0, k1), 0), embed<3>(terms::turn_rate(k1, k2), 1), 2.0, time);
    bound(alpha, acc_lim_theta_, epsilon_, sqrt_weight_theta_, theta_row, residuals, jacobian, constraint);
  }
  if (variant_ == Variant::kDiffDrive) {
    if (!wanted(0)) return true;
    const WindowValue<3> a =
        rate_of_change(embed<3>(terms::signed_speed(k0, k1, exact_arc_length_, headings[0]), 0),
                       embed<3>(terms::signed_speed(k1, k2, exact_arc_length_, headings[1]), 1), 2.0, time);
    bound(a, acc_lim_x_, epsilon_, sqrt_weight_x_, 0, residuals, jacobian, constraint);
  } else {
    if (!wanted(0) && !wanted(1)) return true;
    const terms::BodyVelocity v1 = terms::body_velocity(k0, k1, headings[0]);
    const terms::BodyVelocity v2 = terms::body_velocity(k1, k2, headings[1]);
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

bool AccelerationTerm::evaluate_boundary(const TermInput& input, const terms::Heading* headings,
                                         std::span<double> residuals, double* jacobian, bool constraint,
                                         unsigned rows) const {
  const Knot& k0 = input.robot[0];
  const Knot& k1 = input.robot[1];
  const WindowValue<2> time = duration<2>(input.robot, 1);
  const bool start = part_ == AccelerationPart::kStart;
  // Start: from the measured velocity to the segment's; goal: from the segment's to the goal velocity.
  const auto quotient = [&](const terms::SegmentValue& segment, double boundary) {
    return start ? rate_of_change(constant<2>(boundary), segment, 1.0, time)
                 : rate_of_change(segment, constant<2>(boundary), 1.0, time);
  };
  const int theta_row = variant_ == Variant::kHolonomic ? 2 : 1;
  const auto wanted = [rows](int row) { return (rows >> row & 1u) != 0; };
  if (wanted(theta_row)) {
    bound(quotient(terms::turn_rate(k0, k1), boundary_velocity_.omega), acc_lim_theta_, epsilon_, sqrt_weight_theta_,
          theta_row, residuals, jacobian, constraint);
  }
  if (variant_ == Variant::kDiffDrive) {
    if (!wanted(0)) return true;
    bound(quotient(terms::signed_speed(k0, k1, exact_arc_length_, headings[0]), boundary_velocity_.vx), acc_lim_x_,
          epsilon_, sqrt_weight_x_, 0, residuals, jacobian, constraint);
  } else {
    if (!wanted(0) && !wanted(1)) return true;
    const terms::BodyVelocity v = terms::body_velocity(k0, k1, headings[0]);
    if (wanted(0)) {
      bound(quotient(v.vx, boundary_velocity_.vx), acc_lim_x_, epsilon_, sqrt_weight_x_, 0, residuals, jacobian,
            constraint);
    }
    if (wanted(1)) {
      bound(quotient(v.vy, boundary_velocity_.vy), acc_lim_y_, epsilon_, sqrt_weight_y_, 1, residuals, jacobian,
            constraint);
    }
  }
  return true;
}

// The residuals of evaluate_interior / evaluate_boundary (penalty form) alone, for trial steps: the
// same values in the same order of operations, without the 12-column gradients.
void AccelerationTerm::evaluate_interior_values(const TermInput& input, const terms::Heading* headings,
                                                std::span<double> residuals) const {
  const Knot& k0 = input.robot[0];
  const Knot& k1 = input.robot[1];
  const Knot& k2 = input.robot[2];
  const double time = terms::guarded_time_step(0.0 + k0.dt + k1.dt).value;  // duration<3>(robot, 2)
  const int theta_row = variant_ == Variant::kHolonomic ? 2 : 1;
  const auto penalty = [&](double value, double limit, double scale) {
    return scale * sdk::penalty_bound_to_interval(value, limit, epsilon_);
  };
  const double alpha = rate_of_change_value(terms::turn_rate_value(k0, k1), terms::turn_rate_value(k1, k2), 2.0, time);
  residuals[static_cast<std::size_t>(theta_row)] = penalty(alpha, acc_lim_theta_, sqrt_weight_theta_);
  if (variant_ == Variant::kDiffDrive) {
    const double a = rate_of_change_value(terms::signed_speed_value(k0, k1, exact_arc_length_, headings[0]),
                                          terms::signed_speed_value(k1, k2, exact_arc_length_, headings[1]), 2.0, time);
    residuals[0] = penalty(a, acc_lim_x_, sqrt_weight_x_);
  } else {
    const terms::BodyVelocityValue v1 = terms::body_velocity_value(k0, k1, headings[0]);
    const terms::BodyVelocityValue v2 = terms::body_velocity_value(k1, k2, headings[1]);
    residuals[0] = penalty(rate_of_change_value(v1.vx, v2.vx, 2.0, time), acc_lim_x_, sqrt_weight_x_);
    residuals[1] = penalty(rate_of_change_value(v1.vy, v2.vy, 2.0, time), acc_lim_y_, sqrt_weight_y_);
  }
}

void AccelerationTerm::evaluate_boundary_values(const TermInput& input, const terms::Heading* headings,
                                                std::span<double> residuals) const {
  const Knot& k0 = input.robot[0];
  const Knot& k1 = input.robot[1];
  const double time = terms::guarded_time_step(0.0 + k0.dt).value;  // duration<2>(robot, 1)
  const bool start = part_ == AccelerationPart::kStart;
  const auto quotient = [&](double segment, double boundary) {
    return start ? rate_of_change_value(boundary, segment, 1.0, time)
                 : rate_of_change_value(segment, boundary, 1.0, time);
  };
  const auto penalty = [&](double value, double limit, double scale) {
    return scale * sdk::penalty_bound_to_interval(value, limit, epsilon_);
  };
  const int theta_row = variant_ == Variant::kHolonomic ? 2 : 1;
  residuals[static_cast<std::size_t>(theta_row)] =
      penalty(quotient(terms::turn_rate_value(k0, k1), boundary_velocity_.omega), acc_lim_theta_, sqrt_weight_theta_);
  if (variant_ == Variant::kDiffDrive) {
    residuals[0] =
        penalty(quotient(terms::signed_speed_value(k0, k1, exact_arc_length_, headings[0]), boundary_velocity_.vx),
                acc_lim_x_, sqrt_weight_x_);
  } else {
    const terms::BodyVelocityValue v = terms::body_velocity_value(k0, k1, headings[0]);
    residuals[0] = penalty(quotient(v.vx, boundary_velocity_.vx), acc_lim_x_, sqrt_weight_x_);
    residuals[1] = penalty(quotient(v.vy, boundary_velocity_.vy), acc_lim_y_, sqrt_weight_y_);
  }
}

}  // namespace hanav::plugins
