// `human_obstacle` term: keep each human's disc at least min_obstacle_dist from the static obstacles
// of the local costmap (HATEB EdgeObstacle on the human bands, CoHAN AddEdgesObstaclesForHumans;
// mission_spec.md §2.2; CoHAN `g2o_types/edge_obstacle.h`).
//
// What it is for: one window per interior knot i (1 … n−2) of every human band. For an obstacle
// centre c attached to the knot, with the human's radius r_h (TermInput::human_radius) and ε the
// planner's penalty_epsilon, the robot `obstacle` term's clearance residual (terms::ClearancePenalty):
//
//   d  = ‖p_i − c‖ − r_h
//   e0 = penalty_bound_from_below(d, min_obstacle_dist, ε)
//        (if obstacle_cost_exponent ≠ 1: e0 = m (e0 / m)^exponent, m = min_obstacle_dist)
//
// Slot k = 0 … holds √weight_obstacle · e0 of the k-th attached obstacle (nearest first); unused
// slots are 0. There is no inflation residual: CoHAN uses EdgeObstacle, not EdgeInflatedObstacle,
// for humans, with weight_obstacle not adapted by weight_adapt_factor.
//
// `prepare`: the LETHAL cells of the costmap near the interior knots of every human band (no
// "behind the robot" filter: that is the robot's view), attached to each interior knot by the robot
// term's rule (terms::ObstacleAssociation: forced inclusion, cutoff, closest left and right, the
// nearest max_obstacles_per_knot kept). CoHAN uses the legacy association for humans (each obstacle
// on its closest human knot, skipped at index ≤ 1); with costmap cells as obstacles — hundreds of
// points per wall — the per-knot rule is the evident intent. The Jacobian is analytic.
#pragma once

#include <span>
#include <vector>

#include "hanav/params.hpp"
#include "hanav/term.hpp"
#include "terms/common/clearance.hpp"
#include "terms/common/costmap_obstacles.hpp"

namespace hanav::plugins {

class HumanObstacleTerm final : public Term {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  Status prepare(const TermCycle& cycle) override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;

  // What the last prepare found (cold; for tests and diagnostics).
  [[nodiscard]] std::span<const Point2D> obstacle_points() const { return points_; }
  // Obstacles attached to knot `knot` of human band `human_index`, nearest first.
  [[nodiscard]] std::span<const Point2D> associated(int human_index, int knot) const;

 private:
  int slots_ = 1;  // obstacles evaluated per knot this cycle, set by prepare
  double epsilon_ = 0.1;
  terms::ClearancePenalty clearance_;
  terms::ObstacleAssociation association_;
  std::vector<Point2D> points_;                               // obstacle centres of this cycle
  std::vector<std::vector<terms::AttachedObstacles>> bands_;  // [human band][knot]
};

}  // namespace hanav::plugins
