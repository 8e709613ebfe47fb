// kind `mode_policy`: situation assessment that chooses the planning mode.
//
// What it is for: CoHAN's SingleBand / DualBand / VelObs / Backoff-recovery logic (`cohan_modes`,
// mission_spec.md §3) or a fixed mode (`fixed_mode`). It decides which humans get a band, which
// predictor serves each, and whether the goal is overridden (backoff).
// Lifecycle: configure -> assess* . `assess` runs once per cycle, may not allocate beyond the
// capacity of `decision`'s vectors, throw or log. The host hands the same `decision` every cycle;
// the policy overwrites every field. `input.world->goal` is the navigation goal (a new goal may
// arrive at any time); the host plans to `goal_override` while it is set and back to the
// navigation goal after. The local costmap of `input` is this cycle's, drawn with the humans the
// previous decision marked kStatic (CoHAN's human layers read the planner's previous states).
#pragma once

#include "hanav/costmap.hpp"
#include "hanav/plugin.hpp"
#include "hanav/world.hpp"

namespace hanav {

struct ModeInput {
  const WorldSnapshot* world = nullptr;
  const Costmap* costmap = nullptr;           // local costmap, for visibility ray tracing
  const Path* global_path = nullptr;          // may be null
  const TimedPath* last_robot_plan = nullptr; // may be null
  bool last_plan_ok = true;                   // false when the previous cycle failed to plan
};

class ModePolicy : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kModePolicy;
  [[nodiscard]] PluginKind kind() const final { return kKind; }

  virtual Status assess(const ModeInput& input, ModeDecision& decision) = 0;
};

}  // namespace hanav
