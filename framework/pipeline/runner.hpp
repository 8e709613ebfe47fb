// One control cycle of a built pipeline (ARCHITECTURE.md §6), independent of where time comes from:
// the simulator calls it at the pipeline's rate on simulated time, `hanav live` will call it on the
// wall clock.
//
// A cycle: let every source node fill its part of a copy of the world (humans, goal, odometry; the
// cycle goes on whatever a source reports, with what it left in the world); take a new
// navigation goal from the world when it brings one; update every costmap node
// (the layers see the humans as the mode policy last assessed them); run the mode policy (ModeStep:
// mode, banded humans, predictor per human, goal override) when the pipeline has one; plan a global
// path to the goal (or the policy's override) when it is new, when the last one is older than
// `replan_period`, or after the local planner failed; predict every tracked human (PredictionStep);
// run the band planner node on the local costmap with the predictions and the policy's bands; hand
// the output to every sink. Any failure gives a zero command and a status in the result; nothing
// throws.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "framework/pipeline/mode_step.hpp"
#include "framework/pipeline/pipeline.hpp"
#include "framework/pipeline/prediction_step.hpp"
#include "hanav/world.hpp"

namespace hanav::framework {

struct RunnerSettings {
  double replan_period = 2.0;  // s between global re-plans while the goal is unchanged
};

struct CycleResult {
  Twist2D command;                       // zero unless status is ok
  Status status;
  PlanningMode mode = PlanningMode::kSingleBand;
  bool goal_reached = false;
  bool no_global_path = false;           // the global planner found no path to the goal (kNoSolution)
  int solver_iterations = 0;
  double cycle_ms = 0.0;                 // wall time of the cycle before the sinks
  double sink_ms = 0.0;                  // wall time of the sinks' consume (publishing, logging)
};

class PipelineRunner {
 public:
  // Finds the nodes a cycle needs: the band planner, its costmap and path inputs, the global
  // planner's costmap, the sinks. A pipeline without a band planner or a global planner is refused.
  static Status create(Pipeline& pipeline, RunnerSettings settings, std::unique_ptr<PipelineRunner>& out);

  void set_goal(const Pose2D& goal);
  // What the clock and the base report, handed to the sinks with every later cycle (hanav live:
  // overruns so far and the driver's last non-ok status; the simulator leaves them 0 and empty).
  // With `hold` (the base's state is not known) the cycle plans nothing and hands the sinks a zero
  // command with a failed-precondition status naming `driver_status`.
  void set_health(std::uint32_t overruns, std::string driver_status, bool hold = false);
  CycleResult cycle(const WorldSnapshot& input);
  // Hands the sinks a last output with a zero command and `reason` as a failed-precondition status
  // (hanav live on shutdown: viewers and bases that listen to the sinks see the stop); no plans.
  void publish_stop(const WorldSnapshot& world, const std::string& reason);
  Status flush_sinks();

  [[nodiscard]] const Path& global_path() const { return global_path_; }
  [[nodiscard]] double global_path_length() const { return global_length_; }
  [[nodiscard]] const TimedPath& trajectory() const { return trajectory_; }
  // The optimised human bands of the last cycle (t from that cycle).
  [[nodiscard]] const std::vector<HumanPrediction>& human_trajectories() const { return human_trajectories_; }
  [[nodiscard]] const Costmap* global_costmap() const;
  // Every costmap node with its version after the last cycle (the sinks get the same list).
  [[nodiscard]] const std::vector<CostmapSnapshot>& costmaps() const { return costmap_snapshots_; }
  // The goal posteriors of goal-inferring predictors in the last cycle.
  [[nodiscard]] const std::vector<GoalBelief>& goal_beliefs() const { return prediction_->beliefs(); }
  // The mode policy's decision of the last cycle (SingleBand, nothing banded, without a policy).
  [[nodiscard]] const ModeDecision& mode_decision() const { return modes_->decision(); }
  [[nodiscard]] const optim::BandPlanner& band_planner() const { return *band_planner_; }
  // The sources' non-ok statuses of the last cycle, "id: message; ..." (empty: every source ok).
  [[nodiscard]] const std::string& source_report() const { return source_report_; }
  // The sinks' non-ok statuses (a sink that threw, named) of the last cycle; empty: every sink ok.
  [[nodiscard]] const std::string& sink_report() const { return sink_report_; }

 private:
  explicit PipelineRunner(RunnerSettings settings) : settings_(settings) {}
  // `world`, or a copy that every source has filled in.
  const WorldSnapshot& poll_sources(const WorldSnapshot& world);
  Status update_costmaps(const WorldSnapshot& world);
  Status plan_global(const WorldSnapshot& world);
  Status predict(const WorldSnapshot& world, std::span<const PredictorAssignment> assignments);
  // The cycle output to every sink; returns the sinks' wall time (ms).
  double publish(const WorldSnapshot& world, const CycleResult& result);

  RunnerSettings settings_;
  std::vector<LayeredCostmap*> costmaps_;  // every costmap node, topological order
  std::vector<std::string> costmap_ids_;   // their node ids
  std::vector<CostmapSnapshot> costmap_snapshots_;  // for the sinks (names point into costmap_ids_)
  std::vector<bool> costmap_ready_;
  LayeredCostmap* global_costmap_ = nullptr;
  LayeredCostmap* local_costmap_ = nullptr;
  GlobalPlanner* global_planner_ = nullptr;
  optim::BandPlanner* band_planner_ = nullptr;
  std::unique_ptr<PredictionStep> prediction_;
  std::unique_ptr<ModeStep> modes_;
  Pose2D target_;             // what the global path leads to: the goal or the policy's override
  bool last_plan_ok_ = true;
  GlobalPlanner* predict_planner_ = nullptr;     // plans human paths (predictors that plan)
  LayeredCostmap* predict_costmap_ = nullptr;
  std::vector<HumanPrediction> human_trajectories_;
  std::vector<std::pair<std::string, Sink*>> sinks_;
  std::vector<std::pair<std::string, Source*>> sources_;
  WorldSnapshot polled_;  // the world with the sources' data (reused)
  std::string source_report_;
  std::string sink_report_;
  std::uint32_t overruns_ = 0;
  std::string driver_status_;
  bool hold_ = false;
  std::optional<Pose2D> goal_;
  bool need_plan_ = true;
  double last_plan_time_ = -1e300;
  Path global_path_;
  double global_length_ = 0.0;
  TimedPath trajectory_;
};

}  // namespace hanav::framework
