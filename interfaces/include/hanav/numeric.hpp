// Checked conversions from double to the integers a file's numbers become - cells, steps, counts -
// in one place (issue #12: a cast before a clamp is undefined for values beyond the integer's range
// and made huge obstacles vanish from the map). Every conversion clamps or refuses first, and NaN
// has a defined result.
//
//   const int mx = hanav::floor_to_int(wx / resolution, 0, size_x);   // clamped, NaN -> 0
//   std::int64_t steps = 0;
//   if (!hanav::ceil_to_count(timeout / dt, kMaxSteps, steps)) { /* too many or not finite */ }
//
// Inline, no allocation, no throw (ABI 1.3: a plugin owns its copy).
#pragma once

#include <cmath>
#include <cstdint>

namespace hanav {

// floor(v) limited to [lo, hi], converted only once it is inside: NaN and -inf give lo, +inf hi.
inline int floor_to_int(double v, int lo, int hi) {
  if (hi < lo) return lo;  // an empty range (e.g. a grid of size 0 minus one)
  if (!(v >= static_cast<double>(lo))) return lo;  // below, or NaN
  if (v >= static_cast<double>(hi)) return hi;
  return static_cast<int>(std::floor(v));
}

// ceil(v) as a count in [0, max]: false (and `out` untouched) when v is NaN, negative beyond
// rounding (-1e-9) or above max. `slack` is subtracted first so that 120 / 0.05 is 2400, not 2401.
inline bool ceil_to_count(double v, std::int64_t max, std::int64_t& out, double slack = 1e-9) {
  constexpr std::int64_t kExact = std::int64_t{1} << 53;  // doubles hold every count up to here
  if (max > kExact) max = kExact;
  if (!(v >= -slack) || !(v - slack <= static_cast<double>(max))) return false;
  const double c = std::ceil(v - slack);
  out = c <= 0.0 ? 0 : static_cast<std::int64_t>(c);
  return true;
}

}  // namespace hanav
