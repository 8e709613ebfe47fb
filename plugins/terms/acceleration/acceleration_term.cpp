#include "acceleration_term.hpp"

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
  const bool ok = part_ == AccelerationPart::kInterior ? evaluate_interior(input, residuals, jacobian, false)
                                                       : evaluate_boundary(input, residuals, jacobian, false);
  if (!ok) return false;
  for (const double r : residuals)
    if (!std::isfinite(r)) return false;
  return true;
}

bool AccelerationTerm::evaluate_constraints(const TermInput& input, std::span<double> g, double* jacobian) const {
  const bool ok = part_ == AccelerationPart::kInterior ? evaluate_interior(input, g, jacobian, true)
                                                       : evaluate_boundary(input, g, jacobian, true);
  if (!ok) return false;
  for (const double v : g)
    if (!std::isfinite(v)) return false;
  return true;
}

bool AccelerationTerm::evaluate_interior(const TermInput& input, std::span<double> residuals, double* jacobian,
                                         bool constraint) const {
  const Knot& k0 = input.robot[0];
  const Knot& k1 = input.robot[1];
  const Knot& k2 = input.robot[2];
  const WindowValue<3> time = duration<3>(input.robot, 2);
  const int theta_row = variant_ == Variant::kHolonomic ? 2 : 1;
  const WindowValue<3> alpha =
      rate_of_change(embed<3>(terms::turn_rate(k0, k1), 0), embed<3>(terms::turn_rate(k1, k2), 1), 2.0, time);
  bound(alpha, acc_lim_theta_, epsilon_, sqrt_weight_theta_, theta_row, residuals, jacobian, constraint);
  if (variant_ == Variant::kDiffDrive) {
    const WindowValue<3> a = rate_of_change(embed<3>(terms::signed_speed(k0, k1, exact_arc_length_), 0),
                                            embed<3>(terms::signed_speed(k1, k2, exact_arc_length_), 1), 2.0, time);
    bound(a, acc_lim_x_, epsilon_, sqrt_weight_x_, 0, residuals, jacobian, constraint);
  } else {
    const terms::BodyVelocity v1 = terms::body_velocity(k0, k1);
    const terms::BodyVelocity v2 = terms::body_velocity(k1, k2);
    bound(rate_of_change(embed<3>(v1.vx, 0), embed<3>(v2.vx, 1), 2.0, time), acc_lim_x_, epsilon_, sqrt_weight_x_, 0,
          residuals, jacobian, constraint);
    bound(rate_of_change(embed<3>(v1.vy, 0), embed<3>(v2.vy, 1), 2.0, time), acc_lim_y_, epsilon_, sqrt_weight_y_, 1,
          residuals, jacobian, constraint);
  }
  return true;
}

bool AccelerationTerm::evaluate_boundary(const TermInput& input, std::span<double> residuals, double* jacobian,
                                         bool constraint) const {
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
  bound(quotient(terms::turn_rate(k0, k1), boundary_velocity_.omega), acc_lim_theta_, epsilon_, sqrt_weight_theta_,
        theta_row, residuals, jacobian, constraint);
  if (variant_ == Variant::kDiffDrive) {
    bound(quotient(terms::signed_speed(k0, k1, exact_arc_length_), boundary_velocity_.vx), acc_lim_x_, epsilon_,
          sqrt_weight_x_, 0, residuals, jacobian, constraint);
  } else {
    const terms::BodyVelocity v = terms::body_velocity(k0, k1);
    bound(quotient(v.vx, boundary_velocity_.vx), acc_lim_x_, epsilon_, sqrt_weight_x_, 0, residuals, jacobian, constraint);
    bound(quotient(v.vy, boundary_velocity_.vy), acc_lim_y_, epsilon_, sqrt_weight_y_, 1, residuals, jacobian, constraint);
  }
  return true;
}

}  // namespace hanav::plugins
