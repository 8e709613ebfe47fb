#include "ttc_term.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hanav/sdk/penalties.hpp"
#include "terms/common/social_geometry.hpp"

namespace hanav::plugins {

ParamSchema TtcTerm::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("ttc_threshold", 5.0)
                 .unit("s")
                 .at_least(0.0)
                 .doc("time to collision below which the penalty starts (CoHAN ttc_threshold)"));
  schema.add(
      ParamSpec::boolean("scale", false)
          .doc("multiply the penalty by alpha / ‖C‖², C the robot→human vector (CoHAN scale_human_robot_ttc_c)"));
  schema.add(
      ParamSpec::real("alpha", 1.0).at_least(0.0).doc("the scale's numerator (CoHAN human_robot_ttc_scale_alpha)"));
  schema.add(ParamSpec::real("weight_human_robot_ttc", 1.0)
                 .at_least(0.0)
                 .doc("relative weight of the residual (CoHAN weight_human_robot_ttc, PR2 yaml 1.0)"));
  return schema;
}

Status TtcTerm::configure(const Params& params, PluginHost& host) {
  threshold_ = params.real("ttc_threshold");
  scale_ = params.boolean("scale");
  alpha_ = params.real("alpha");
  sqrt_weight_ = std::sqrt(params.real("weight_human_robot_ttc"));
  robot_radius_ = host.robot().footprint_radius;
  if (!std::isfinite(robot_radius_) || robot_radius_ < 0.0) {
    return Status::invalid(std::string(host.instance_name()) +
                           ": the robot's footprint_radius must be a finite number >= 0");
  }
  return Status::ok();
}

TermSignature TtcTerm::signature() const {
  return {.bands = TermBands::kRobotAndHuman,
          .window = 2,
          .residuals = 1,
          .placement = TermPlacement::kEveryWindow,
          .analytic_jacobian = true};
}

Status TtcTerm::prepare(const TermCycle& cycle) {
  epsilon_ = cycle.penalty_epsilon;
  return Status::ok();
}

bool TtcTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  const terms::PairSegments s = terms::pair_segments(input.robot, input.human);
  if (!s.finite()) return false;
  terms::PairGradient dttc;
  const double ttc =
      terms::pair_time_to_collision(s, robot_radius_ + input.human_radius, jacobian != nullptr ? &dttc : nullptr);
  double e = 0.0;
  terms::PairGradient de;  // zero unless the penalty is active
  if (std::isfinite(ttc) && ttc < threshold_ + epsilon_) {
    e = sdk::penalty_bound_from_below(ttc, threshold_, epsilon_);  // threshold + ε − ttc
    de = {-dttc.px, -dttc.py, -dttc.vrx, -dttc.vry, -dttc.vhx, -dttc.vhy};
  }
  if (scale_) e = terms::scale_by_inverse_square_distance(e, alpha_, s, jacobian != nullptr ? &de : nullptr, de);
  residuals[0] = sqrt_weight_ * e;
  if (!std::isfinite(residuals[0])) return false;
  if (jacobian != nullptr) terms::write_pair_row(jacobian, 0, sqrt_weight_, s, de);
  return true;
}

}  // namespace hanav::plugins
