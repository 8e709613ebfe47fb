// What one control cycle sees and produces.
//
// What it is for: `WorldSnapshot` is assembled by the host from the driver and sources at the start
// of a cycle; `ModeDecision` is a mode policy's answer; `CycleOutput` is what sinks receive at the
// end. All pointers and spans are views owned by the host and valid only during the call that
// receives them.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hanav/costmap.hpp"
#include "hanav/status.hpp"
#include "hanav/types.hpp"

namespace hanav {

struct WorldSnapshot {
  double time = 0.0;                 // s, from the host clock (simulated or wall)
  RobotState robot;
  std::optional<Pose2D> goal;        // the navigation goal, when one is set
  std::vector<HumanTrack> humans;    // as reported by the tracker / simulated perception
  // ABI 1.2 (appended; empty means "not known"):
  std::vector<HumanIntent> intents;      // announced paths / goals (simulation: from the scenario)
  std::vector<Point2D> candidate_goals;  // places people go in this world (simulation: the scenario's goals)
};

// CoHAN's planning modes (mission_spec.md §3; paper §IV).
enum class PlanningMode : int { kSingleBand = 0, kDualBand, kVelObs, kBackoff };

constexpr const char* to_string(PlanningMode mode) {
  switch (mode) {
    case PlanningMode::kSingleBand: return "SingleBand";
    case PlanningMode::kDualBand: return "DualBand";
    case PlanningMode::kVelObs: return "VelObs";
    case PlanningMode::kBackoff: return "Backoff";
  }
  return "unknown";
}

// The mode named `name` ("SingleBand", ...), false for any other text (ABI 1.2).
constexpr bool planning_mode_from_string(std::string_view name, PlanningMode& mode) {
  for (const PlanningMode m : {PlanningMode::kSingleBand, PlanningMode::kDualBand, PlanningMode::kVelObs,
                               PlanningMode::kBackoff}) {
    if (name == to_string(m)) {
      mode = m;
      return true;
    }
  }
  return false;
}

struct PredictorAssignment {
  int human_id = 0;
  std::string predictor;  // instance id under the pipeline's `predictors` node
};

// ABI 1.2. The mode policy's assessment of one tracked human (CoHAN's situation assessment,
// mission_spec.md §3.2).
struct HumanAssessment {
  int human_id = 0;
  HumanState state = HumanState::kUnknown;  // kStatic / kMoving / kStopped / kBlocked
  bool candidate = false;                   // within the planning radius and in front of the robot
  bool visible = false;                     // not hidden by lethal cells of the local costmap
};

struct ModeDecision {
  PlanningMode mode = PlanningMode::kSingleBand;
  std::vector<int> banded_humans;                 // humans planned jointly with the robot
  std::vector<PredictorAssignment> predictors;    // which predictor serves which human
  std::optional<Pose2D> goal_override;            // e.g. the backoff pose
  std::string reason;                             // one line for logs and plots
  // ABI 1.2 (appended):
  std::vector<HumanAssessment> humans;            // every tracked human; the costmap layers draw the
                                                  // kStatic ones from the next cycle on (as CoHAN)
  bool goal_reached_reportable = true;            // false while backing off: reaching the override
                                                  // or lingering near the goal is not arriving
};

// A costmap node's grid as the cycle left it (ABI 1.3).
struct CostmapSnapshot {
  std::string_view name;            // the costmap node's id (e.g. "global_costmap")
  const Costmap* costmap = nullptr;
  std::uint64_t version = 0;        // grows by one whenever its cells or geometry changed in an update
};

struct CycleOutput {
  double time = 0.0;
  RobotState robot;
  Twist2D command;                                // what was sent to the driver
  Status status;                                  // the cycle's outcome (zero command unless ok)
  PlanningMode mode = PlanningMode::kSingleBand;
  const Path* global_path = nullptr;              // may be null
  const TimedPath* robot_trajectory = nullptr;    // the local plan; may be null
  std::span<const HumanPrediction> human_trajectories;
  std::span<const HumanTrack> humans;
  double solve_time_ms = 0.0;
  // ABI 1.2 (appended):
  std::span<const GoalBelief> goal_beliefs;       // posteriors of goal-inferring predictors this cycle
  std::span<const int> banded_humans;             // humans planned jointly with the robot this cycle
  std::span<const HumanAssessment> assessments;   // the mode policy's view of each human (empty without one)
  std::string_view mode_reason;                   // the mode policy's one line (empty without one)
  // ABI 1.3 (appended):
  int solver_iterations = 0;                      // the band planner's solver iterations this cycle
  std::uint32_t overruns = 0;                     // cycles that missed their deadline so far (hanav live; 0 in simulation)
  std::string_view sources;                       // the sources' non-ok statuses this cycle, "id: message; ..." (empty: all ok)
  std::string_view driver;                        // the driver's last non-ok status (hanav live; empty: healthy)
  std::span<const CostmapSnapshot> costmaps;      // every costmap node, in pipeline order
};

}  // namespace hanav
