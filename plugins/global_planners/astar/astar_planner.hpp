// `astar` global planner: cost-aware 8-connected A* on a costmap.
//
// What it is for: the robot's global path, and human paths for predictors that plan. Cells are
// nodes; a move to one of the 8 neighbours costs its length (1 or sqrt(2) cells) times
//
//   1 + cost_factor * c / 252        c = cost of the cell entered (Nav2 cost values)
//
// so free space costs distance and inflated cells cost up to (1 + cost_factor) times more: the path
// keeps away from obstacles when the detour is cheaper than the cost it avoids (the weighting of
// Nav2's NavFn / Smac 2D planners, simplified to a linear factor). Cells with c >= lethal_cost are
// obstacles (default 253: inscribed and lethal); unknown cells (255) are obstacles unless
// `allow_unknown`, and then cost like 252, the most expensive free cell.
//
// Search (Hart, Nilsson, Raphael 1968, "A Formal Basis for the Heuristic Determination of Minimum
// Cost Paths"): the heuristic is the octile distance, the exact cost of an 8-connected path on free
// cells, hence admissible and consistent because every step factor is >= 1; the returned path is
// optimal for the step costs above (rounded to 1/65536 cell, see below). A diagonal move is not
// allowed between two blocked orthogonal neighbours (it would squeeze through a gap of zero
// width); passing one blocked corner is.
//
// Ties: costs are added and compared in fixed point (1/65536 cell; step costs and heuristic
// rounded alike, so the heuristic stays consistent), so every path of a band of equal-cost paths
// has exactly the same f. Ties on f go to the cell nearest the straight start-goal line (the
// cross-product tie-break of Patel's "Amit's A* pages"), then to the larger g (nearer the goal),
// then to the lower cell index: of the equal-cost paths, the one along the straight line, found
// with about one expansion per path cell; same inputs, same path. With floating-point sums the
// ties were decided by rounding noise and the search widened over the whole band (about 40
// expansions per path cell; issue #12).
//
// Output: world poses at cell centres; the first is the exact start pose (its own heading), the
// last the exact goal pose; every other heading points at the next pose. Statistics: `cost` is the
// sum of step costs in metres (= length on free cells), `length_m` the Euclidean length of the
// returned poses, `expanded_cells` the nodes taken off the open list.
//
// Buffers (per-cell g, parent, visit marks; the open list; the cell path) are kept between calls
// and grow only on the first call or when the map gets larger; `plan` never throws or logs.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "hanav/costmap.hpp"
#include "hanav/global_planner.hpp"
#include "hanav/params.hpp"

namespace hanav::plugins {

class AStarPlanner final : public GlobalPlanner {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status plan(const Costmap& costmap, const Pose2D& start, const Pose2D& goal, Path& path,
              PlanStatistics* statistics) override;

 private:
  struct OpenEntry {  // 24 bytes: the open list may hold one per cell
    std::uint64_t f = 0;
    std::uint64_t g = 0;
    std::uint32_t off_line = 0;  // |cross product| of (cell - start) and (goal - start), saturated
    std::uint32_t index = 0;
  };
  // Heap order: true when `a` should be expanded after `b`.
  static bool worse(const OpenEntry& a, const OpenEntry& b);
  void prepare_buffers(std::size_t cells);
  [[nodiscard]] bool traversable(std::uint8_t cost) const { return step_factor_[cost] > 0.0; }

  // Per cost value: the step multiplier, or 0 for an obstacle; and the straight and diagonal step
  // costs in fixed point (1/65536 cell), which the search adds and compares exactly.
  std::array<double, 256> step_factor_{};
  std::array<std::uint64_t, 256> straight_step_{};
  std::array<std::uint64_t, 256> diagonal_step_{};
  bool configured_ = false;

  std::vector<std::uint64_t> g_;
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> seen_;    // == generation_: g_ and parent_ are valid for this search
  std::vector<std::uint32_t> closed_;  // == generation_: expanded in this search
  std::uint32_t generation_ = 0;
  std::vector<OpenEntry> open_;        // binary heap, see `worse`
  std::vector<std::uint32_t> cell_path_;
};

}  // namespace hanav::plugins
