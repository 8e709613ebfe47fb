#include "mode_policies/common/line_of_sight.hpp"

#include <algorithm>

namespace hanav::mode_policies {

bool line_of_sight(const Costmap& map, Point2D from, Point2D to, int steps, double from_clearance,
                   double to_clearance) {
  const int n = std::max(steps, 1);
  const double dx = to.x - from.x;
  const double dy = to.y - from.y;
  const double length = planar_norm(dx, dy);
  for (int i = 0; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    const double along = f * length;
    if (along < from_clearance || length - along < to_clearance) continue;  // inside a body
    int mx = 0;
    int my = 0;
    if (!map.world_to_map(from.x + f * dx, from.y + f * dy, mx, my)) continue;  // off the map: no block
    if (map.at(static_cast<unsigned>(mx), static_cast<unsigned>(my)) == cost::kLethal) return false;
  }
  return true;
}

}  // namespace hanav::mode_policies
