#include "acceleration_term.hpp"

#include <string>

namespace hanav::plugins {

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
  const terms::AccelerationLimits limits{.x = robot.acc_lim_x, .y = robot.acc_lim_y, .theta = robot.acc_lim_theta};
  if (!limits.valid()) {
    return Status::invalid(std::string(host.instance_name()) +
                           ": the robot's acc_lim_x, acc_lim_y and acc_lim_theta must be finite numbers >= 0");
  }
  const std::string& variant = params.string("variant");
  const bool holonomic_robot = robot.max_vel_y > 0.0 && robot.acc_lim_y > 0.0;
  penalty_.configure(
      part_,
      variant == "holonomic" || (variant == "auto" && holonomic_robot) ? Variant::kHolonomic : Variant::kDiffDrive,
      limits, {.x = params.real("weight_x"), .y = params.real("weight_y"), .theta = params.real("weight_theta")},
      params.boolean("exact_arc_length"));
  return Status::ok();
}

TermSignature AccelerationTerm::signature() const {
  TermPlacement placement = TermPlacement::kEveryWindow;
  if (part_ == AccelerationPart::kStart) placement = TermPlacement::kStart;
  if (part_ == AccelerationPart::kGoal) placement = TermPlacement::kGoal;
  return {.bands = TermBands::kRobot,
          .window = penalty_.window(),
          .residuals = penalty_.rows(),
          .placement = placement,
          .analytic_jacobian = true,
          .constraint_rows = penalty_.constraint_rows()};
}

Status AccelerationTerm::prepare(const TermCycle& cycle) {
  penalty_.set_epsilon(cycle.penalty_epsilon);
  boundary_velocity_ = part_ == AccelerationPart::kGoal ? cycle.goal_velocity : cycle.start_velocity;
  return Status::ok();
}

bool AccelerationTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  return penalty_.evaluate(input.robot, boundary_velocity_, residuals, jacobian);
}

bool AccelerationTerm::evaluate_constraints(const TermInput& input, std::span<double> g, double* jacobian) const {
  return penalty_.evaluate_constraints(input.robot, boundary_velocity_, g, jacobian);
}

}  // namespace hanav::plugins
