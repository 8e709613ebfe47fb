#include "obstacle_term.hpp"

#include <algorithm>
#include <cmath>

#include "hanav/costmap.hpp"

namespace hanav::plugins {

ParamSchema ObstacleTerm::schema() {
  ParamSchema schema;
  schema.add(
      ParamSpec::real("min_obstacle_dist", 0.3)
          .unit("m")
          .at_least(0.0)
          .doc("clearance between the footprint and an obstacle below which the penalty starts (CoHAN 0.3; TEB 0.5)"));
  schema.add(ParamSpec::real("inflation_dist", 0.6)
                 .unit("m")
                 .at_least(0.0)
                 .doc("clearance below which the weak inflation penalty starts; off unless > min_obstacle_dist"));
  schema.add(ParamSpec::real("weight_obstacle", 50.0)
                 .at_least(0.0)
                 .doc("relative weight of the clearance residuals (TEB weight_obstacle)"));
  schema.add(ParamSpec::real("weight_inflation", 0.1)
                 .at_least(0.0)
                 .doc("relative weight of the inflation residuals (TEB weight_inflation)"));
  schema.add(ParamSpec::real("obstacle_cost_exponent", 1.0)
                 .range(0.01, 100.0)
                 .doc("e0 = m (e0 / m)^exponent with m = min_obstacle_dist; 1 keeps TEB's linear penalty"));
  schema.add(ParamSpec::real("obstacles_behind_robot_dist", 1.5)
                 .unit("m")
                 .at_least(0.0)
                 .doc("lethal cells behind the robot farther than this are ignored (TEB "
                      "costmap_obstacles_behind_robot_dist; CoHAN 0.5)"));
  schema.add(ParamSpec::real("association_force_inclusion_factor", 1.5)
                 .at_least(0.0)
                 .doc("obstacles closer than factor * min_obstacle_dist are always attached to a knot (TEB "
                      "obstacle_association_force_inclusion_factor)"));
  schema.add(ParamSpec::real("association_cutoff_factor", 5.0)
                 .at_least(0.0)
                 .doc("obstacles farther than factor * min_obstacle_dist are ignored (TEB "
                      "obstacle_association_cutoff_factor)"));
  schema.add(ParamSpec::integer("max_obstacles_per_knot", 4)
                 .range(1.0, 8.0)
                 .doc("nearest attached obstacles evaluated per knot; at most 4 with inflation (two residuals each)"));
  return schema;
}

Status ObstacleTerm::configure(const Params& params, PluginHost& host) {
  min_obstacle_dist_ = params.real("min_obstacle_dist");
  behind_robot_dist_ = params.real("obstacles_behind_robot_dist");
  clearance_ = {.min_distance = min_obstacle_dist_,
                .inflation_distance = params.real("inflation_dist"),
                .sqrt_weight = std::sqrt(params.real("weight_obstacle")),
                .sqrt_weight_inflation = std::sqrt(params.real("weight_inflation")),
                .cost_exponent = params.real("obstacle_cost_exponent"),
                .inflated = params.real("inflation_dist") > min_obstacle_dist_};
  const terms::ObstacleAssociation::Rule rule{
      .min_distance = min_obstacle_dist_,
      .force_inclusion_factor = params.real("association_force_inclusion_factor"),
      .cutoff_factor = params.real("association_cutoff_factor"),
      .max_per_knot = static_cast<int>(params.integer("max_obstacles_per_knot"))};
  association_.set_rule(rule);
  robot_radius_ = host.robot().footprint_radius;
  return terms::check_clearance_setup(host.instance_name(), robot_radius_, rule.max_per_knot, clearance_.inflated,
                                      "max_obstacles_per_knot", "obstacle");
}

TermSignature ObstacleTerm::signature() const {
  return {.bands = TermBands::kRobot,
          .window = 1,
          .residuals = slots_ * (clearance_.inflated ? 2 : 1),
          .placement = TermPlacement::kInterior,
          .analytic_jacobian = true};
}

std::span<const Point2D> ObstacleTerm::associated(int knot) const {
  if (knot < 0 || knot >= static_cast<int>(knots_.size())) return {};
  const terms::AttachedObstacles& k = knots_[static_cast<std::size_t>(knot)];
  return std::span<const Point2D>(k.centres.data(), static_cast<std::size_t>(k.count));
}

Status ObstacleTerm::prepare(const TermCycle& cycle) {
  epsilon_ = cycle.penalty_epsilon;
  const std::span<const Knot> band = cycle.robot_band;
  knots_.assign(band.size(), terms::AttachedObstacles{});
  slots_ = 1;  // residual slots this cycle: the most obstacles attached to any knot (at least one)
  points_.clear();
  if (cycle.costmap == nullptr || band.size() < 3) return Status::ok();

  // 1. Lethal cells near the interior knots, without those far behind the robot.
  const double reach = association_.reach(robot_radius_);
  WorldBounds box;
  for (std::size_t i = 1; i + 1 < band.size(); ++i) {
    box.include(band[i].x - reach, band[i].y - reach);
    box.include(band[i].x + reach, band[i].y + reach);
  }
  const Knot& robot = band.front();
  const double heading_x = std::cos(robot.theta);
  const double heading_y = std::sin(robot.theta);
  terms::collect_lethal_cells(
      *cycle.costmap, box,
      [&](const Point2D& c) {
        const double dx = c.x - robot.x;
        const double dy = c.y - robot.y;
        return !(dx * heading_x + dy * heading_y < 0.0 && planar_norm(dx, dy) > behind_robot_dist_);
      },
      points_);
  if (points_.empty()) return Status::ok();

  // 2. Association per interior knot, looking only at the obstacles within reach of each knot.
  association_.build(points_, reach);
  for (std::size_t i = 1; i + 1 < band.size(); ++i) {
    association_.associate(band[i], robot_radius_, knots_[i]);
    slots_ = std::max(slots_, knots_[i].count);
  }
  return Status::ok();
}

bool ObstacleTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  std::fill(residuals.begin(), residuals.end(), 0.0);
  if (jacobian != nullptr) std::fill_n(jacobian, residuals.size() * kKnotSize, 0.0);
  const Knot& p = input.robot[0];
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  if (input.first_index < 0 || input.first_index >= static_cast<int>(knots_.size())) return true;
  const terms::AttachedObstacles& attached = knots_[static_cast<std::size_t>(input.first_index)];
  for (int k = 0; k < attached.count; ++k) {
    const Point2D& c = attached.centres[static_cast<std::size_t>(k)];
    clearance_.write(p.x - c.x, p.y - c.y, robot_radius_, epsilon_, k, slots_, residuals, jacobian);
  }
  for (const double r : residuals)
    if (!std::isfinite(r)) return false;
  return true;
}

}  // namespace hanav::plugins
