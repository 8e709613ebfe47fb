// `social_force` human model: a pedestrian walking to its goal by the social force model.
//
// What it is for: simulated humans that avoid each other, the robot and walls the way crowd
// simulators do (pedsim, lightsfm, PySocialForce, HuNavSim): Moussaïd et al. 2009's variant of the
// social force model, computed by human_models/common/social_force.hpp (formulas and sources
// there and in README.md). The human walks its waypoints in order, then its goal, at its desired
// speed v0 = HumanAgent::speed (the speed cap is max_speed_factor · v0); a waypoint counts as passed
// within `waypoint_tolerance`, the final target as reached within `goal_tolerance`; then the human
// stands still and finished() is true. A human without waypoints and goal stands still.
// It does not plan: it heads straight at its next target and only walls push it (so a wall between
// it and its goal can trap it; use `conflict_aware` for humans that plan). Pauses are ignored.
//
// Lifecycle: configure -> reset(agent, seed) -> step* ; reset may come again (crowd respawn).
// `step` does not allocate, throw or log.
#pragma once

#include <cstdint>

#include "hanav/human_model.hpp"
#include "hanav/params.hpp"
#include "human_models/common/goal_sequence.hpp"
#include "human_models/common/social_force.hpp"

namespace hanav::plugins {

class SocialForceModel final : public HumanModel {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status reset(const HumanAgent& agent, std::uint64_t seed) override;
  bool step(const HumanWorldView& world, double dt, HumanTrack& self) override;
  [[nodiscard]] bool finished() const override { return finished_; }

 private:
  human_models::SocialForceWalker walker_;
  human_models::GoalSequence goals_;
  double goal_tolerance_ = 0.3;
  double waypoint_tolerance_ = 0.5;
  double speed_ = 1.2;
  bool configured_ = false;
  bool reset_ = false;
  bool finished_ = false;
};

}  // namespace hanav::plugins
