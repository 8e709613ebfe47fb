#include "fixed_mode_policy.hpp"

#include <algorithm>
#include <cmath>

namespace hanav::plugins {

using mode_policies::Placement;

ParamSchema FixedModePolicy::schema() {
  return {
      ParamSpec::string("mode", "DualBand")
          .one_of({"SingleBand", "DualBand", "VelObs"})
          .doc("the planning mode of every cycle (Backoff is a recovery of cohan_modes, not a fixed mode)"),
      ParamSpec::integer("max_bands", 2).range(0, 64).doc("bands for this many nearest candidates (SingleBand: none)"),
      ParamSpec::real("planning_radius", 10.0)
          .unit("m")
          .range(0.0, 1000.0)
          .doc("candidates are closer than this and in front of the robot (CoHAN planning_radius)"),
      ParamSpec::string("predictor", "velocity").doc("predictor instance id serving every banded human"),
      ParamSpec::real("still_speed", 0.1)
          .unit("m/s")
          .range(0.0, 10.0)
          .doc("a human faster than this is reported MOVING, otherwise STATIC"),
  };
}

Status FixedModePolicy::configure(const Params& params, PluginHost& host) {
  std::string problems;
  const auto problem = [&](const std::string& p) { problems += (problems.empty() ? "" : "; ") + p; };
  const std::string& mode = params.string("mode");
  if (mode == "SingleBand") {
    mode_ = PlanningMode::kSingleBand;
  } else if (mode == "DualBand") {
    mode_ = PlanningMode::kDualBand;
  } else if (mode == "VelObs") {
    mode_ = PlanningMode::kVelObs;
  } else if (mode == "Backoff") {
    problem(
        "mode: Backoff is not a fixed mode (it is cohan_modes' recovery towards a pose beside or behind the robot "
        "while a human blocks it); use SingleBand, DualBand or VelObs");
  } else {
    problem("mode: '" + mode + "' is not SingleBand, DualBand or VelObs");
  }
  max_bands_ = static_cast<int>(params.integer("max_bands"));
  planning_radius_ = params.real("planning_radius");
  predictor_ = params.string("predictor");
  still_speed_ = params.real("still_speed");
  footprint_radius_ = host.robot().footprint_radius;
  if (!std::isfinite(planning_radius_)) problem("planning_radius is not finite");
  if (!std::isfinite(still_speed_)) problem("still_speed is not finite");
  if (!std::isfinite(footprint_radius_) || footprint_radius_ < 0.0)
    problem("the robot's footprint_radius must be finite and >= 0");
  if (predictor_.empty() && mode_ != PlanningMode::kSingleBand)
    problem("predictor is empty: name a predictor instance");
  if (!problems.empty()) return Status::invalid(problems);
  placements_.reserve(mode_policies::kReservedHumans);
  candidates_.reserve(mode_policies::kReservedHumans);
  return Status::ok();
}

Status FixedModePolicy::assess(const ModeInput& input, ModeDecision& decision) {
  const WorldSnapshot* world = input.world;
  mode_policies::begin_decision(decision, world != nullptr ? world->humans.size() : 0);
  decision.mode = mode_;
  text_.clear();
  text_.append("fixed %s", to_string(mode_));
  if (world == nullptr || !mode_policies::finite(world->robot.pose)) {
    mode_policies::end_bands(decision);
    if (world != nullptr)
      for (const HumanTrack& h : world->humans) decision.humans.push_back({h.id, HumanState::kUnknown, false, false});
    text_.append(": %s, no bands", world == nullptr ? "no world" : "robot pose not finite");
    text_.write_to(decision.reason);
    return Status::invalid(world == nullptr ? "fixed_mode: no world" : "fixed_mode: the robot pose is not finite");
  }
  mode_policies::collect_candidates(*world, planning_radius_, footprint_radius_, placements_, candidates_);
  if (mode_ != PlanningMode::kSingleBand) {
    const std::size_t bands = std::min(candidates_.size(), static_cast<std::size_t>(max_bands_));
    for (std::size_t k = 0; k < bands; ++k)
      mode_policies::add_band(decision, world->humans[candidates_[k].index].id, predictor_);
  }
  mode_policies::end_bands(decision);
  for (std::size_t i = 0; i < world->humans.size(); ++i) {
    const HumanTrack& h = world->humans[i];
    const bool candidate = placements_[i] == Placement::kCandidate;
    HumanState state = HumanState::kUnknown;
    if (placements_[i] != Placement::kInvalid)
      state = planar_norm(h.velocity.vx, h.velocity.vy) > still_speed_ ? HumanState::kMoving : HumanState::kStatic;
    decision.humans.push_back({h.id, state, candidate, candidate});
  }
  text_.write_to(decision.reason);
  return Status::ok();
}

}  // namespace hanav::plugins
