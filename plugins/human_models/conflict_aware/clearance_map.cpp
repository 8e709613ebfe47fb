#include "clearance_map.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace hanav::plugins::human_models {

void ClearanceMap::update(const Costmap& map, double radius, double clearance, int wall_cost) {
  if (source_ == map.cells().data() && source_geometry_ == map.geometry()) return;
  source_ = map.cells().data();
  source_geometry_ = map.geometry();
  costmap_ = map;
  const int nx = static_cast<int>(map.size_x());
  const int ny = static_cast<int>(map.size_y());
  const std::size_t n = map.cells().size();
  constexpr float kFar = 1e30F;
  std::vector<float> distance(n, kFar);  // cells to the nearest wall cell's centre
  const std::vector<std::uint8_t>& cells = map.cells();
  for (std::size_t i = 0; i < n; ++i)
    if (cells[i] >= wall_cost) distance[i] = 0.0F;
  const auto relax = [&](int x, int y, int dx, int dy, float step) {
    const int px = x + dx;
    const int py = y + dy;
    if (px < 0 || py < 0 || px >= nx || py >= ny) return;
    float& d = distance[static_cast<std::size_t>(y) * nx + x];
    d = std::min(d, distance[static_cast<std::size_t>(py) * nx + px] + step);
  };
  const auto diagonal = static_cast<float>(std::numbers::sqrt2);
  for (int y = 0; y < ny; ++y)  // forward pass: neighbours already visited (below, left)
    for (int x = 0; x < nx; ++x) {
      relax(x, y, -1, 0, 1.0F);
      relax(x, y, -1, -1, diagonal);
      relax(x, y, 0, -1, 1.0F);
      relax(x, y, 1, -1, diagonal);
    }
  for (int y = ny - 1; y >= 0; --y)  // backward pass: above, right
    for (int x = nx - 1; x >= 0; --x) {
      relax(x, y, 1, 0, 1.0F);
      relax(x, y, 1, 1, diagonal);
      relax(x, y, 0, 1, 1.0F);
      relax(x, y, -1, 1, diagonal);
    }
  const double resolution = map.resolution();
  std::vector<std::uint8_t>& out = costmap_.cells();
  for (std::size_t i = 0; i < n; ++i) {
    if (cells[i] >= wall_cost || distance[i] >= kFar) continue;
    // From this cell's centre to the wall cell's edge (half a cell nearer than its centre).
    const double gap = distance[i] * resolution - 0.5 * resolution;
    std::uint8_t c = 0;
    if (gap <= radius) {
      c = cost::kInscribed;
    } else if (clearance > 0.0 && gap < radius + clearance) {
      c = static_cast<std::uint8_t>(1.0 + (cost::kMaxNonObstacle - 1.0) * (1.0 - (gap - radius) / clearance));
    }
    out[i] = std::max(out[i], c);
  }
}

void ClearanceMap::stamp_disc(double x, double y, double radius) {
  restore();
  if (!built() || !(radius > 0.0) || !std::isfinite(x) || !std::isfinite(y)) return;
  const GridGeometry& g = costmap_.geometry();
  const double r = std::min(radius, 100.0);
  const auto cell = [&](double v, double origin, unsigned size) {
    return static_cast<int>(std::clamp(std::floor((v - origin) / g.resolution), -1.0, static_cast<double>(size)));
  };
  const int x0 = std::max(0, cell(x - r, g.origin_x, g.size_x));
  const int x1 = std::min(static_cast<int>(g.size_x) - 1, cell(x + r, g.origin_x, g.size_x));
  const int y0 = std::max(0, cell(y - r, g.origin_y, g.size_y));
  const int y1 = std::min(static_cast<int>(g.size_y) - 1, cell(y + r, g.origin_y, g.size_y));
  std::vector<std::uint8_t>& cells = costmap_.cells();
  for (int my = y0; my <= y1; ++my) {
    for (int mx = x0; mx <= x1; ++mx) {
      const Point2D c = costmap_.map_to_world(mx, my);
      if (planar_norm(c.x - x, c.y - y) > r) continue;
      const std::size_t i = static_cast<std::size_t>(my) * g.size_x + static_cast<std::size_t>(mx);
      stamped_.emplace_back(i, cells[i]);
      cells[i] = cost::kLethal;
    }
  }
}

void ClearanceMap::restore() {
  std::vector<std::uint8_t>& cells = costmap_.cells();
  for (const auto& [i, value] : stamped_) cells[i] = value;
  stamped_.clear();
}

}  // namespace hanav::plugins::human_models
