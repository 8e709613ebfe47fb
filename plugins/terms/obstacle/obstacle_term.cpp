#include "obstacle_term.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "hanav/costmap.hpp"
#include "hanav/sdk/penalties.hpp"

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
  inflation_dist_ = params.real("inflation_dist");
  sqrt_weight_obstacle_ = std::sqrt(params.real("weight_obstacle"));
  sqrt_weight_inflation_ = std::sqrt(params.real("weight_inflation"));
  cost_exponent_ = params.real("obstacle_cost_exponent");
  behind_robot_dist_ = params.real("obstacles_behind_robot_dist");
  force_inclusion_factor_ = params.real("association_force_inclusion_factor");
  cutoff_factor_ = params.real("association_cutoff_factor");
  max_per_knot_ = static_cast<int>(params.integer("max_obstacles_per_knot"));
  robot_radius_ = host.robot().footprint_radius;
  inflated_ = inflation_dist_ > min_obstacle_dist_;
  return terms::check_clearance_setup(host.instance_name(), robot_radius_, max_per_knot_, inflated_,
                                      "max_obstacles_per_knot", "obstacle");
}

TermSignature ObstacleTerm::signature() const {
  return {.bands = TermBands::kRobot,
          .window = 1,
          .residuals = slots_ * (inflated_ ? 2 : 1),
          .placement = TermPlacement::kInterior,
          .analytic_jacobian = true};
}

std::span<const Point2D> ObstacleTerm::associated(int knot) const {
  if (knot < 0 || knot >= static_cast<int>(knots_.size())) return {};
  const KnotObstacles& k = knots_[static_cast<std::size_t>(knot)];
  return std::span<const Point2D>(k.centres.data(), static_cast<std::size_t>(k.count));
}

Status ObstacleTerm::prepare(const TermCycle& cycle) {
  epsilon_ = cycle.penalty_epsilon;
  const std::span<const Knot> band = cycle.robot_band;
  knots_.assign(band.size(), KnotObstacles{});
  slots_ = 1;  // residual slots this cycle: the most obstacles attached to any knot (at least one)
  points_.clear();
  if (cycle.costmap == nullptr || band.size() < 3) return Status::ok();
  const Costmap& map = *cycle.costmap;
  if (!(map.resolution() > 0.0) || map.size_x() == 0 || map.size_y() == 0) return Status::ok();

  // 1. Lethal cells near the interior knots, without those far behind the robot.
  const double reach = robot_radius_ + min_obstacle_dist_ * std::max(force_inclusion_factor_, cutoff_factor_);
  WorldBounds box;
  for (std::size_t i = 1; i + 1 < band.size(); ++i) {
    box.include(band[i].x - reach, band[i].y - reach);
    box.include(band[i].x + reach, band[i].y + reach);
  }
  const CellBounds cells = map.to_cells(box);
  const Knot& robot = band.front();
  const double heading_x = std::cos(robot.theta);
  const double heading_y = std::sin(robot.theta);
  for (int my = cells.min_y; my < cells.max_y; ++my) {
    const std::uint8_t* row = map.cells().data() + map.index(0, static_cast<unsigned>(my));
    for (int mx = cells.min_x; mx < cells.max_x; ++mx) {
      if (row[mx] != cost::kLethal) continue;
      const Point2D c = map.map_to_world(mx, my);
      const double dx = c.x - robot.x;
      const double dy = c.y - robot.y;
      if (dx * heading_x + dy * heading_y < 0.0 && planar_norm(dx, dy) > behind_robot_dist_) continue;
      points_.push_back(c);
    }
  }

  // 2. Association per interior knot, looking only at the obstacles within reach of each knot.
  buckets_.build(points_, robot_radius_ + min_obstacle_dist_ * std::max(force_inclusion_factor_, cutoff_factor_));
  for (std::size_t i = 1; i + 1 < band.size(); ++i) {
    associate(band[i], knots_[i]);
    slots_ = std::max(slots_, knots_[i].count);
  }
  return Status::ok();
}

void ObstacleTerm::associate(const Knot& knot, KnotObstacles& out) {
  const double force_distance = min_obstacle_dist_ * force_inclusion_factor_;
  const double cutoff_distance = min_obstacle_dist_ * cutoff_factor_;
  const double hx = std::cos(knot.theta);
  const double hy = std::sin(knot.theta);
  candidates_.clear();
  Candidate left{std::numeric_limits<double>::max(), -1};
  Candidate right{std::numeric_limits<double>::max(), -1};
  // Nearest first, ties by index: the order does not depend on the order the buckets are visited in.
  const auto nearer = [](const Candidate& a, const Candidate& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.point < b.point);
  };
  // Obstacles beyond both the inclusion and the cutoff distance are never attached, so the buckets
  // around the knot hold every candidate. They come nearest first: once a bucket is farther than the
  // inclusion distance and than the best obstacle on either side, no later one can be attached.
  // A point farther (centre to centre) than `beyond` is neither forced in nor nearer than the best
  // on either side: it is skipped on its squared distance, with a margin for rounding.
  double beyond2 = 0.0;
  const auto update_beyond = [&] {
    const double t =
        std::max(std::min(std::max(left.distance, right.distance), cutoff_distance), force_distance) + robot_radius_;
    beyond2 = (t * (1.0 + 1e-9) + 1e-9) * (t * (1.0 + 1e-9) + 1e-9);
  };
  update_beyond();
  buckets_.for_each_bucket_nearest_first(knot.x, knot.y, [&](double gap, std::span<const int> indices) {
    const double least = gap * (1.0 - 1e-12) - 1e-12 - robot_radius_;  // <= d of every point in it
    if (least >= force_distance && least > std::max(left.distance, right.distance)) return false;
    for (const int j : indices) {
      const Point2D& c = points_[static_cast<std::size_t>(j)];
      const double dx = c.x - knot.x;
      const double dy = c.y - knot.y;
      if (dx * dx + dy * dy > beyond2) continue;
      const double d = planar_norm(dx, dy) - robot_radius_;
      if (d < force_distance) {
        candidates_.push_back({d, j});
        continue;
      }
      if (d > cutoff_distance) continue;
      Candidate& side = hx * dy - hy * dx > 0.0 ? left : right;
      if (nearer({d, j}, side)) {
        side = {d, j};
        update_beyond();
      }
    }
    return true;
  });
  if (left.point >= 0) candidates_.push_back(left);
  if (right.point >= 0) candidates_.push_back(right);
  const std::size_t keep = std::min(candidates_.size(), static_cast<std::size_t>(max_per_knot_));
  std::partial_sort(candidates_.begin(), candidates_.begin() + static_cast<std::ptrdiff_t>(keep), candidates_.end(),
                    nearer);
  out.count = static_cast<int>(keep);
  for (std::size_t k = 0; k < keep; ++k) out.centres[k] = points_[static_cast<std::size_t>(candidates_[k].point)];
}

bool ObstacleTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  std::fill(residuals.begin(), residuals.end(), 0.0);
  if (jacobian != nullptr) std::fill_n(jacobian, residuals.size() * kKnotSize, 0.0);
  const Knot& p = input.robot[0];
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  if (input.first_index < 0 || input.first_index >= static_cast<int>(knots_.size())) return true;
  const KnotObstacles& attached = knots_[static_cast<std::size_t>(input.first_index)];
  const bool shaped = cost_exponent_ != 1.0 && min_obstacle_dist_ > 0.0;
  for (int k = 0; k < attached.count; ++k) {
    const Point2D& c = attached.centres[static_cast<std::size_t>(k)];
    const double dx = p.x - c.x;
    const double dy = p.y - c.y;
    const double centre_distance = planar_norm(dx, dy);
    const double d = centre_distance - robot_radius_;
    double e0 = sdk::penalty_bound_from_below(d, min_obstacle_dist_, epsilon_);
    double de0 = terms::penalty_bound_from_below_derivative(d, min_obstacle_dist_, epsilon_);
    if (shaped && e0 > 0.0) {
      const double ratio = e0 / min_obstacle_dist_;
      de0 *= cost_exponent_ * std::pow(ratio, cost_exponent_ - 1.0);
      e0 = min_obstacle_dist_ * std::pow(ratio, cost_exponent_);
    }
    residuals[static_cast<std::size_t>(k)] = sqrt_weight_obstacle_ * e0;
    const int row = slots_ + k;
    if (inflated_) {
      residuals[static_cast<std::size_t>(row)] =
          sqrt_weight_inflation_ * sdk::penalty_bound_from_below(d, inflation_dist_, 0.0);
    }
    if (jacobian == nullptr) continue;
    const double de1 =
        inflated_ ? sqrt_weight_inflation_ * terms::penalty_bound_from_below_derivative(d, inflation_dist_, 0.0) : 0.0;
    if (de0 == 0.0 && de1 == 0.0) continue;  // clear of both distances: the rows stay zero
    // d d / d (x, y): the unit vector from the obstacle to the knot (0 on top of it).
    const double ux = centre_distance > 0.0 ? dx / centre_distance : 0.0;
    const double uy = centre_distance > 0.0 ? dy / centre_distance : 0.0;
    jacobian[k * kKnotSize + 0] = sqrt_weight_obstacle_ * de0 * ux;
    jacobian[k * kKnotSize + 1] = sqrt_weight_obstacle_ * de0 * uy;
    if (inflated_) {
      jacobian[row * kKnotSize + 0] = de1 * ux;
      jacobian[row * kKnotSize + 1] = de1 * uy;
    }
  }
  for (const double r : residuals)
    if (!std::isfinite(r)) return false;
  return true;
}

}  // namespace hanav::plugins
