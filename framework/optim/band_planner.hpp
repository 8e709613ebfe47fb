// The band planner (the `band_planner` pipeline node): TEB's planning cycle on the band problem.
//
// One call of `plan`: check the input; cut the global path at the look-ahead distance; warm-start
// or initialise the band from it; `outer_iterations` times: auto-resize, let every term prepare,
// bind, solve `inner_iterations` with the solver plugin, write back (the weight of terms marked
// `adaptive_weight` grows by `weight_adapt_factor` per outer iteration, as TEB's obstacle weight);
// check the first poses on the costmap; command from the first poses, saturated to the limits.
// Any failure (bad input, NaN, solver failure, infeasible band) gives a zero command, a status, and
// drops the band so that the next cycle starts clean (mission_spec.md §1.3-§1.6). So does the
// liveness guard (liveness.hpp) when the plan stalls or oscillates: status kStalled / kOscillating,
// the band re-initialised from the global path next cycle, the runner re-plans the global path.
#pragma once

#include <array>
#include <chrono>
#include <span>
#include <string>
#include <vector>

#include "framework/optim/band.hpp"
#include "framework/optim/band_problem.hpp"
#include "framework/optim/human_bands.hpp"
#include "framework/optim/liveness.hpp"
#include "framework/plugin_host/plugin_ptr.hpp"
#include "hanav/costmap.hpp"
#include "hanav/params.hpp"
#include "hanav/solver.hpp"
#include "hanav/term.hpp"
#include "hanav/world.hpp"

namespace hanav::framework::optim {

struct BandPlannerSettings {
  double dt_ref = 0.3;
  double dt_hysteresis = 0.1;
  int min_samples = 3;
  int max_samples = 500;
  double init_skip_distance = 0.4;
  bool allow_init_with_backwards_motion = false;  // TEB default
  int inner_iterations = 5;
  int outer_iterations = 4;
  double penalty_epsilon = 0.1;
  double weight_adapt_factor = 2.0;
  bool warm_start = true;
  double force_reinit_new_goal_dist = 1.0;
  double force_reinit_new_goal_angular = 0.78;
  double max_global_plan_lookahead_dist = 3.0;
  double xy_goal_tolerance = 0.2;
  double yaw_goal_tolerance = 0.1;  // CoHAN cfg (mission_spec.md §1.8), metrics.md success
  int feasibility_check_poses = 5;
  int control_look_ahead_poses = 1;
  double solve_budget_ms = 50.0;
  double global_plan_viapoint_sep = -0.1;
  LivenessSettings liveness;
  HumanBandSettings humans;
  static BandPlannerSettings from(const Params& band_planner_params);
};

struct PlannerTerm {
  std::string name;          // instance name for messages
  PluginPtr<Term> term;
  double weight = 1.0;
  bool constraint = false;
  bool adaptive_weight = false;
  std::array<bool, 4> modes{true, true, true, true};  // used in these PlanningModes only
};

struct PlanRequest {
  RobotState robot;
  Pose2D goal;                                   // the navigation goal (end of the global path)
  const Path* global_path = nullptr;             // from the robot towards the goal
  const Costmap* costmap = nullptr;              // local costmap; may be null (no obstacles, no check)
  const WorldSnapshot* world = nullptr;          // humans for dynamic-obstacle terms; may be null
  std::span<const Pose2D> via_points;            // empty: every global_plan_viapoint_sep along the path
  std::span<const HumanPrediction> predictions;    // by human id; human bands start from them
  const std::vector<int>* banded_humans = nullptr;  // the mode policy's choice; null: the node's own rule
  PlanningMode mode = PlanningMode::kSingleBand;
  Twist2D goal_velocity;
};

struct PlanResult {
  Status status;
  Twist2D command;                 // zero unless status is ok
  bool goal_reached = false;
  Band band;                       // the optimised robot band (empty on failure)
  TimedPath trajectory;
  std::vector<HumanPrediction> human_trajectories;  // the optimised human bands (t from now)
  SolveResult last_solve;
  int solver_iterations = 0;       // over all outer iterations
  double final_cost = 0.0;
  double plan_time_ms = 0.0;
};

class BandPlanner {
 public:
  // Cold. Refuses a solver that cannot honour what the terms ask for (e.g. constraints), with the
  // reason, and terms with an unsupported signature.
  Status configure(const BandPlannerSettings& settings, const RobotLimits& robot, std::vector<PlannerTerm> terms,
                   PluginPtr<Solver> solver, std::string solver_name);
  PlanResult plan(const PlanRequest& request);
  void reset() {
    band_.clear();
    liveness_.reset();
    human_bands_.reset();
  }
  // For solver comparisons: a fresh band from the request's path, resized once, bound once, and
  // solved once with `options` (no outer iterations, no feasibility check, no command); a solver
  // fault or failure is a failed result, as in plan().
  PlanResult solve_fixed(const PlanRequest& request, const SolveOptions& options);
  [[nodiscard]] const BandPlannerSettings& settings() const { return settings_; }

 private:
  PlanResult fail(PlanResult result, Status status);
  // One solve of the bound problem behind the guard: a throw, a term's fault or a status that
  // says failure (infeasible: kNoSolution; numerical or invalid: kNumericalFailure) becomes a
  // Status naming the solver; a success with a non-finite cost is a numerical failure.
  Status run_solver(const SolveOptions& options, SolveResult& solved);
  Status build_problem(const PlanRequest& request, double multiplier);  // prepare terms, bind
  void update_human_bands(const PlanRequest& request);                  // after the robot band is set
  // Cuts the global path at the look-ahead distance into `out`; returns the length of the global
  // path from the robot's nearest point to its end.
  double local_path(const PlanRequest& request, Path& out) const;
  bool human_in_the_way(const PlanRequest& request) const;  // a reason to wait (liveness guard)
  bool warm_start(const Pose2D& start, const Pose2D& goal);
  [[nodiscard]] BandInitOptions init_options() const {
    return {settings_.dt_ref, settings_.init_skip_distance, settings_.min_samples,
            settings_.allow_init_with_backwards_motion};
  }
  Twist2D command_from_band() const;
  Status check_feasible(const Costmap& costmap) const;

  BandPlannerSettings settings_;
  RobotLimits robot_;
  std::vector<PlannerTerm> terms_;
  PluginPtr<Solver> solver_;
  std::string solver_name_;
  Band band_;
  LivenessMonitor liveness_;
  HumanBands human_bands_;
  std::vector<Pose2D> via_points_;  // taken from the local path when the request has none
  BandProblem problem_;
  std::vector<BoundTerm> bound_;
  Path local_;
};

}  // namespace hanav::framework::optim
