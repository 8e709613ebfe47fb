// `fixed_mode` mode policy: always the same planning mode, for A/B runs against `cohan_modes`.
//
// Every cycle: mode = `mode` (SingleBand, DualBand or VelObs; Backoff is a recovery, not a mode one
// can plan in, and is refused by configure). Unless SingleBand, the `max_bands` nearest humans
// within `planning_radius` in front of the robot (the candidates of CoHAN's situation assessment,
// mission_spec.md §3.2 step 3, mode_policies/common/human_candidates.hpp) get a band, each served
// by the predictor instance `predictor`. No ray tracing: a candidate is reported visible. A human's
// state is MOVING when its speed ‖(vx, vy)‖ exceeds `still_speed`, else STATIC. No goal override;
// goal success is always reportable. reason: "fixed <mode>".
#pragma once

#include <string>
#include <vector>

#include "hanav/mode_policy.hpp"
#include "mode_policies/common/decision_buffers.hpp"
#include "mode_policies/common/human_candidates.hpp"

namespace hanav::plugins {

class FixedModePolicy final : public ModePolicy {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status assess(const ModeInput& input, ModeDecision& decision) override;

 private:
  PlanningMode mode_ = PlanningMode::kDualBand;
  int max_bands_ = 2;
  double planning_radius_ = 10.0;
  std::string predictor_ = "velocity";
  double still_speed_ = 0.1;
  double footprint_radius_ = 0.34;

  std::vector<mode_policies::Placement> placements_;
  std::vector<mode_policies::Candidate> candidates_;
  mode_policies::ReasonText text_;
};

}  // namespace hanav::plugins
