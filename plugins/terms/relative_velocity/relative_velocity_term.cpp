#include "relative_velocity_term.hpp"

#include <algorithm>
#include <cmath>

#include "hanav/sdk/penalties.hpp"
#include "terms/common/social_geometry.hpp"

namespace hanav::plugins {

ParamSchema RelativeVelocityTerm::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("rel_vel_cost_threshold", 1.5)
                 .at_least(0.0)
                 .doc("cost above which the penalty starts (CoHAN PR2 yaml 1.5; cfg default 5.0)"));
  schema.add(ParamSpec::real("weight_human_robot_rel_vel", 5.0)
                 .at_least(0.0)
                 .doc("relative weight of the residual (CoHAN weight_human_robot_rel_vel, PR2 yaml 5.0)"));
  return schema;
}

Status RelativeVelocityTerm::configure(const Params& params, PluginHost& /*host*/) {
  threshold_ = params.real("rel_vel_cost_threshold");
  sqrt_weight_ = std::sqrt(params.real("weight_human_robot_rel_vel"));
  return Status::ok();
}

TermSignature RelativeVelocityTerm::signature() const {
  return {.bands = TermBands::kRobotAndHuman,
          .window = 2,
          .residuals = 1,
          .placement = TermPlacement::kEveryWindow,
          .analytic_jacobian = true};
}

Status RelativeVelocityTerm::prepare(const TermCycle& cycle) {
  epsilon_ = cycle.penalty_epsilon;
  return Status::ok();
}

bool RelativeVelocityTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  const terms::PairSegments s = terms::pair_segments(input.robot, input.human);
  if (!s.finite()) return false;
  // [CP] edge_human_robot_rel_velocity.h: (max((v_r − v_h)·P, 0) + ‖v_r‖ + 1) / ‖P‖, P robot → human.
  const double vx = s.vrx - s.vhx;
  const double vy = s.vry - s.vhy;
  const double closing = vx * s.px + vy * s.py;
  const double robot_speed = planar_norm(s.vrx, s.vry);
  const double raw_distance = planar_norm(s.px, s.py);
  const double distance = std::max(raw_distance, terms::kMinSocialDistance);
  const double cost = (std::max(closing, 0.0) + robot_speed + 1.0) / distance;
  residuals[0] = sqrt_weight_ * sdk::penalty_bound_from_above(cost, threshold_, epsilon_);
  if (!std::isfinite(residuals[0])) return false;
  if (jacobian == nullptr) return true;
  terms::PairGradient g;  // d cost / d(P, v_r, v_h), zero while the penalty is inactive
  if (residuals[0] != 0.0) {
    if (closing > 0.0) g = {vx, vy, s.px, s.py, -s.px, -s.py};
    if (robot_speed > 0.0) {
      g.vrx += s.vrx / robot_speed;
      g.vry += s.vry / robot_speed;
    }
    const double inv = 1.0 / distance;
    const double radial = raw_distance > terms::kMinSocialDistance ? cost / raw_distance : 0.0;  // d‖P‖/dP = P/‖P‖
    g = {
        (g.px - radial * s.px) * inv, (g.py - radial * s.py) * inv, g.vrx * inv, g.vry * inv, g.vhx * inv, g.vhy * inv};
  }
  terms::write_pair_row(jacobian, 0, sqrt_weight_, s, g);
  return true;
}

}  // namespace hanav::plugins
