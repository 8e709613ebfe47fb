// Social geometry shared by the planner's social terms and the evaluation metrics.
//
// What it is for: one time-to-collision formula for the `ttc` / `ttc_plus` terms and the `min_ttc`
// metric (framework/eval/metrics.cpp), so that what the planner penalises and what the evaluation
// measures cannot drift apart. Two discs, one at p moving at v_p, one at q moving at v_q, summed
// radius R. With the relative position r = p − q and the relative velocity v = v_p − v_q, the
// discs touch when ‖r + v t‖ = R, i.e.
//
//   ‖v‖² t² + 2 (r·v) t + ‖r‖² − R² = 0,   t = (−r·v − √D) / ‖v‖²,   D = (r·v)² − ‖v‖² (‖r‖² − R²)
//
// the earlier root, when it is real and ≥ 0; otherwise the discs never touch (+inf).
// Sources: docs/spec/metrics.md `min_ttc`; CoHAN `g2o_types/edge_human_robot_ttc.h`
// (mission_spec.md §2.3.3), which writes the same root with C = q − p = −r and V = v: ttc =
// (C·V − √f) / ‖V‖², f = (C·V)² − ‖V‖²(‖C‖² − R²) = D, and requires C·V > 0 (i.e. r·v < 0: closing).
//
//   double t = hanav::sdk::disc_time_to_collision(rx, ry, vx, vy, R);                  // the metric
//   double g[4];
//   double t = hanav::sdk::disc_time_to_collision(rx, ry, vx, vy, R, DiscOverlap::kZero, g);  // a term
//
// The two callers differ only on discs that already overlap (‖r‖ < R): the metric calls the time
// +inf ("not a time to collision", metrics.md), CoHAN's edge calls it 0 (DiscOverlap::kZero).
// At D = 0 exactly (grazing) the root −r·v / ‖v‖² is returned (CoHAN's edge requires f > 0 and
// returns +inf there: a difference on a set of measure zero).
//
// Header-only; <cmath> and <limits> only.
#pragma once

#include <cmath>
#include <limits>

namespace hanav::sdk {

// What disc_time_to_collision returns for discs that already overlap (‖r‖ ≤ R).
enum class DiscOverlap {
  kInfinite,  // +inf, except at exactly ‖r‖ = R while closing (0): the metric (metrics.md)
  kZero,      // 0: CoHAN's EdgeHumanRobotTTC
};

// Time until two discs touch (see the header comment), +inf when never. `gradient`, if not null,
// receives d t / d(rx, ry, vx, vy) where t is finite and varies (zeros elsewhere; at D = 0, where
// the derivative does not exist, the terms through √D are left out so that it stays finite).
// The value does not depend on whether a gradient is asked for (bit for bit).
inline double disc_time_to_collision(double rx, double ry, double vx, double vy, double combined_radius,
                                     DiscOverlap overlap = DiscOverlap::kInfinite, double* gradient = nullptr) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (gradient != nullptr) gradient[0] = gradient[1] = gradient[2] = gradient[3] = 0.0;
  const double r_sq = rx * rx + ry * ry;
  const double radius_sq = combined_radius * combined_radius;
  if (overlap == DiscOverlap::kZero && r_sq <= radius_sq) return 0.0;
  const double a = vx * vx + vy * vy;
  if (a <= 0.0) return kInf;
  const double b = rx * vx + ry * vy;
  const double discriminant = b * b - a * (r_sq - radius_sq);
  if (discriminant < 0.0) return kInf;
  const double root = std::sqrt(discriminant);
  const double t = (-b - root) / a;
  if (!(t >= 0.0)) return kInf;
  if (gradient != nullptr) {
    // t = (−b − √D)/a with a = v·v, b = r·v, D = b² − a(r·r − R²):
    //   dt/dr = (−v − (b v − a r)/√D) / a
    //   dt/dv = (−r − (b r − (r·r − R²) v)/√D) / a − 2 t v / a
    const double inv_root = root > 0.0 ? 1.0 / root : 0.0;
    const double excess = r_sq - radius_sq;
    gradient[0] = (-vx - (b * vx - a * rx) * inv_root) / a;
    gradient[1] = (-vy - (b * vy - a * ry) * inv_root) / a;
    gradient[2] = (-rx - (b * rx - excess * vx) * inv_root) / a - 2.0 * t * vx / a;
    gradient[3] = (-ry - (b * ry - excess * vy) * inv_root) / a - 2.0 * t * vy / a;
  }
  return t;
}

}  // namespace hanav::sdk
