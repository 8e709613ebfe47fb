// CoHAN's human Gaussian: the one implementation of the cost that the `human_safety` and
// `human_visibility` layers write around a human (mission_spec.md §5; CoHAN [CP]
// `human_layers/include/human_layers/human_layer.h` Gaussian2D and the cut-off of
// `src/static_human_layer.cpp` / `src/human_visibility_layer.cpp`; written anew here).
//
// For a cell centre at distance d (m) from the human's centre:
//
//   cost(d) = A / max(d, 1) · exp(−d² / (2·var))
//
// with A the amplitude and var = `radius` (CoHAN passes var = radius_, not radius², so the unit is
// loose; kept on purpose) or radius² when asked. A cell is written only if the radius the cost
// implies, √(−2·var·ln(cost / A)), is at most `radius`. That radius equals
// √(d² + 2·var·ln(max(d, 1))), so because of the 1/max(d, 1) factor the circle is cut at
// ≈ 1.254 m for radius 1.5 (var = 1.5), not at `radius`. Costs for radius 1.5, var = radius:
//
//   d = 0 → A,  0.5 m → 0.920 A,  1.0 m → 0.716 A,  1.25 m → 0.475 A,  beyond ≈ 1.254 m → nothing.
//
// Example:
//   const HumanGaussian g = HumanGaussian::make(150.0, 1.5, /*variance_is_radius=*/true);
//   std::uint8_t c = 0;
//   if (g.cost_at(0.5, c)) { /* c == 138 */ }
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "hanav/costmap.hpp"

namespace hanav::plugins::layers {

struct HumanGaussian {
  double amplitude = 0.0;  // A, cost at the centre (0..254)
  double radius = 0.0;     // m, the half-side of the visited square and the cut-off radius
  double variance = 0.0;   // var of the exponent

  static HumanGaussian make(double amplitude, double radius, bool variance_is_radius) {
    return {amplitude, radius, variance_is_radius ? radius : radius * radius};
  }

  // False when nothing can be drawn (radius or amplitude 0, or not finite).
  [[nodiscard]] bool drawable() const {
    return std::isfinite(amplitude) && std::isfinite(radius) && amplitude > 0.0 && radius > 0.0 && variance > 0.0;
  }

  // The unrounded cost(d) above.
  [[nodiscard]] double value(double distance_m) const {
    return amplitude / std::max(distance_m, 1.0) * std::exp(-distance_m * distance_m / (2.0 * variance));
  }

  // True when the cell at `distance_m` is written, with its cost ((uint8) truncation as CoHAN,
  // clamped to 254: never lethal-plus, never NO_INFORMATION).
  bool cost_at(double distance_m, std::uint8_t& cost_out) const {
    const double cost = value(distance_m);
    if (!(cost > 0.0)) return false;
    const double implied_radius_squared = -2.0 * variance * std::log(cost / amplitude);
    if (!(implied_radius_squared <= radius * radius)) return false;
    cost_out = static_cast<std::uint8_t>(std::min(cost, static_cast<double>(cost::kLethal)));
    return true;
  }
};

}  // namespace hanav::plugins::layers
