// What the robot's tracker reports (scenario `run.perception`): humans within range and field of
// view, optionally hidden behind walls (ray traced on the simulator's map), with optional Gaussian
// noise, at the tracker's rate. Deterministic for a seed.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "framework/scenario/scenario.hpp"
#include "hanav/costmap.hpp"
#include "hanav/sdk/random.hpp"
#include "hanav/types.hpp"

namespace hanav::framework::sim {

// True when the straight segment a-b crosses no lethal cell of `map` (cells visited by a grid walk,
// Amanatides & Woo 1987); the end cells themselves are not tested.
bool line_of_sight(const Costmap& map, Point2D a, Point2D b);

class Perception {
 public:
  Perception(const scenario::Perception& settings, std::uint64_t seed) : settings_(settings), rng_(seed) {}

  // True when the tracker publishes at `time` (every 1/rate_hz s, starting at 0).
  [[nodiscard]] bool due(double time) const { return time + 1e-9 >= next_time_; }

  // The humans the robot sees at `time`; `out` is replaced. `truth` holds the present humans.
  void observe(double time, const Pose2D& robot, const Costmap& map, std::span<const HumanTrack> truth,
               std::vector<HumanTrack>& out);

 private:
  scenario::Perception settings_;
  sdk::Random rng_;
  double next_time_ = 0.0;
};

}  // namespace hanav::framework::sim
