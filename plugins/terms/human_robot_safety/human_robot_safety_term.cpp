#include "human_robot_safety_term.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "hanav/sdk/penalties.hpp"
#include "terms/common/penalty_derivatives.hpp"
#include "terms/common/social_geometry.hpp"

namespace hanav::plugins {

ParamSchema HumanRobotSafetyTerm::schema() {
  ParamSchema schema;
  schema.add(
      ParamSpec::real("min_human_robot_dist", 0.6)
          .unit("m")
          .at_least(0.0)
          .doc("clearance between the robot's and the human's discs below which the penalty starts (CoHAN 0.6)"));
  schema.add(ParamSpec::real("active_distance", 2.0)
                 .unit("m")
                 .doc("the term binds only while a human band starts closer than this to the robot band's start, "
                      "centre to centre (CoHAN 2.0); <= 0: always"));
  schema.add(ParamSpec::boolean("quadratic", true)
                 .doc("penaltyBoundFromBelowQuad (CoHAN); false: the linear penaltyBoundFromBelow (HATEB-2 RO-MAN)"));
  schema.add(ParamSpec::real("weight_human_robot_safety", 2.0)
                 .at_least(0.0)
                 .doc("relative weight of the residual (CoHAN weight_human_robot_safety, PR2 yaml 2.0)"));
  return schema;
}

Status HumanRobotSafetyTerm::configure(const Params& params, PluginHost& host) {
  min_distance_ = params.real("min_human_robot_dist");
  active_distance_ = params.real("active_distance");
  quadratic_ = params.boolean("quadratic");
  sqrt_weight_ = std::sqrt(params.real("weight_human_robot_safety"));
  robot_radius_ = host.robot().footprint_radius;
  if (!std::isfinite(robot_radius_) || robot_radius_ < 0.0) {
    return Status::invalid(std::string(host.instance_name()) +
                           ": the robot's footprint_radius must be a finite number >= 0");
  }
  if (!std::isfinite(active_distance_)) {
    return Status::invalid(std::string(host.instance_name()) + ": active_distance must be a finite number");
  }
  return Status::ok();
}

TermSignature HumanRobotSafetyTerm::signature() const {
  return {.bands = TermBands::kRobotAndHuman,
          .window = 1,
          .residuals = active_ ? 1 : 0,
          .placement = TermPlacement::kEveryWindow,
          .analytic_jacobian = true};
}

Status HumanRobotSafetyTerm::prepare(const TermCycle& cycle) {
  epsilon_ = cycle.penalty_epsilon;
  // CoHAN optimal_planner.cpp: the safety edges are added only if current_human_robot_min_dist (the
  // smallest ‖robot start − first pose of a human plan‖) is below 2 m. Without a human band there is
  // no window to bind whatever the residual count, so the gate is left open then.
  active_ = true;
  if (active_distance_ <= 0.0 || cycle.robot_band.empty() || cycle.banded_humans.empty()) return Status::ok();
  const Knot& robot = cycle.robot_band.front();
  double nearest = std::numeric_limits<double>::infinity();
  for (const BandedHuman& h : cycle.banded_humans) {
    if (h.band.empty()) continue;
    nearest = std::min(nearest, planar_norm(h.band.front().x - robot.x, h.band.front().y - robot.y));
  }
  active_ = nearest < active_distance_;
  return Status::ok();
}

bool HumanRobotSafetyTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  if (residuals.empty()) return true;
  const Knot& r = input.robot[0];
  const Knot& h = input.human[0];
  const double dx = r.x - h.x;
  const double dy = r.y - h.y;
  const double centre = planar_norm(dx, dy);
  const double dist = centre - robot_radius_ - input.human_radius;
  residuals[0] = sqrt_weight_ * (quadratic_ ? terms::penalty_bound_from_below_quad(dist, min_distance_, epsilon_)
                                            : sdk::penalty_bound_from_below(dist, min_distance_, epsilon_));
  if (!std::isfinite(residuals[0])) return false;
  if (jacobian == nullptr) return true;
  std::fill_n(jacobian, 2 * kKnotSize, 0.0);
  if (residuals[0] == 0.0 || !(centre > 0.0)) return true;  // clear, or coincident (no direction)
  const double slope =
      sqrt_weight_ * (quadratic_ ? terms::penalty_bound_from_below_quad_derivative(dist, min_distance_, epsilon_)
                                 : terms::penalty_bound_from_below_derivative(dist, min_distance_, epsilon_));
  jacobian[0] = slope * dx / centre;       // robot x
  jacobian[1] = slope * dy / centre;       // robot y
  jacobian[kKnotSize + 0] = -jacobian[0];  // human x
  jacobian[kKnotSize + 1] = -jacobian[1];  // human y
  return true;
}

}  // namespace hanav::plugins
