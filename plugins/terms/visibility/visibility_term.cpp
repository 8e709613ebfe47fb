#include "visibility_term.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hanav/sdk/penalties.hpp"

namespace hanav::plugins {

namespace {
constexpr double kPeakCost = 5.0;  // CoHAN's constant: c = 5 · 2^(−Δx²) · 2^(−Δy²)
}  // namespace

ParamSchema VisibilityTerm::schema() {
  ParamSchema schema;
  schema.add(
      ParamSpec::real("fov", 90.0)
          .unit("deg")
          .range(0.0, 180.0)
          .doc("the robot is unseen when the angle between the human's heading and the direction to the "
               "robot is at least this (CoHAN human.fov, compared with the full angle: 90 = the rear half-plane)"));
  schema.add(ParamSpec::real("visibility_cost_threshold", 2.5)
                 .at_least(0.0)
                 .doc("cost above which the penalty starts (CoHAN PR2 yaml 2.5; cfg default 5.0)"));
  schema.add(ParamSpec::real("weight_human_robot_visibility", 5.0)
                 .at_least(0.0)
                 .doc("relative weight of the residual (CoHAN weight_human_robot_visibility, PR2 yaml 5.0)"));
  return schema;
}

Status VisibilityTerm::configure(const Params& params, PluginHost& /*host*/) {
  cos_fov_ = std::cos(params.real("fov") * std::numbers::pi / 180.0);
  threshold_ = params.real("visibility_cost_threshold");
  sqrt_weight_ = std::sqrt(params.real("weight_human_robot_visibility"));
  return Status::ok();
}

TermSignature VisibilityTerm::signature() const {
  return {.bands = TermBands::kRobotAndHuman,
          .window = 1,
          .residuals = 1,
          .placement = TermPlacement::kEveryWindow,
          .analytic_jacobian = true};
}

Status VisibilityTerm::prepare(const TermCycle& cycle) {
  epsilon_ = cycle.penalty_epsilon;
  return Status::ok();
}

bool VisibilityTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  const Knot& r = input.robot[0];
  const Knot& h = input.human[0];
  const double px = h.x - r.x;  // robot → human
  const double py = h.y - r.y;
  const double distance_sq = px * px + py * py;
  const double distance = std::sqrt(distance_sq);
  const double hx = std::cos(h.theta);
  const double hy = std::sin(h.theta);
  // ΔΨ ≥ fov  ⇔  h · (p_r − p_h) / d ≤ cos(fov); and h · r ≥ 0.
  const bool unseen = distance > 0.0 && -(hx * px + hy * py) <= cos_fov_ * distance;
  const bool same_way = hx * std::cos(r.theta) + hy * std::sin(r.theta) >= 0.0;
  const double cost = unseen && same_way ? kPeakCost * std::exp2(-distance_sq) : 0.0;
  residuals[0] = sqrt_weight_ * sdk::penalty_bound_from_above(cost, threshold_, epsilon_);
  if (!std::isfinite(residuals[0]) || !std::isfinite(distance_sq) || !std::isfinite(hx + hy)) return false;
  if (jacobian == nullptr) return true;
  std::fill_n(jacobian, 2 * kKnotSize, 0.0);
  if (residuals[0] == 0.0) return true;
  // d c / d p_r = c · (−ln 2) · d(d²)/d p_r = 2 ln 2 · c · P; the human's is opposite.
  const double slope = sqrt_weight_ * 2.0 * std::numbers::ln2 * cost;
  jacobian[0] = slope * px;
  jacobian[1] = slope * py;
  jacobian[kKnotSize + 0] = -jacobian[0];
  jacobian[kKnotSize + 1] = -jacobian[1];
  return true;
}

}  // namespace hanav::plugins
