// The mode step of the control cycle (ARCHITECTURE.md §6): CoHAN's situation assessment by the
// pipeline's `mode_policy` node (mission_spec.md §3), when the pipeline has one.
//
// Before the costmaps are updated, `marked` hands the layers the world with each human's state as
// the previous decision assessed it (CoHAN's human layers draw the humans the planner last marked
// STATIC; the policy itself needs this cycle's costmap to ray-trace). `assess` then runs the policy
// on the updated local costmap. Without a policy the decision stays SingleBand with no override and
// the band planner chooses its bands itself (`human_bands`).
#pragma once

#include "hanav/mode_policy.hpp"

namespace hanav::framework {

class ModeStep {
 public:
  explicit ModeStep(ModePolicy* policy);

  // The world with the previous decision's human states (unassessed humans keep kUnknown).
  const WorldSnapshot& marked(const WorldSnapshot& world);
  // Runs the policy (a no-op without one). A failing policy leaves a SingleBand decision without
  // override and returns its status.
  Status assess(const ModeInput& input);

  [[nodiscard]] bool active() const { return policy_ != nullptr; }
  [[nodiscard]] const ModeDecision& decision() const { return decision_; }

 private:
  ModePolicy* policy_;
  ModeDecision decision_;
  WorldSnapshot marked_;
};

}  // namespace hanav::framework
