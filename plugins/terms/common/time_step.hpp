// The time-optimality residual of one band segment, shared by the robot's `time_optimal` term and
// the humans' `human_time_optimal` term (TEB EdgeTimeOptimal; mission_spec.md §1.5 and §2.2; CoHAN
// `g2o_types/edge_time_optimal.h`).
//
// What it is for: r = scale · ΔT_i of the segment's first knot, so the cost is scale² · Σ ΔT_i²
// (the paper writes (Σ ΔT)²; the code sums squares). The window is a segment (knots i, i+1): every
// window holds exactly one free ΔT (a one-knot window over every knot would also bind the last
// knot, whose ΔT is fixed at 0). dr/dΔT_i = scale; nothing else enters.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

#include "hanav/term.hpp"

namespace hanav::plugins::terms {

// `residuals.size() == 1`; `jacobian` null or 1 x 8. False if the residual is not finite.
inline bool time_step_residual(const Knot& first, double scale, std::span<double> residuals, double* jacobian) {
  residuals[0] = scale * first.dt;
  if (jacobian != nullptr) {
    std::fill_n(jacobian, 2 * kKnotSize, 0.0);
    jacobian[3] = scale;  // d r / d ΔT_i
  }
  return std::isfinite(residuals[0]);
}

}  // namespace hanav::plugins::terms
