#include "human_obstacle_term.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hanav/costmap.hpp"

namespace hanav::plugins {

namespace {
bool usable_radius(double r) { return std::isfinite(r) && r >= 0.0; }
}  // namespace

ParamSchema HumanObstacleTerm::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("min_obstacle_dist", 0.3)
                 .unit("m")
                 .at_least(0.0)
                 .doc("clearance between a human's disc and an obstacle below which the penalty starts (CoHAN 0.3)"));
  schema.add(ParamSpec::real("weight_obstacle", 50.0)
                 .at_least(0.0)
                 .doc("relative weight of the clearance residuals (CoHAN weight_obstacle, not adapted)"));
  schema.add(ParamSpec::real("obstacle_cost_exponent", 1.0)
                 .range(0.01, 100.0)
                 .doc("e0 = m (e0 / m)^exponent with m = min_obstacle_dist; 1 keeps TEB's linear penalty"));
  schema.add(ParamSpec::real("association_force_inclusion_factor", 1.5)
                 .at_least(0.0)
                 .doc("obstacles closer than factor * min_obstacle_dist are always attached to a knot"));
  schema.add(ParamSpec::real("association_cutoff_factor", 5.0)
                 .at_least(0.0)
                 .doc("obstacles farther than factor * min_obstacle_dist are ignored"));
  schema.add(ParamSpec::integer("max_obstacles_per_knot", 4)
                 .range(1.0, 16.0)
                 .doc("nearest attached obstacles evaluated per knot (one residual each)"));
  return schema;
}

Status HumanObstacleTerm::configure(const Params& params, PluginHost& host) {
  const double min_distance = params.real("min_obstacle_dist");
  clearance_ = {.min_distance = min_distance,
                .inflation_distance = 0.0,
                .sqrt_weight = std::sqrt(params.real("weight_obstacle")),
                .sqrt_weight_inflation = 0.0,
                .cost_exponent = params.real("obstacle_cost_exponent"),
                .inflated = false};
  const terms::ObstacleAssociation::Rule rule{
      .min_distance = min_distance,
      .force_inclusion_factor = params.real("association_force_inclusion_factor"),
      .cutoff_factor = params.real("association_cutoff_factor"),
      .max_per_knot = static_cast<int>(params.integer("max_obstacles_per_knot"))};
  if (rule.max_per_knot < 1 || rule.max_per_knot > terms::kMaxTermResiduals) {
    return Status::invalid(std::string(host.instance_name()) + ": max_obstacles_per_knot must be 1..16");
  }
  association_.set_rule(rule);
  return Status::ok();
}

TermSignature HumanObstacleTerm::signature() const {
  return {.bands = TermBands::kHuman,
          .window = 1,
          .residuals = slots_,
          .placement = TermPlacement::kInterior,
          .analytic_jacobian = true};
}

std::span<const Point2D> HumanObstacleTerm::associated(int human_index, int knot) const {
  if (human_index < 0 || human_index >= static_cast<int>(bands_.size())) return {};
  const auto& knots = bands_[static_cast<std::size_t>(human_index)];
  if (knot < 0 || knot >= static_cast<int>(knots.size())) return {};
  const terms::AttachedObstacles& k = knots[static_cast<std::size_t>(knot)];
  return std::span<const Point2D>(k.centres.data(), static_cast<std::size_t>(k.count));
}

Status HumanObstacleTerm::prepare(const TermCycle& cycle) {
  epsilon_ = cycle.penalty_epsilon;
  slots_ = 1;  // residual slots this cycle: the most obstacles attached to any knot (at least one)
  points_.clear();
  bands_.assign(cycle.banded_humans.size(), {});
  for (std::size_t h = 0; h < cycle.banded_humans.size(); ++h) {
    bands_[h].assign(cycle.banded_humans[h].band.size(), terms::AttachedObstacles{});
  }
  if (cycle.costmap == nullptr) return Status::ok();

  // 1. Lethal cells within reach of an interior knot of any human band.
  double largest_radius = 0.0;
  for (const BandedHuman& human : cycle.banded_humans)
    if (usable_radius(human.radius)) largest_radius = std::max(largest_radius, human.radius);
  const double reach = association_.reach(largest_radius);
  WorldBounds box;
  bool any_knot = false;
  for (const BandedHuman& human : cycle.banded_humans) {
    if (!usable_radius(human.radius)) continue;
    for (std::size_t i = 1; i + 1 < human.band.size(); ++i) {
      box.include(human.band[i].x - reach, human.band[i].y - reach);
      box.include(human.band[i].x + reach, human.band[i].y + reach);
      any_knot = true;
    }
  }
  if (!any_knot) return Status::ok();
  terms::collect_lethal_cells(
      *cycle.costmap, box, [](const Point2D&) { return true; }, points_);
  if (points_.empty()) return Status::ok();

  // 2. Association per interior knot of each band, with that human's radius.
  association_.build(points_, reach);
  for (std::size_t h = 0; h < cycle.banded_humans.size(); ++h) {
    const BandedHuman& human = cycle.banded_humans[h];
    if (!usable_radius(human.radius)) continue;
    for (std::size_t i = 1; i + 1 < human.band.size(); ++i) {
      association_.associate(human.band[i], human.radius, bands_[h][i]);
      slots_ = std::max(slots_, bands_[h][i].count);
    }
  }
  return Status::ok();
}

bool HumanObstacleTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  std::fill(residuals.begin(), residuals.end(), 0.0);
  if (jacobian != nullptr) std::fill_n(jacobian, residuals.size() * kKnotSize, 0.0);
  const Knot& p = input.human[0];
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(input.human_radius)) return false;
  const std::span<const Point2D> attached = associated(input.human_index, input.first_index);
  for (int k = 0; k < static_cast<int>(attached.size()); ++k) {
    const Point2D& c = attached[static_cast<std::size_t>(k)];
    clearance_.write(p.x - c.x, p.y - c.y, input.human_radius, epsilon_, k, slots_, residuals, jacobian);
  }
  for (const double r : residuals)
    if (!std::isfinite(r)) return false;
  return true;
}

}  // namespace hanav::plugins
