// The clearance residuals of one disc to one point obstacle, shared by the robot's `obstacle` term
// and the humans' `human_obstacle` term (TEB EdgeObstacle / EdgeInflatedObstacle; mission_spec.md
// §1.5 and §2.2; CoHAN `g2o_types/edge_obstacle.h`).
//
// What it is for: with (dx, dy) = knot − obstacle centre, the disc's radius R and ε the planner's
// penalty_epsilon:
//
//   d  = ‖(dx, dy)‖ − R
//   e0 = penalty_bound_from_below(d, min_distance, ε)
//        (if cost_exponent ≠ 1 and min_distance > 0: e0 = m (e0 / m)^exponent, m = min_distance)
//   e1 = penalty_bound_from_below(d, inflation_distance, 0)         only if `inflated`
//
// `write` puts sqrt_weight · e0 in row `slot` and, if inflated, sqrt_weight_inflation · e1 in row
// `slots + slot` of a one-knot window (Jacobian rows of kKnotSize columns; only x and y enter:
// d d / d p = (p − c) / ‖p − c‖, 0 at p = c). The caller zeroes the rows first: a row clear of
// both distances is left as it is.
#pragma once

#include <cmath>
#include <span>

#include "hanav/sdk/penalties.hpp"
#include "hanav/term.hpp"
#include "hanav/types.hpp"
#include "terms/common/penalty_derivatives.hpp"

namespace hanav::plugins::terms {

struct ClearancePenalty {
  double min_distance = 0.3;        // m, clearance below which e0 starts
  double inflation_distance = 0.6;  // m, clearance below which e1 starts
  double sqrt_weight = 1.0;         // √ of the relative weight of e0
  double sqrt_weight_inflation = 1.0;
  double cost_exponent = 1.0;
  bool inflated = false;  // e1 rows present

  void write(double dx, double dy, double radius, double epsilon, int slot, int slots, std::span<double> residuals,
             double* jacobian) const {
    const double centre_distance = planar_norm(dx, dy);
    const double d = centre_distance - radius;
    double e0 = sdk::penalty_bound_from_below(d, min_distance, epsilon);
    double de0 = penalty_bound_from_below_derivative(d, min_distance, epsilon);
    if (cost_exponent != 1.0 && min_distance > 0.0 && e0 > 0.0) {
      const double ratio = e0 / min_distance;
      de0 *= cost_exponent * std::pow(ratio, cost_exponent - 1.0);
      e0 = min_distance * std::pow(ratio, cost_exponent);
    }
    residuals[static_cast<std::size_t>(slot)] = sqrt_weight * e0;
    const int row = slots + slot;
    if (inflated) {
      residuals[static_cast<std::size_t>(row)] =
          sqrt_weight_inflation * sdk::penalty_bound_from_below(d, inflation_distance, 0.0);
    }
    if (jacobian == nullptr) return;
    const double de1 =
        inflated ? sqrt_weight_inflation * penalty_bound_from_below_derivative(d, inflation_distance, 0.0) : 0.0;
    if (de0 == 0.0 && de1 == 0.0) return;  // clear of both distances: the rows stay zero
    const double ux = centre_distance > 0.0 ? dx / centre_distance : 0.0;
    const double uy = centre_distance > 0.0 ? dy / centre_distance : 0.0;
    jacobian[slot * kKnotSize + 0] = sqrt_weight * de0 * ux;
    jacobian[slot * kKnotSize + 1] = sqrt_weight * de0 * uy;
    if (inflated) {
      jacobian[row * kKnotSize + 0] = de1 * ux;
      jacobian[row * kKnotSize + 1] = de1 * uy;
    }
  }
};

}  // namespace hanav::plugins::terms
