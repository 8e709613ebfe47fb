// kind `human_model` (simulation): how a simulated human moves.
//
// What it is for: the simulator creates one instance per human (`scripted`, `social_force`,
// `conflict_aware`, `ideal`, `static`, `replay`) and steps it every `sim_dt`.
// Lifecycle: configure(model params) -> reset(agent, seed) -> step* .
// `step` is hot: no allocation, no throw, no logging; randomness only from the seeded generator the
// model owns (same seed, same motion).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "hanav/costmap.hpp"
#include "hanav/global_planner.hpp"
#include "hanav/plugin.hpp"

namespace hanav {

struct HumanPause {
  double at = 0.0;        // s of simulated time
  double duration = 0.0;  // s
};

// One human as a scenario file describes it (spec/scenario.md `humans:`).
struct HumanAgent {
  int id = 0;
  Pose2D start;
  std::optional<Pose2D> goal;
  std::vector<Point2D> waypoints;
  double speed = 1.2;       // desired speed, m/s
  double radius = 0.3;      // m
  double start_time = 0.0;  // s
  std::vector<HumanPause> pauses;
};

struct HumanWorldView {
  double time = 0.0;
  const Costmap* map = nullptr;                     // static map of the simulator
  std::span<const HumanTrack> humans;               // all humans (including this one)
  RobotState robot;
  double robot_radius = 0.3;
  GlobalPlanner* planner = nullptr;                 // may be null
  std::span<const HumanPrediction> planner_predictions;  // what the robot's planner expects
};

class HumanModel : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kHumanModel;
  [[nodiscard]] PluginKind kind() const final { return kKind; }

  // Cold: take the agent's description; seed the model's own random generator.
  virtual Status reset(const HumanAgent& agent, std::uint64_t seed) = 0;
  // Hot: advance `self` by `dt` seconds. Returns false on an internal numeric failure.
  virtual bool step(const HumanWorldView& world, double dt, HumanTrack& self) = 0;
  // True when the human has reached its final goal and will not move again.
  [[nodiscard]] virtual bool finished() const = 0;
};

}  // namespace hanav
