// `dynamic_obstacle` term: keep the robot's footprint clear of humans predicted at constant
// velocity (TEB EdgeDynamicObstacle; mission_spec.md §1.5).
//
// What it is for: one window per interior knot i (knots 1 … n−2), at the time t_i = Σ_{k<i} ΔT_k
// the framework fixes when it builds the problem (TermInput::time_at_first). Each tracked human of
// the cycle's world (map-frame centre c, velocity v = (velocity.vx, velocity.vy), radius r_h) is a
// disc moving at constant velocity, c(t) = c + t·v. With R the robot's footprint radius and ε the
// planner's penalty_epsilon:
//
//   d  = ‖p_i − c(t_i)‖ − R − r_h
//   e0 = penalty_bound_from_below(d, min_obstacle_dist, ε)
//   e1 = penalty_bound_from_below(d, dynamic_obstacle_inflation_dist, 0)
//
// Residuals: slot k = 0 … max_obstacles−1 holds √weight_dynamic_obstacle · e0 of the k-th human of
// the knot, and, when dynamic_obstacle_inflation_dist > min_obstacle_dist, slot max_obstacles + k
// holds √weight_dynamic_obstacle_inflation · e1; unused slots are 0. (TEB always has both
// components; with inflation_dist ≤ min_obstacle_dist e1 is active only where e0 is, and is dropped
// here to leave room for more humans.) A term has at most 8 residuals: max_obstacles ≤ 4 with
// inflation, ≤ 8 without.
//
// Humans with a band of their own this cycle (TermCycle::banded_humans) are skipped: the social terms
// keep the robot clear of them. `prepare` picks, per interior knot, the max_obstacles humans nearest to that knot at its time on
// the current band (TEB adds an edge for every dynamic obstacle at every interior knot; with few
// humans that is the same). The Jacobian is analytic (TEB's is numeric); t is fixed, so only the
// knot's x and y enter.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "hanav/params.hpp"
#include "hanav/term.hpp"
#include "terms/common/penalty_derivatives.hpp"

namespace hanav::plugins {

class DynamicObstacleTerm final : public Term {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  Status prepare(const TermCycle& cycle) override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;

  // A human as the term sees it: a disc moving at constant velocity.
  struct MovingDisc {
    int id = 0;
    double x = 0.0;
    double y = 0.0;
    double vx = 0.0;
    double vy = 0.0;
    double radius = 0.0;
  };
  // The humans evaluated at `knot`, nearest first (cold; for tests and diagnostics).
  [[nodiscard]] std::span<const MovingDisc> selected(int knot) const;

 private:
  struct KnotHumans {
    int count = 0;
    std::array<MovingDisc, terms::kMaxTermResiduals> humans{};
  };

  double min_obstacle_dist_ = 0.3;
  double inflation_dist_ = 0.6;
  double sqrt_weight_obstacle_ = 1.0;
  double sqrt_weight_inflation_ = 1.0;
  int max_obstacles_ = 4;
  int slots_ = 1;  // humans evaluated per knot this cycle (<= max_obstacles_), set by prepare
  bool inflated_ = true;
  double robot_radius_ = 0.0;
  double epsilon_ = 0.1;  // TermCycle's default until the first prepare

  std::vector<KnotHumans> knots_;  // indexed by knot
  std::vector<MovingDisc> humans_;
  std::vector<std::pair<double, int>> scratch_;  // (distance, human) of one knot
};

}  // namespace hanav::plugins
