#include "kinematics_diff_drive_term.hpp"

#include <cmath>

namespace hanav::plugins {

ParamSchema KinematicsDiffDriveTerm::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("weight_nh", 1000.0)
                 .at_least(0.0)
                 .doc("relative weight of the non-holonomic arc condition (TEB weight_kinematics_nh)"));
  // CoHAN's PR2 is holonomic and sets weight_kinematics_nh 1.0 (mission_spec.md §1.8): a holonomic
  // robot (max_vel_y > 0) uses this weight instead, so one pipeline serves both kinds of base.
  schema.add(ParamSpec::real("weight_nh_holonomic", 1.0)
                 .at_least(0.0)
                 .doc("weight_nh for a holonomic robot (max_vel_y > 0; CoHAN PR2 weight_kinematics_nh 1.0)"));
  schema.add(ParamSpec::real("weight_forward_drive", 1.0)
                 .at_least(0.0)
                 .doc("relative weight of the backward-motion penalty (TEB weight_kinematics_forward_drive)"));
  return schema;
}

Status KinematicsDiffDriveTerm::configure(const Params& params, PluginHost& host) {
  const double weight_nh = host.robot().holonomic() ? params.real("weight_nh_holonomic") : params.real("weight_nh");
  kinematics_ = {.sqrt_weight_nh = std::sqrt(weight_nh),
                 .sqrt_weight_forward_drive = std::sqrt(params.real("weight_forward_drive"))};
  return Status::ok();
}

TermSignature KinematicsDiffDriveTerm::signature() const {
  return {.bands = TermBands::kRobot,
          .window = 2,
          .residuals = 2,
          .placement = TermPlacement::kEveryWindow,
          .analytic_jacobian = true};
}

bool KinematicsDiffDriveTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  const Knot& a = input.robot[0];
  const Knot& b = input.robot[1];
  const terms::Heading heading_a = heading_(a);
  const terms::Heading heading_b = heading_(b);
  return kinematics_.evaluate(a, b, heading_a, heading_b, residuals, jacobian);
}

}  // namespace hanav::plugins
