#include "human_acceleration_term.hpp"

#include <cmath>
#include <string>

namespace hanav::plugins {

ParamSchema HumanAccelerationTerm::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::string("variant", "auto")
                 .one_of({"auto", "diff_drive", "holonomic"})
                 .doc("auto: holonomic iff max_human_vel_y > 0 and human_acc_lim_y > 0 (CoHAN "
                      "AddEdgesAccelerationForHumans)"));
  schema.add(ParamSpec::real("human_acc_lim_x", 0.6)
                 .unit("m/s^2")
                 .at_least(0.0)
                 .doc("forward acceleration limit (CoHAN 0.6)"));
  schema.add(ParamSpec::real("human_acc_lim_y", 0.3)
                 .unit("m/s^2")
                 .at_least(0.0)
                 .doc("sideways acceleration limit, holonomic only (CoHAN 0.3)"));
  schema.add(ParamSpec::real("human_acc_lim_theta", 0.8)
                 .unit("rad/s^2")
                 .at_least(0.0)
                 .doc("angular acceleration limit (CoHAN 0.8)"));
  schema.add(ParamSpec::real("max_human_vel_y", 0.4)
                 .unit("m/s")
                 .at_least(0.0)
                 .doc("the humans' sideways speed limit, read only by variant auto (CoHAN 0.4)"));
  schema.add(ParamSpec::real("weight_x", 2.0)
                 .at_least(0.0)
                 .doc("relative weight of the forward-acceleration residual (CoHAN weight_human_acc_lim_x)"));
  schema.add(ParamSpec::real("weight_y", 2.0)
                 .at_least(0.0)
                 .doc("relative weight of the sideways-acceleration residual, holonomic only (CoHAN "
                      "weight_human_acc_lim_y)"));
  schema.add(ParamSpec::real("weight_theta", 2.0)
                 .at_least(0.0)
                 .doc("relative weight of the angular-acceleration residual (CoHAN weight_human_acc_lim_theta)"));
  schema.add(
      ParamSpec::boolean("exact_arc_length", false)
          .doc("diff_drive: speeds from the arc through both headings instead of the chord (TEB exact_arc_length)"));
  return schema;
}

Status HumanAccelerationTerm::configure(const Params& params, PluginHost& host) {
  const terms::AccelerationLimits limits{.x = params.real("human_acc_lim_x"),
                                         .y = params.real("human_acc_lim_y"),
                                         .theta = params.real("human_acc_lim_theta")};
  if (!limits.valid()) {
    return Status::invalid(std::string(host.instance_name()) +
                           ": human_acc_lim_x, human_acc_lim_y and human_acc_lim_theta must be finite numbers >= 0");
  }
  const std::string& variant = params.string("variant");
  const bool holonomic_human = params.real("max_human_vel_y") > 0.0 && limits.y > 0.0;
  penalty_.configure(
      part_,
      variant == "holonomic" || (variant == "auto" && holonomic_human) ? Variant::kHolonomic : Variant::kDiffDrive,
      limits, {.x = params.real("weight_x"), .y = params.real("weight_y"), .theta = params.real("weight_theta")},
      params.boolean("exact_arc_length"));
  return Status::ok();
}

TermSignature HumanAccelerationTerm::signature() const {
  return {.bands = TermBands::kHuman,
          .window = penalty_.window(),
          .residuals = penalty_.rows(),
          .placement = part_ == terms::AccelerationPart::kStart ? TermPlacement::kStart : TermPlacement::kEveryWindow,
          .analytic_jacobian = true,
          .constraint_rows = penalty_.constraint_rows()};
}

Status HumanAccelerationTerm::prepare(const TermCycle& cycle) {
  penalty_.set_epsilon(cycle.penalty_epsilon);
  start_body_.clear();
  for (const BandedHuman& human : cycle.banded_humans) {
    // Map frame to the frame of the band's first knot (the fixed start), where the penalty compares
    // it with the first segment's body-frame velocity.
    const Twist2D& v = human.start_velocity;
    Twist2D body;
    if (!human.band.empty() && std::isfinite(v.vx) && std::isfinite(v.vy) && std::isfinite(v.omega)) {
      const double c = std::cos(human.band.front().theta);
      const double s = std::sin(human.band.front().theta);
      body = {c * v.vx + s * v.vy, -s * v.vx + c * v.vy, v.omega};
    }
    start_body_.push_back(body);
  }
  return Status::ok();
}

Twist2D HumanAccelerationTerm::start_velocity(int human_index) const {
  if (human_index < 0 || human_index >= static_cast<int>(start_body_.size())) return {};
  return start_body_[static_cast<std::size_t>(human_index)];
}

bool HumanAccelerationTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  return penalty_.evaluate(input.human, start_velocity(input.human_index), residuals, jacobian);
}

bool HumanAccelerationTerm::evaluate_constraints(const TermInput& input, std::span<double> g, double* jacobian) const {
  return penalty_.evaluate_constraints(input.human, start_velocity(input.human_index), g, jacobian);
}

}  // namespace hanav::plugins
