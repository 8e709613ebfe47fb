#include "dynamic_obstacle_term.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "hanav/sdk/penalties.hpp"

namespace hanav::plugins {

ParamSchema DynamicObstacleTerm::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("min_obstacle_dist", 0.3)
                 .unit("m")
                 .at_least(0.0)
                 .doc("clearance between the robot's and a human's discs below which the penalty starts (CoHAN 0.3)"));
  schema.add(ParamSpec::real("dynamic_obstacle_inflation_dist", 0.6)
                 .unit("m")
                 .at_least(0.0)
                 .doc("clearance below which the weak inflation penalty starts; off unless > min_obstacle_dist"));
  schema.add(ParamSpec::real("weight_dynamic_obstacle", 50.0)
                 .at_least(0.0)
                 .doc("relative weight of the clearance residuals (TEB weight_dynamic_obstacle)"));
  schema.add(ParamSpec::real("weight_dynamic_obstacle_inflation", 0.1)
                 .at_least(0.0)
                 .doc("relative weight of the inflation residuals (TEB weight_dynamic_obstacle_inflation)"));
  schema.add(ParamSpec::integer("max_obstacles", 4)
                 .range(1.0, 8.0)
                 .doc("nearest humans evaluated per knot; at most 4 with inflation (two residuals each)"));
  return schema;
}

Status DynamicObstacleTerm::configure(const Params& params, PluginHost& host) {
  min_obstacle_dist_ = params.real("min_obstacle_dist");
  inflation_dist_ = params.real("dynamic_obstacle_inflation_dist");
  sqrt_weight_obstacle_ = std::sqrt(params.real("weight_dynamic_obstacle"));
  sqrt_weight_inflation_ = std::sqrt(params.real("weight_dynamic_obstacle_inflation"));
  max_obstacles_ = static_cast<int>(params.integer("max_obstacles"));
  robot_radius_ = host.robot().footprint_radius;
  inflated_ = inflation_dist_ > min_obstacle_dist_;
  return terms::check_clearance_setup(host.instance_name(), robot_radius_, max_obstacles_, inflated_,
                                      "max_obstacles", "human");
}

TermSignature DynamicObstacleTerm::signature() const {
  return {.bands = TermBands::kRobot,
          .window = 1,
          .residuals = slots_ * (inflated_ ? 2 : 1),
          .placement = TermPlacement::kInterior,
          .analytic_jacobian = true};
}

std::span<const DynamicObstacleTerm::MovingDisc> DynamicObstacleTerm::selected(int knot) const {
  if (knot < 0 || knot >= static_cast<int>(knots_.size())) return {};
  const KnotHumans& k = knots_[static_cast<std::size_t>(knot)];
  return std::span<const MovingDisc>(k.humans.data(), static_cast<std::size_t>(k.count));
}

Status DynamicObstacleTerm::prepare(const TermCycle& cycle) {
  epsilon_ = cycle.penalty_epsilon;
  const std::span<const Knot> band = cycle.robot_band;
  knots_.assign(band.size(), KnotHumans{});
  humans_.clear();
  if (cycle.world != nullptr) {
    for (const HumanTrack& h : cycle.world->humans) {
      // A human with a band of its own is kept clear of by the social terms, not counted twice.
      if (std::any_of(cycle.banded_humans.begin(), cycle.banded_humans.end(),
                      [&](const BandedHuman& b) { return b.id == h.id; })) {
        continue;
      }
      const MovingDisc disc{h.id, h.pose.x, h.pose.y, h.velocity.vx, h.velocity.vy, h.radius};
      if (std::isfinite(disc.x) && std::isfinite(disc.y) && std::isfinite(disc.vx) && std::isfinite(disc.vy) &&
          std::isfinite(disc.radius)) {
        humans_.push_back(disc);
      }
    }
  }
  // Residual slots this cycle: as many as there are humans to evaluate.
  slots_ = std::min(max_obstacles_, static_cast<int>(humans_.size()));  // 0: no window this cycle
  if (humans_.empty() || band.size() < 3) return Status::ok();

  double time = band[0].dt;  // t_1; TEB AddEdgesDynamicObstacles accumulates ΔT the same way
  for (std::size_t i = 1; i + 1 < band.size(); ++i) {
    scratch_.clear();
    for (int h = 0; h < static_cast<int>(humans_.size()); ++h) {
      const MovingDisc& d = humans_[static_cast<std::size_t>(h)];
      const double gap = planar_norm(band[i].x - (d.x + time * d.vx), band[i].y - (d.y + time * d.vy)) - d.radius;
      scratch_.emplace_back(gap, h);
    }
    const std::size_t keep = std::min(scratch_.size(), static_cast<std::size_t>(slots_));
    std::partial_sort(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(keep), scratch_.end());
    KnotHumans& out = knots_[i];
    out.count = static_cast<int>(keep);
    for (std::size_t k = 0; k < keep; ++k) out.humans[k] = humans_[static_cast<std::size_t>(scratch_[k].second)];
    time += band[i].dt;
  }
  return Status::ok();
}

bool DynamicObstacleTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  std::fill(residuals.begin(), residuals.end(), 0.0);
  if (jacobian != nullptr) std::fill_n(jacobian, residuals.size() * kKnotSize, 0.0);
  const Knot& p = input.robot[0];
  const double t = input.time_at_first;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(t)) return false;
  if (input.first_index < 0 || input.first_index >= static_cast<int>(knots_.size())) return true;
  const KnotHumans& near = knots_[static_cast<std::size_t>(input.first_index)];
  for (int k = 0; k < near.count; ++k) {
    const MovingDisc& h = near.humans[static_cast<std::size_t>(k)];
    const double dx = p.x - (h.x + t * h.vx);
    const double dy = p.y - (h.y + t * h.vy);
    const double centre_distance = planar_norm(dx, dy);
    const double d = centre_distance - robot_radius_ - h.radius;
    const int row = slots_ + k;
    residuals[static_cast<std::size_t>(k)] =
        sqrt_weight_obstacle_ * sdk::penalty_bound_from_below(d, min_obstacle_dist_, epsilon_);
    if (inflated_) {
      residuals[static_cast<std::size_t>(row)] =
          sqrt_weight_inflation_ * sdk::penalty_bound_from_below(d, inflation_dist_, 0.0);
    }
    if (jacobian == nullptr) continue;
    const double de0 =
        sqrt_weight_obstacle_ * terms::penalty_bound_from_below_derivative(d, min_obstacle_dist_, epsilon_);
    const double de1 =
        inflated_ ? sqrt_weight_inflation_ * terms::penalty_bound_from_below_derivative(d, inflation_dist_, 0.0) : 0.0;
    if (de0 == 0.0 && de1 == 0.0) continue;  // clear of both distances: the rows stay zero
    const double ux = centre_distance > 0.0 ? dx / centre_distance : 0.0;
    const double uy = centre_distance > 0.0 ? dy / centre_distance : 0.0;
    jacobian[k * kKnotSize + 0] = de0 * ux;
    jacobian[k * kKnotSize + 1] = de0 * uy;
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
