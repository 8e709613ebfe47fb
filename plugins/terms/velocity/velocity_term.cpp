#include "velocity_term.hpp"

#include <string>

#include "terms/common/band_kinematics.hpp"

namespace hanav::plugins {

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
  const terms::VelocityLimits limits{.max_x = robot.max_vel_x,
                                     .max_x_backwards = robot.max_vel_x_backwards,
                                     .max_y = robot.max_vel_y,
                                     .max_theta = robot.max_vel_theta};
  if (!limits.valid()) {
    return Status::invalid(std::string(host.instance_name()) +
                           ": the robot's max_vel_x, max_vel_x_backwards, max_vel_y and max_vel_theta must be finite "
                           "numbers >= 0");
  }
  const std::string& variant = params.string("variant");
  const bool holonomic = variant == "holonomic" || (variant == "auto" && robot.holonomic());
  penalty_.configure(holonomic ? Variant::kHolonomic : Variant::kDiffDrive, limits,
                     {.x = params.real("weight_x"), .y = params.real("weight_y"), .theta = params.real("weight_theta")},
                     params.boolean("exact_arc_length"));
  return Status::ok();
}

TermSignature VelocityTerm::signature() const {
  return {.bands = TermBands::kRobot,
          .window = 2,
          .residuals = penalty_.rows(),
          .placement = TermPlacement::kEveryWindow,
          .analytic_jacobian = true,
          .constraint_rows = penalty_.constraint_rows()};
}

// Hard limits as signed constraints g <= 0 (for constrained solvers, e.g. ipopt): upper and lower
// bound of each speed, without TEB's penalty epsilon.
bool VelocityTerm::evaluate_constraints(const TermInput& input, std::span<double> g, double* jacobian) const {
  return penalty_.evaluate_constraints(input.robot[0], input.robot[1], g, jacobian);
}

Status VelocityTerm::prepare(const TermCycle& cycle) {
  penalty_.set_epsilon(cycle.penalty_epsilon);
  return Status::ok();
}

bool VelocityTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  const Knot& a = input.robot[0];
  return penalty_.evaluate(a, input.robot[1], terms::heading_of(a), residuals, jacobian);
}

}  // namespace hanav::plugins
