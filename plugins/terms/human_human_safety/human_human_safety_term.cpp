#include "human_human_safety_term.hpp"

#include <algorithm>
#include <cmath>

#include "terms/common/social_geometry.hpp"

namespace hanav::plugins {

ParamSchema HumanHumanSafetyTerm::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("min_human_human_dist", 0.2)
                 .unit("m")
                 .at_least(0.0)
                 .doc("clearance between two humans' discs below which the penalty starts (CoHAN 0.2)"));
  schema.add(ParamSpec::real("weight_human_human_safety", 2.0)
                 .at_least(0.0)
                 .doc("relative weight of the residual (CoHAN weight_human_human_safety, PR2 yaml 2.0)"));
  return schema;
}

Status HumanHumanSafetyTerm::configure(const Params& params, PluginHost& /*host*/) {
  min_distance_ = params.real("min_human_human_dist");
  sqrt_weight_ = std::sqrt(params.real("weight_human_human_safety"));
  return Status::ok();
}

TermSignature HumanHumanSafetyTerm::signature() const {
  return {.bands = TermBands::kHumanPair,
          .window = 1,
          .residuals = 1,
          .placement = TermPlacement::kEveryWindow,
          .analytic_jacobian = true};
}

Status HumanHumanSafetyTerm::prepare(const TermCycle& cycle) {
  epsilon_ = cycle.penalty_epsilon;
  return Status::ok();
}

bool HumanHumanSafetyTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  if (jacobian != nullptr) std::fill_n(jacobian, 2 * kKnotSize, 0.0);
  if (input.human.empty() || input.human2.empty()) {  // not a human pair window: nothing to keep apart
    residuals[0] = 0.0;
    return true;
  }
  const Knot& a = input.human[0];
  const Knot& b = input.human2[0];
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  const double centre = planar_norm(dx, dy);
  const double dist = centre - input.human_radius - input.human2_radius;
  residuals[0] = sqrt_weight_ * terms::penalty_bound_from_below_quad(dist, min_distance_, epsilon_);
  if (!std::isfinite(residuals[0])) return false;
  if (jacobian == nullptr || residuals[0] == 0.0 || !(centre > 0.0)) return true;
  const double slope = sqrt_weight_ * terms::penalty_bound_from_below_quad_derivative(dist, min_distance_, epsilon_);
  jacobian[0] = slope * dx / centre;  // first human x
  jacobian[1] = slope * dy / centre;  // first human y
  jacobian[kKnotSize + 0] = -jacobian[0];
  jacobian[kKnotSize + 1] = -jacobian[1];
  return true;
}

}  // namespace hanav::plugins
