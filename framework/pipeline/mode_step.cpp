#include "framework/pipeline/mode_step.hpp"

#include <algorithm>

#include "framework/plugin_host/guard.hpp"

namespace hanav::framework {

ModeStep::ModeStep(ModePolicy* policy) : policy_(policy) {}

const WorldSnapshot& ModeStep::marked(const WorldSnapshot& world) {
  if (policy_ == nullptr) return world;
  marked_.time = world.time;
  marked_.robot = world.robot;
  marked_.goal = world.goal;
  marked_.humans.assign(world.humans.begin(), world.humans.end());
  marked_.intents.assign(world.intents.begin(), world.intents.end());
  marked_.candidate_goals.assign(world.candidate_goals.begin(), world.candidate_goals.end());
  for (HumanTrack& h : marked_.humans) {
    const auto a = std::find_if(decision_.humans.begin(), decision_.humans.end(),
                                [&](const HumanAssessment& x) { return x.human_id == h.id; });
    h.state = a != decision_.humans.end() ? a->state : HumanState::kUnknown;
  }
  return marked_;
}

Status ModeStep::assess(const ModeInput& input) {
  if (policy_ == nullptr) return Status::ok();
  const Status s = guarded("mode_policy", [&] { return policy_->assess(input, decision_); });
  if (!s) {
    decision_.mode = PlanningMode::kSingleBand;
    decision_.banded_humans.clear();
    decision_.predictors.clear();
    decision_.goal_override.reset();
    decision_.goal_reached_reportable = true;
    decision_.reason = "mode policy failed: " + s.message();
  }
  return s;
}

}  // namespace hanav::framework
