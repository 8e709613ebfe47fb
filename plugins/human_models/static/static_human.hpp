// `static` human model: a person who stands still for the whole run.
//
// What it is for: obstacles that are people (someone waiting, a queue, a person at a counter), so
// that human-aware layers and terms see a human rather than a wall. The human stands at
// `agent.start`, facing its yaw, with zero velocity on every step; it has no goal to reach, so
// `finished()` is true from the start (it will never move).
//
// It has no parameters. `reset` only rejects a start pose that is not finite.
#pragma once

#include <cstdint>

#include "hanav/human_model.hpp"
#include "hanav/params.hpp"

namespace hanav::plugins {

class StaticHuman final : public HumanModel {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status reset(const HumanAgent& agent, std::uint64_t seed) override;
  bool step(const HumanWorldView& world, double dt, HumanTrack& self) override;
  [[nodiscard]] bool finished() const override { return true; }

 private:
  Pose2D pose_;
};

}  // namespace hanav::plugins
