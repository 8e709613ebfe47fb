// Costmap grid with Nav2 cost values.
//
// What it is for: the 2-D grid that `layer` plugins write and planners read. Geometry follows
// Nav2 (ecosystem.md §1.2): origin at the lower-left corner of cell (0, 0), row-major index
// `my * size_x + mx`, world coordinates of a cell are its centre.
// Hot-path rule: accessors never allocate; `resize` is the only allocating call.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "hanav/numeric.hpp"
#include "hanav/types.hpp"

namespace hanav {

namespace cost {
inline constexpr std::uint8_t kFree = 0;
inline constexpr std::uint8_t kMaxNonObstacle = 252;
inline constexpr std::uint8_t kInscribed = 253;
inline constexpr std::uint8_t kLethal = 254;
inline constexpr std::uint8_t kUnknown = 255;
}  // namespace cost

struct GridGeometry {
  unsigned size_x = 0;
  unsigned size_y = 0;
  double resolution = 0.05;  // m per cell
  double origin_x = 0.0;     // m, lower-left corner of cell (0, 0)
  double origin_y = 0.0;
  friend bool operator==(const GridGeometry&, const GridGeometry&) = default;
};

// Half-open cell window [min_x, max_x) x [min_y, max_y).
struct CellBounds {
  int min_x = 0;
  int min_y = 0;
  int max_x = 0;
  int max_y = 0;
  [[nodiscard]] bool empty() const { return max_x <= min_x || max_y <= min_y; }
};

// World-frame rectangle that a layer wants updated (the first pass of the two-pass update).
struct WorldBounds {
  double min_x = 1e300;
  double min_y = 1e300;
  double max_x = -1e300;
  double max_y = -1e300;
  void include(double x, double y) {
    min_x = std::min(min_x, x);
    min_y = std::min(min_y, y);
    max_x = std::max(max_x, x);
    max_y = std::max(max_y, y);
  }
  [[nodiscard]] bool empty() const { return max_x < min_x || max_y < min_y; }
};

class Costmap {
 public:
  Costmap() = default;
  explicit Costmap(const GridGeometry& geometry, std::uint8_t fill = cost::kFree) { resize(geometry, fill); }

  void resize(const GridGeometry& geometry, std::uint8_t fill = cost::kFree) {
    geometry_ = geometry;
    cells_.assign(static_cast<std::size_t>(geometry.size_x) * geometry.size_y, fill);
  }
  void fill(std::uint8_t value) { std::fill(cells_.begin(), cells_.end(), value); }

  [[nodiscard]] const GridGeometry& geometry() const { return geometry_; }
  [[nodiscard]] unsigned size_x() const { return geometry_.size_x; }
  [[nodiscard]] unsigned size_y() const { return geometry_.size_y; }
  [[nodiscard]] double resolution() const { return geometry_.resolution; }

  [[nodiscard]] bool in_bounds(int mx, int my) const {
    return mx >= 0 && my >= 0 && mx < static_cast<int>(geometry_.size_x) && my < static_cast<int>(geometry_.size_y);
  }
  [[nodiscard]] std::size_t index(unsigned mx, unsigned my) const {
    return static_cast<std::size_t>(my) * geometry_.size_x + mx;
  }
  [[nodiscard]] std::uint8_t at(unsigned mx, unsigned my) const { return cells_[index(mx, my)]; }
  void set(unsigned mx, unsigned my, std::uint8_t value) { cells_[index(mx, my)] = value; }

  // World -> cell (floor). Returns false when the point lies outside the grid (or is NaN); a
  // point far outside gives a cell just outside (-1 or the size), never an overflowed int.
  bool world_to_map(double wx, double wy, int& mx, int& my) const {
    mx = floor_to_int((wx - geometry_.origin_x) / geometry_.resolution, -1, static_cast<int>(geometry_.size_x));
    my = floor_to_int((wy - geometry_.origin_y) / geometry_.resolution, -1, static_cast<int>(geometry_.size_y));
    return in_bounds(mx, my);
  }
  // Cell -> world coordinates of the cell centre.
  [[nodiscard]] Point2D map_to_world(int mx, int my) const {
    return {geometry_.origin_x + (mx + 0.5) * geometry_.resolution,
            geometry_.origin_y + (my + 0.5) * geometry_.resolution};
  }
  // Cost at a world point; `cost::kUnknown` outside the grid.
  [[nodiscard]] std::uint8_t cost_at(double wx, double wy) const {
    int mx = 0;
    int my = 0;
    return world_to_map(wx, wy, mx, my) ? at(static_cast<unsigned>(mx), static_cast<unsigned>(my)) : cost::kUnknown;
  }
  // Cells covering a world rectangle, clipped to the grid.
  [[nodiscard]] CellBounds to_cells(const WorldBounds& b) const {
    if (b.empty()) return {};
    // Clamped before the conversion: a rectangle reaching 1e300 m still covers the grid's edge.
    const auto clip_x = [&](double v) {
      return floor_to_int((v - geometry_.origin_x) / geometry_.resolution, 0, static_cast<int>(geometry_.size_x));
    };
    const auto clip_y = [&](double v) {
      return floor_to_int((v - geometry_.origin_y) / geometry_.resolution, 0, static_cast<int>(geometry_.size_y));
    };
    return {clip_x(b.min_x), clip_y(b.min_y), std::min(clip_x(b.max_x) + 1, static_cast<int>(geometry_.size_x)),
            std::min(clip_y(b.max_y) + 1, static_cast<int>(geometry_.size_y))};
  }
  [[nodiscard]] CellBounds full_bounds() const {
    return {0, 0, static_cast<int>(geometry_.size_x), static_cast<int>(geometry_.size_y)};
  }

  [[nodiscard]] const std::vector<std::uint8_t>& cells() const { return cells_; }
  std::vector<std::uint8_t>& cells() { return cells_; }

 private:
  GridGeometry geometry_;
  std::vector<std::uint8_t> cells_;
};

}  // namespace hanav
