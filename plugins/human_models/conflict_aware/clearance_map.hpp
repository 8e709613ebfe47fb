// The map a `conflict_aware` human plans on: the static map with its own body's clearance.
//
// What it is for: world.map is the simulator's static map (walls 254, free 0): a planner on it
// returns paths that graze walls, which a person of radius r cannot walk, and a carrot on such a
// path around a corner points into the wall. InHuS plans the avatar's path on an inflated
// costmap; so do we: cells whose centre is within r of a wall cell's edge become 253 (inscribed,
// an obstacle for `astar` and most planners), and cost then falls linearly from 252 to 1 over the
// next `clearance` metres, so a cost-aware planner keeps the path that far off walls when it can.
// Wall cells (cost >= wall_cost) keep their cost; a free cell keeps a higher cost it already had.
//
// Distances come from a two-pass 8-neighbour chamfer transform (steps 1 and sqrt 2 cells;
// Borgefors 1986, "Distance transformations in digital images"), within 8 % of Euclidean.
// Cost: O(cells) once per map (a few ms for 300 000 cells); keeps one byte per cell (a float per cell
// while building); rebuilt only when the static map changes (other geometry or storage). Cold:
// allocates when (re)built.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "hanav/costmap.hpp"

namespace hanav::plugins::human_models {

class ClearanceMap {
 public:
  // Rebuilds from `map` unless it was built from the same map (geometry and cell storage).
  void update(const Costmap& map, double radius, double clearance, int wall_cost);
  [[nodiscard]] const Costmap& costmap() const { return costmap_; }
  [[nodiscard]] bool built() const { return source_ != nullptr; }
  // Marks the cells whose centre lies within `radius` of (x, y) lethal (an agent in the way, for one
  // plan) until restore() puts them back. Allocates only when the disc outgrows earlier ones.
  void stamp_disc(double x, double y, double radius);
  void restore();

 private:
  std::vector<std::pair<std::size_t, std::uint8_t>> stamped_;
  Costmap costmap_;
  const std::uint8_t* source_ = nullptr;
  GridGeometry source_geometry_;
};

}  // namespace hanav::plugins::human_models
