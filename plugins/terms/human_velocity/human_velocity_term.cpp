#include "human_velocity_term.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "terms/common/band_kinematics.hpp"

namespace hanav::plugins {

namespace {
using terms::SegmentValue;

// ‖Δs‖ / ΔT with its gradient (the holonomic nominal-speed residual; ΔT clamped as everywhere).
SegmentValue chord_speed(const Knot& a, const Knot& b) {
  const SegmentValue length = terms::segment_length(a, b, false);
  const terms::GuardedTimeStep dt = terms::guarded_time_step(a.dt);
  SegmentValue speed;
  speed.value = length.value / dt.value;
  for (int k = 0; k < SegmentValue::kColumns; ++k) speed.gradient[k] = length.gradient[k] / dt.value;
  speed.gradient[terms::column(0, terms::kDt)] = -speed.value / dt.value * dt.derivative;
  return speed;
}

// chord_speed(a, b).value.
double chord_speed_value(const Knot& a, const Knot& b) {
  return planar_norm(b.x - a.x, b.y - a.y) / terms::guarded_time_step(a.dt).value;
}
}  // namespace

ParamSchema HumanVelocityTerm::schema() {
  ParamSchema schema;
  schema.add(
      ParamSpec::string("variant", "auto")
          .one_of({"auto", "diff_drive", "holonomic"})
          .doc("auto: holonomic iff max_human_vel_y > 0 (CoHAN: EdgeVelocityHolonomicHuman iff max_vel_y != 0)"));
  schema.add(ParamSpec::real("max_human_vel_x", 1.3).unit("m/s").at_least(0.0).doc("forward speed limit (CoHAN 1.3)"));
  schema.add(ParamSpec::real("max_human_vel_x_backwards", 0.01)
                 .unit("m/s")
                 .at_least(0.0)
                 .doc("backward speed limit, a positive number (CoHAN 0.01)"));
  schema.add(ParamSpec::real("max_human_vel_y", 0.4)
                 .unit("m/s")
                 .at_least(0.0)
                 .doc("sideways speed limit, holonomic only; > 0 makes `auto` holonomic (CoHAN 0.4)"));
  schema.add(
      ParamSpec::real("max_human_vel_theta", 1.1).unit("rad/s").at_least(0.0).doc("turn-rate limit (CoHAN 1.1)"));
  schema.add(ParamSpec::real("weight_x", 4.0)
                 .at_least(0.0)
                 .doc("relative weight of the forward-speed residual (CoHAN weight_max_human_vel_x)"));
  schema.add(ParamSpec::real("weight_y", 4.0)
                 .at_least(0.0)
                 .doc("relative weight of the sideways-speed residual, holonomic only (CoHAN weight_max_human_vel_y)"));
  schema.add(ParamSpec::real("weight_theta", 2.0)
                 .at_least(0.0)
                 .doc("relative weight of the turn-rate residual (CoHAN weight_max_human_vel_theta)"));
  schema.add(ParamSpec::real("weight_nominal", 2.0)
                 .at_least(0.0)
                 .doc("relative weight of the nominal-speed residual (CoHAN weight_nominal_human_vel_x)"));
  schema.add(ParamSpec::boolean("use_elastic_velocity", true)
                 .doc("add the residual |nominal - speed| (CoHAN use_human_elastic_vel); false drops that row"));
  schema.add(ParamSpec::real("min_nominal_speed", 0.3)
                 .unit("m/s")
                 .at_least(0.0)
                 .doc("floor of a human's nominal speed (CoHAN: max(0.3, moving average))"));
  schema.add(
      ParamSpec::boolean("exact_arc_length", false)
          .doc("diff_drive: speed from the arc through both headings instead of the chord (TEB exact_arc_length)"));
  return schema;
}

Status HumanVelocityTerm::configure(const Params& params, PluginHost& host) {
  const terms::VelocityLimits limits{.max_x = params.real("max_human_vel_x"),
                                     .max_x_backwards = params.real("max_human_vel_x_backwards"),
                                     .max_y = params.real("max_human_vel_y"),
                                     .max_theta = params.real("max_human_vel_theta")};
  min_nominal_speed_ = params.real("min_nominal_speed");
  if (!limits.valid() || !std::isfinite(min_nominal_speed_) || min_nominal_speed_ < 0.0) {
    return Status::invalid(std::string(host.instance_name()) +
                           ": max_human_vel_x, max_human_vel_x_backwards, max_human_vel_y, max_human_vel_theta and "
                           "min_nominal_speed must be finite numbers >= 0");
  }
  const std::string& variant = params.string("variant");
  const bool holonomic = variant == "holonomic" || (variant == "auto" && limits.max_y > 0.0);
  penalty_.configure(holonomic ? Variant::kHolonomic : Variant::kDiffDrive, limits,
                     {.x = params.real("weight_x"), .y = params.real("weight_y"), .theta = params.real("weight_theta")},
                     params.boolean("exact_arc_length"));
  elastic_ = params.boolean("use_elastic_velocity");
  sqrt_weight_nominal_ = std::sqrt(params.real("weight_nominal"));
  return Status::ok();
}

TermSignature HumanVelocityTerm::signature() const {
  return {.bands = TermBands::kHuman,
          .window = 2,
          .residuals = penalty_.rows() + (elastic_ ? 1 : 0),
          .placement = TermPlacement::kEveryWindow,
          .analytic_jacobian = true};
}

Status HumanVelocityTerm::prepare(const TermCycle& cycle) {
  penalty_.set_epsilon(cycle.penalty_epsilon);
  nominal_.clear();
  for (const BandedHuman& human : cycle.banded_humans) {
    const double speed = std::isfinite(human.nominal_speed) ? human.nominal_speed : 0.0;
    nominal_.push_back(std::max(min_nominal_speed_, speed));
  }
  return Status::ok();
}

double HumanVelocityTerm::nominal_speed(int human_index) const {
  if (human_index < 0 || human_index >= static_cast<int>(nominal_.size())) return min_nominal_speed_;
  return nominal_[static_cast<std::size_t>(human_index)];
}

bool HumanVelocityTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  const Knot& a = input.human[0];
  const Knot& b = input.human[1];
  const terms::Heading heading_a = terms::heading_of(a);
  const auto rows = static_cast<std::size_t>(penalty_.rows());
  if (!penalty_.evaluate(a, b, heading_a, residuals.first(rows), jacobian)) return false;
  if (!elastic_) return true;
  // The nominal-speed row: |nominal − v| (diff drive, signed v as in r0) or |nominal − ‖Δs‖/ΔT|.
  const bool diff_drive = penalty_.variant() == Variant::kDiffDrive;
  const double speed =
      diff_drive ? terms::signed_speed_value(a, b, penalty_.exact_arc_length(), heading_a) : chord_speed_value(a, b);
  const double gap = nominal_speed(input.human_index) - speed;
  residuals[rows] = sqrt_weight_nominal_ * std::abs(gap);
  if (!std::isfinite(residuals[rows])) return false;
  if (jacobian != nullptr) {
    const SegmentValue v =
        diff_drive ? terms::signed_speed(a, b, penalty_.exact_arc_length(), heading_a) : chord_speed(a, b);
    terms::write_row(jacobian, static_cast<int>(rows), -sqrt_weight_nominal_ * (gap >= 0.0 ? 1.0 : -1.0), v);
  }
  return true;
}

}  // namespace hanav::plugins
