// What one simulated episode leaves behind: the run log every metric is computed from
// (docs/spec/metrics.md), written by the simulator, read by framework/eval.
//
// Sampled every simulation step (`sim_dt`). Human samples are stored flat (one vector for the
// whole run, each step pointing at its slice) so that a 10-minute crowd run stays small.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "hanav/costmap.hpp"
#include "hanav/status.hpp"
#include "hanav/types.hpp"
#include "hanav/world.hpp"

namespace hanav::framework::sim {

struct HumanSample {
  int id = 0;
  double x = 0.0;
  double y = 0.0;
  double vx = 0.0;  // map frame, m/s
  double vy = 0.0;
  double theta = 0.0;
  double radius = 0.3;
};

struct StepSample {
  double t = 0.0;                 // s of simulated time
  Pose2D robot;                   // map frame
  Twist2D robot_velocity;         // body frame, as the base moves
  Twist2D command;                // last command sent to the base
  PlanningMode mode = PlanningMode::kSingleBand;
  std::uint32_t human_begin = 0;  // humans[human_begin, human_begin + human_count) are present at t
  std::uint32_t human_count = 0;
};

// One knot of a plan of one cycle: the robot's band (band 0) or the band of human `band` (its id).
struct PlanKnot {
  int band = 0;
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  double t = 0.0;  // s after the cycle's time
};

// One entry of a goal-inferring predictor's posterior at a cycle: P(goal | motion) of one human.
struct BeliefSample {
  double t = 0.0;
  int human = 0;
  double goal_x = 0.0;
  double goal_y = 0.0;
  double probability = 0.0;
};

// One planning cycle (the planner runs at the pipeline's rate_hz, not every step).
struct CycleSample {
  double t = 0.0;
  double cycle_ms = 0.0;          // wall time of the whole cycle
  int solver_iterations = 0;
  StatusCode status = StatusCode::kOk;
  PlanningMode mode = PlanningMode::kSingleBand;
  std::string banded{};           // the humans planned jointly this cycle, ids separated by spaces
  std::string reason{};           // the mode policy's one line (empty without a policy)
  std::uint32_t plan_begin = 0;   // plan_knots[plan_begin, plan_begin + plan_count): the cycle's plans
  std::uint32_t plan_count = 0;
};

// The global path, logged at the first cycle and whenever the global planner's path changed:
// global_path_points[begin, begin + count) are its poses (map frame).
struct GlobalPathSample {
  double t = 0.0;
  std::uint32_t begin = 0;
  std::uint32_t count = 0;
};

// A costmap node's grid, logged every kCostmapLogPeriod s of simulated time when it changed since
// its last sample (a static global costmap: once), as a PNG picture (render::costmap_png colours:
// free white, lethal black, inflated and human costs shaded blue, unknown grey; row 0 the largest y).
inline constexpr double kCostmapLogPeriod = 1.0;
struct CostmapSample {
  double t = 0.0;
  std::string name;           // the costmap node's id
  GridGeometry geometry;
  std::vector<std::uint8_t> png;
};

// A contact event starts (metrics.md `collisions`): the robot footprint began to overlap a human
// disc (`object` = the human's id) or an occupied map cell (`object` = 0), checked on the segment
// swept between two steps.
struct ContactEvent {
  double t = 0.0;
  int object = 0;
};

// The planner's liveness guard fired (status stalled or oscillating; framework/optim/liveness.hpp):
// the band was re-initialised and the global path re-planned.
struct PlannerEvent {
  double t = 0.0;
  StatusCode code = StatusCode::kStalled;
  std::string message;  // one line
};

struct HumanOutcome {
  int id = 0;
  bool has_goal = false;
  double start_time = 0.0;
  double reached_time = std::numeric_limits<double>::quiet_NaN();  // NaN: never reached its goal
};

enum class EpisodeEnd : std::uint8_t { kGoalReached, kTimeout, kPlannerFault, kSimulatorFault };
constexpr const char* to_string(EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::kGoalReached: return "goal_reached";
    case EpisodeEnd::kTimeout: return "timeout";
    case EpisodeEnd::kPlannerFault: return "planner_fault";
    case EpisodeEnd::kSimulatorFault: return "simulator_fault";
  }
  return "unknown";
}

struct EpisodeLog {
  std::string scenario;
  std::string pipeline;
  std::uint64_t seed = 0;
  double sim_dt = 0.05;
  double timeout = 0.0;
  double robot_radius = 0.3;        // circumscribed, m
  Pose2D start;
  Pose2D goal;                      // the final goal (after every goal change)
  double xy_goal_tolerance = 0.2;
  double yaw_goal_tolerance = 0.1;
  double reference_length = 0.0;    // global-plan length at the start (straight line if none), m
  bool robot_present = true;        // false for the "without the robot" run of human_delay
  EpisodeEnd end = EpisodeEnd::kTimeout;
  double end_time = 0.0;
  std::string end_reason;           // one line
  std::vector<StepSample> steps;
  std::vector<HumanSample> humans;
  std::vector<CycleSample> cycles;
  std::vector<PlanKnot> plan_knots;  // every cycle's robot band and human bands, flat
  std::vector<BeliefSample> beliefs; // every cycle's goal posteriors (goal_bayes), flat
  std::vector<GlobalPathSample> global_paths;  // when the global path changed
  std::vector<Pose2D> global_path_points;
  std::vector<CostmapSample> costmaps;         // every kCostmapLogPeriod s, when changed
  std::vector<ContactEvent> contacts;
  std::vector<PlannerEvent> planner_events;
  std::vector<HumanOutcome> human_outcomes;
};

}  // namespace hanav::framework::sim
