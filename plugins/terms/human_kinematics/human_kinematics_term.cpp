#include "human_kinematics_term.hpp"

#include <cmath>
#include <string>

namespace hanav::plugins {

ParamSchema HumanKinematicsTerm::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::string("model", "non_holonomic")
                 .one_of({"non_holonomic", "holonomic"})
                 .doc("non_holonomic: the diff-drive arc and forward-drive residuals (CoHAN); holonomic: none"));
  schema.add(ParamSpec::real("weight_nh", 1000.0)
                 .at_least(0.0)
                 .doc("relative weight of the arc condition (CoHAN uses the robot's weight_kinematics_nh)"));
  schema.add(ParamSpec::real("weight_forward_drive", 1.0)
                 .at_least(0.0)
                 .doc("relative weight of the backward-walking penalty (CoHAN uses the robot's "
                      "weight_kinematics_forward_drive)"));
  return schema;
}

Status HumanKinematicsTerm::configure(const Params& params, PluginHost& /*host*/) {
  holonomic_ = params.string("model") == "holonomic";
  kinematics_ = {.sqrt_weight_nh = std::sqrt(params.real("weight_nh")),
                 .sqrt_weight_forward_drive = std::sqrt(params.real("weight_forward_drive"))};
  return Status::ok();
}

TermSignature HumanKinematicsTerm::signature() const {
  return {.bands = TermBands::kHuman,
          .window = 2,
          .residuals = holonomic_ ? 0 : 2,
          .placement = TermPlacement::kEveryWindow,
          .analytic_jacobian = true};
}

bool HumanKinematicsTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  if (residuals.empty()) return true;  // holonomic: nothing to evaluate (no window is bound)
  const Knot& a = input.human[0];
  const Knot& b = input.human[1];
  const terms::Heading heading_a = heading_(a);
  const terms::Heading heading_b = heading_(b);
  return kinematics_.evaluate(a, b, heading_a, heading_b, residuals, jacobian);
}

}  // namespace hanav::plugins
