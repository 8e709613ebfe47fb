// `obstacle` term: keep the robot's footprint at least min_obstacle_dist from the static obstacles
// of the local costmap (TEB EdgeObstacle / EdgeInflatedObstacle with point obstacles from costmap
// cells; mission_spec.md §1.5, "Obstacle association" and "Costmap obstacles").
//
// What it is for: one window per interior knot i (knots 1 … n−2). For an obstacle centre c attached
// to the knot, with the circular footprint of radius R (the robot profile's footprint_radius) and
// ε = the planner's penalty_epsilon:
//
//   d  = ‖p_i − c‖ − R
//   e0 = penalty_bound_from_below(d, min_obstacle_dist, ε)
//        (if obstacle_cost_exponent ≠ 1 and min_obstacle_dist > 0: e0 = m (e0 / m)^exponent, m = min_obstacle_dist)
//   e1 = penalty_bound_from_below(d, inflation_dist, 0)          only if inflation_dist > min_obstacle_dist
//
// Residuals: slot k = 0 … max_obstacles_per_knot−1 holds √weight_obstacle · e0 of the k-th attached
// obstacle (nearest first), then, with inflation, slot max_obstacles_per_knot + k holds
// √weight_inflation · e1 of the same obstacle; unused slots are 0. A term has at most 8 residuals,
// so max_obstacles_per_knot ≤ 4 with inflation and ≤ 8 without.
//
// `prepare` (once per outer iteration, on the current band):
//   1. Obstacles: the centre of every LETHAL (254) cell of the costmap within reach of an interior
//      knot (R + min_obstacle_dist · max(force_inclusion, cutoff) around the interior knots'
//      bounding box), except cells behind the robot (knot 0) farther than
//      obstacles_behind_robot_dist (TEB updateObstacleContainerWithCostmap).
//   2. Association per interior knot (TEB AddEdgesObstacles, non-legacy): an obstacle with
//      d < min_obstacle_dist · force_inclusion_factor is always attached; one with
//      d > min_obstacle_dist · cutoff_factor is ignored; of the rest only the closest on the left and
//      the closest on the right are kept, the side being sign(cross(heading_i, c − p_i)) — TEB HEAD's
//      corrected test (HATEB crosses the heading with the absolute centroid, a bug). All attached
//      obstacles are ordered by d and the nearest max_obstacles_per_knot kept (TEB keeps all of them).
//
// The framework's obstacle weight adaptation (TEB weight_adapt_factor, applied to weight_obstacle
// only) is not visible to a term; if the framework scales this term's YAML weight it scales e1 too.
// The Jacobian is analytic (TEB's is numeric): d d / d p = (p − c) / ‖p − c‖ (0 at p = c). The cell
// collection, the association and the residuals are shared with `human_obstacle` (terms/common).
#pragma once

#include <span>
#include <vector>

#include "hanav/params.hpp"
#include "hanav/term.hpp"
#include "terms/common/clearance.hpp"
#include "terms/common/costmap_obstacles.hpp"

namespace hanav::plugins {

class ObstacleTerm final : public Term {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  Status prepare(const TermCycle& cycle) override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;

  // What the last prepare found (cold; for tests and diagnostics).
  [[nodiscard]] std::span<const Point2D> obstacle_points() const { return points_; }
  // Obstacles attached to `knot`, nearest first; empty for the fixed knots or out of range.
  [[nodiscard]] std::span<const Point2D> associated(int knot) const;

 private:
  double min_obstacle_dist_ = 0.3;
  double behind_robot_dist_ = 1.5;
  int slots_ = 1;  // obstacles evaluated per knot this cycle (<= max_obstacles_per_knot), set by prepare
  double robot_radius_ = 0.0;
  double epsilon_ = 0.1;               // TermCycle's default until the first prepare
  terms::ClearancePenalty clearance_;  // the residuals of one obstacle (terms/common/clearance.hpp)

  std::vector<Point2D> points_;                  // obstacle centres of this cycle
  std::vector<terms::AttachedObstacles> knots_;  // indexed by knot
  terms::ObstacleAssociation association_;       // points_ to knots (terms/common/costmap_obstacles.hpp)
};

}  // namespace hanav::plugins
