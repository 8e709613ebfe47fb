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
// Cost: O(cells) once per map and body (a few ms for 300 000 cells). Shared: every human of a
// process with the same map (storage and geometry), radius, clearance and wall cost plans on one
// immutable copy (issue #12: 200 humans built 200 maps, 17 % of a run and most of its memory).
// Stamping an agent in (a detour) writes into one scratch copy per thread, which restore() puts
// back: stamp, plan, restore, before another human of the thread stamps. Rebuilt only when
// the static map changes (other geometry or storage). Cold: allocates when (re)built. The cache is
// guarded by a mutex, so humans of episodes in several threads share it safely.
#pragma once

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "hanav/costmap.hpp"

namespace hanav::plugins::human_models {

class ClearanceMap {
 public:
  ClearanceMap() = default;
  ~ClearanceMap();  // puts back stamps left in the thread's scratch copy
  ClearanceMap(const ClearanceMap&) = delete;
  ClearanceMap& operator=(const ClearanceMap&) = delete;
  // Takes the shared map of `map` and these settings, building it if no human holds it yet;
  // nothing when it already has it.
  void update(const Costmap& map, double radius, double clearance, int wall_cost);
  // The shared map, or the thread's scratch copy while this map's stamps are in it. Call update()
  // first.
  [[nodiscard]] const Costmap& costmap() const;
  [[nodiscard]] bool built() const { return base_ != nullptr; }
  // Marks the cells whose centre lies within `radius` of (x, y) lethal (an agent in the way, for one
  // plan) until restore() puts them back. Allocates only when the disc outgrows earlier ones (and
  // the thread's scratch copy when it was last made of another map).
  void stamp_disc(double x, double y, double radius);
  void restore();

 private:
  std::shared_ptr<const Costmap> base_;
  std::vector<std::pair<std::size_t, std::uint8_t>> stamped_;
  const std::uint8_t* source_ = nullptr;  // what base_ was taken for
  GridGeometry source_geometry_;
  double radius_ = 0.0;
  double clearance_ = 0.0;
  int wall_cost_ = 0;
};

// The clearance map of `map` (exposed for tests): built, or shared with whoever holds it.
std::shared_ptr<const Costmap> shared_clearance(const Costmap& map, double radius, double clearance, int wall_cost);

}  // namespace hanav::plugins::human_models
