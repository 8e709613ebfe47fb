// `inflation` layer: Nav2's exponential cost decay around lethal cells.
//
// What it is for: after the layers that mark obstacles (static map, obstacles, humans), it spreads
// cost around every lethal cell (254) so planners keep the robot's footprint clear of obstacles and
// prefer to stay away from them. Each cell gets the cost of its distance d (m, between cell centres)
// to the nearest lethal cell (navigation2 `nav2_costmap_2d/include/nav2_costmap_2d/inflation_layer.hpp`
// computeCost; ecosystem.md §1.2):
//
//   d = 0                      254  lethal
//   0 < d <= inscribed_radius  253  inscribed: the robot's centre here means a collision
//   inscribed_radius < d <= inflation_radius
//                              floor(252 * exp(-cost_scaling_factor * (d - inscribed_radius)))
//   d > inflation_radius       nothing (0)
//
// A cell's cost is never lowered (maximum with what earlier layers wrote). An unknown cell (255)
// is only overwritten, as in Nav2 InflationLayer::updateCosts, by an inscribed or lethal cost, or
// by any positive cost when `inflate_unknown` is set; otherwise it stays unknown.
//
// Differences from Nav2, on purpose: the radius is compared in metres (Nav2 rounds it up to whole
// cells, ceil(inflation_radius / resolution)); and the nearest lethal cell is exact (Nav2's
// breadth-first wave can attribute a cell to a slightly farther obstacle).
//
// Method: `on_geometry` precomputes a (2R+1)^2 kernel of costs over cell offsets (R = inflation
// radius in cells). `update_costs` visits the lethal cells in the window grown by R that have a
// non-lethal 4-neighbour (the nearest lethal cell of any free cell is such a boundary cell: a
// 4-neighbour on the free cell's side would be nearer), and stamps the kernel onto the window with
// the rule above. Cost ~ boundary cells x (2R+1)^2; nothing is allocated per cycle.
#pragma once

#include <cstdint>
#include <vector>

#include "hanav/costmap.hpp"
#include "hanav/layer.hpp"
#include "hanav/params.hpp"

namespace hanav::plugins {

class InflationLayer final : public Layer {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status on_geometry(const GridGeometry& geometry) override;
  void update_bounds(const LayerContext& context, WorldBounds& bounds) override;
  void update_costs(const LayerContext& context, Costmap& master, const CellBounds& window) override;

  // The cost at `distance_m` from the nearest lethal cell (the table above).
  [[nodiscard]] std::uint8_t cost_at_distance(double distance_m) const;
  // The radius in use: the `inscribed_radius` parameter when > 0, else the robot's footprint radius.
  [[nodiscard]] double inscribed_radius() const { return inscribed_radius_; }

 private:
  double inflation_radius_ = 0.55;
  double cost_scaling_factor_ = 10.0;
  double inscribed_radius_ = 0.0;
  bool inflate_unknown_ = false;
  bool configured_ = false;

  double kernel_resolution_ = 0.0;
  int kernel_radius_ = 0;             // R, cells
  std::vector<std::uint8_t> kernel_;  // (2R+1)^2 costs, row-major over (dy, dx) in [-R, R]
};

}  // namespace hanav::plugins
