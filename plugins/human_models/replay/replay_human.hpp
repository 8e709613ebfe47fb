// `replay` human model: follows one pedestrian of an ETH/UCY file.
//
// What it is for: real pedestrian motion (scenario.md `replay:`). `configure` reads `file` with
// `hanav::sdk::load_eth_ucy` and keeps the rows of `person_id`, each mapped to simulated time
//
//   t = (frame - start_frame) * frame_period      (frame = start_frame + t / frame_period)
//
// and to the map frame by p' = R(rotate) p + translate (rotation about the origin first).
// `step` places the human at the position linearly interpolated between the two rows around
// world.time + dt, heading along that segment (kept when the segment has no length), velocity =
// the segment's displacement / duration, omega = heading change / dt. Before the first row it sits
// at the first row (zero velocity, heading kept); from the last row's time on it stands at the last
// row (heading of the last moving segment) and `finished()` is true.
//
// A missing or malformed file, or a person who is not in it, makes `configure` fail with a status
// naming the file and the person. `step` keeps a cursor on the rows (time normally only grows; it
// falls back to a binary search when it does not) and does not allocate, throw or log.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hanav/human_model.hpp"
#include "hanav/params.hpp"

namespace hanav::plugins {

class ReplayHuman final : public HumanModel {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status reset(const HumanAgent& agent, std::uint64_t seed) override;
  bool step(const HumanWorldView& world, double dt, HumanTrack& self) override;
  [[nodiscard]] bool finished() const override { return finished_; }

  struct Sample {
    double t = 0.0;    // s of simulated time
    Point2D position;  // map frame
  };
  // The person's rows in simulated time and map frame (for tests and the simulator's bookkeeping).
  [[nodiscard]] const std::vector<Sample>& samples() const { return samples_; }

 private:
  // Index k with samples_[k].t <= t < samples_[k + 1].t; requires front().t <= t < back().t.
  std::size_t segment_at(double t);
  void set_heading_of(std::size_t segment);

  std::vector<Sample> samples_;
  std::size_t cursor_ = 0;
  double heading_ = 0.0;
  bool finished_ = false;
  bool reset_done_ = false;
};

}  // namespace hanav::plugins
