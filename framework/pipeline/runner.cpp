#include "framework/pipeline/runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "framework/plugin_host/guard.hpp"

namespace hanav::framework {

Status PipelineRunner::create(Pipeline& pipeline, RunnerSettings settings, std::unique_ptr<PipelineRunner>& out) {
  std::unique_ptr<PipelineRunner> r(new PipelineRunner(settings));
  const PipelineSpec& spec = pipeline.spec();
  const std::string band_id = pipeline.first_node(NodeKind::kBandPlanner);
  if (band_id.empty()) return Status::invalid(fmt::format("{}: the pipeline has no band_planner node to drive the robot", spec.file.string()));
  r->band_planner_ = pipeline.band_planner(band_id);
  const NodeSpec& band = *spec.node(band_id);
  std::string planner_id;
  if (auto it = band.inputs.find("path"); it != band.inputs.end()) planner_id = it->second;
  if (planner_id.empty()) planner_id = pipeline.first_node(NodeKind::kGlobalPlanner);
  if (planner_id.empty()) {
    return Status::invalid(fmt::format("{}: the pipeline has no global_planner node (the band planner needs a path)", spec.file.string()));
  }
  r->global_planner_ = pipeline.global_planner(planner_id);
  r->global_costmap_ = pipeline.costmap(spec.node(planner_id)->inputs.at("costmap"));
  if (auto it = band.inputs.find("costmap"); it != band.inputs.end()) r->local_costmap_ = pipeline.costmap(it->second);
  std::string predictors_id;
  if (auto it = band.inputs.find("predictions"); it != band.inputs.end()) predictors_id = it->second;
  if (predictors_id.empty()) predictors_id = pipeline.first_node(NodeKind::kPredictors);
  PredictorSet* predictors = predictors_id.empty() ? nullptr : pipeline.predictors(predictors_id);
  r->prediction_ = std::make_unique<PredictionStep>(predictors, band.params.string("predictor"));
  // Human paths are planned with the predictors node's `planner` on its `costmap` input, else with
  // the robot's global planner on the global costmap (CoHAN plans them with move_base's planner).
  r->predict_planner_ = r->global_planner_;
  r->predict_costmap_ = r->global_costmap_;
  if (const NodeSpec* node = predictors_id.empty() ? nullptr : spec.node(predictors_id)) {
    if (auto it = node->inputs.find("planner"); it != node->inputs.end()) {
      r->predict_planner_ = pipeline.global_planner(it->second);
      r->predict_costmap_ = pipeline.costmap(spec.node(it->second)->inputs.at("costmap"));
    }
    if (auto it = node->inputs.find("costmap"); it != node->inputs.end()) r->predict_costmap_ = pipeline.costmap(it->second);
  }
  std::string modes_id;
  if (auto it = band.inputs.find("modes"); it != band.inputs.end()) modes_id = it->second;
  if (modes_id.empty()) modes_id = pipeline.first_node(NodeKind::kModePolicy);
  r->modes_ = std::make_unique<ModeStep>(modes_id.empty() ? nullptr : pipeline.mode_policy(modes_id));
  for (const std::string& id : spec.order) {
    if (LayeredCostmap* c = pipeline.costmap(id)) {
      r->costmaps_.push_back(c);
      r->costmap_ids_.push_back(id);
    }
  }
  r->costmap_snapshots_.resize(r->costmaps_.size());
  for (std::size_t i = 0; i < r->costmaps_.size(); ++i) {
    r->costmap_snapshots_[i].name = r->costmap_ids_[i];
    r->costmap_snapshots_[i].costmap = &r->costmaps_[i]->costmap();
  }
  r->sinks_ = pipeline.sinks();
  r->sources_ = pipeline.sources();
  out = std::move(r);
  return Status::ok();
}

void PipelineRunner::set_goal(const Pose2D& goal) {
  goal_ = goal;
  need_plan_ = true;
}

namespace {
bool same_pose(const Pose2D& a, const Pose2D& b) {
  return distance(a, b) < 1e-6 && std::abs(normalize_angle(a.theta - b.theta)) < 1e-6;
}
}  // namespace

const Costmap* PipelineRunner::global_costmap() const {
  return global_costmap_ != nullptr ? &global_costmap_->costmap() : nullptr;
}

Status PipelineRunner::update_costmaps(const WorldSnapshot& world) {
  for (LayeredCostmap* c : costmaps_)
    if (Status s = c->update(world); !s) return s;
  return Status::ok();
}

Status PipelineRunner::plan_global(const WorldSnapshot& world) {
  PlanStatistics stats;
  Path path;
  const Status s = guarded("global_planner",
                           [&] { return global_planner_->plan(global_costmap_->costmap(), world.robot.pose, target_, path, &stats); });
  if (!s) return s;
  if (path.size() < 2) return Status::no_solution("the global planner returned fewer than two poses");
  global_path_ = std::move(path);
  global_length_ = stats.length_m;
  last_plan_time_ = world.time;
  need_plan_ = false;
  return Status::ok();
}

Status PipelineRunner::predict(const WorldSnapshot& world, std::span<const PredictorAssignment> assignments) {
  PredictionContext context;
  context.costmap = predict_costmap_ != nullptr ? &predict_costmap_->costmap() : nullptr;
  context.planner = predict_planner_;
  context.robot_plan = trajectory_.empty() ? nullptr : &trajectory_;
  // A human the predictor cannot serve gets an empty path (and so no band); the others go on. A
  // predictor's fault (it threw, or predicted NaN) fails the cycle.
  const Status s = prediction_->run(world, assignments, context);
  return s.code() == StatusCode::kInternal ? s : Status::ok();
}

const WorldSnapshot& PipelineRunner::poll_sources(const WorldSnapshot& world) {
  source_report_.clear();
  if (sources_.empty()) return world;
  polled_ = world;
  // A non-ok status is stale or refused data (dds_humans then leaves no humans rather than old ones;
  // dds_goal keeps the last valid goal). The cycle goes on with what the sources left; the statuses
  // go to the sinks (CycleOutput::sources) and to source_report().
  for (auto& [id, source] : sources_) {
    const Status s = guarded(id, [&, &source = source] { return source->poll(world.time, polled_); });
    if (!s) source_report_ += fmt::format("{}{}: {}", source_report_.empty() ? "" : "; ", id, s.message());
  }
  return polled_;
}

void PipelineRunner::set_health(std::uint32_t overruns, std::string driver_status, bool hold) {
  overruns_ = overruns;
  driver_status_ = std::move(driver_status);
  hold_ = hold;
}

CycleResult PipelineRunner::cycle(const WorldSnapshot& input) {
  const auto t0 = std::chrono::steady_clock::now();
  const WorldSnapshot& world = poll_sources(input);
  CycleResult result;
  const auto finish = [&](Status status) {
    result.status = std::move(status);
    if (!result.status) result.command = Twist2D{};
    result.cycle_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    result.sink_ms = publish(world, result);
    return result;
  };
  // Without the base's state (hanav live: stale odometry; no driver and no source refreshed the
  // robot, whose stamp is then NaN) any plan would start from an old pose: hold still, say why.
  if (hold_) return finish(Status(StatusCode::kFailedPrecondition, "holding still: " + driver_status_));
  if (!std::isfinite(world.robot.stamp)) {
    return finish(Status(StatusCode::kFailedPrecondition, "holding still: no robot state (no odometry this cycle)"));
  }
  // The layers see the humans as the previous decision assessed them; the policy this cycle's
  // costmap. Before any goal too: a viewer sees the costmaps of a robot waiting for one, as Nav2's.
  if (Status s = update_costmaps(modes_->marked(world)); !s) return finish(s);
  // A new navigation goal may come with any world (a source, the simulator's goal changes).
  if (world.goal && (!goal_ || !same_pose(*world.goal, *goal_))) set_goal(*world.goal);
  if (!goal_) return finish(Status::invalid("no goal set"));
  ModeInput mode_input;
  mode_input.world = &world;
  mode_input.costmap = local_costmap_ != nullptr ? &local_costmap_->costmap() : nullptr;
  mode_input.global_path = global_path_.empty() ? nullptr : &global_path_;
  mode_input.last_robot_plan = trajectory_.empty() ? nullptr : &trajectory_;
  mode_input.last_plan_ok = last_plan_ok_;
  (void)modes_->assess(mode_input);  // a failing policy leaves SingleBand; its reason says why
  const ModeDecision& decision = modes_->decision();
  result.mode = decision.mode;
  // The goal override (backoff) is planned to while it lasts; the navigation goal after.
  const Pose2D target = decision.goal_override.value_or(*goal_);
  if (!same_pose(target, target_)) {
    target_ = target;
    need_plan_ = true;
  }
  last_plan_ok_ = false;
  if (need_plan_ || world.time - last_plan_time_ >= settings_.replan_period) {
    if (Status s = plan_global(world); !s) {
      need_plan_ = true;
      trajectory_.clear();
      human_trajectories_.clear();
      result.no_global_path = s.code() == StatusCode::kNoSolution;
      return finish(Status(s.code(), "global planner: " + s.message()));
    }
  }
  optim::PlanRequest request;
  request.robot = world.robot;
  request.goal = target_;
  request.global_path = &global_path_;
  request.costmap = local_costmap_ != nullptr ? &local_costmap_->costmap() : nullptr;
  request.world = &world;
  if (modes_->active()) {
    request.banded_humans = &decision.banded_humans;
    request.mode = decision.mode;
  }
  if (Status s = predict(world, decision.predictors); !s) {
    trajectory_.clear();
    human_trajectories_.clear();
    return finish(std::move(s));
  }
  request.predictions = prediction_->predictions();
  optim::PlanResult plan = band_planner_->plan(request);
  result.solver_iterations = plan.solver_iterations;
  // Reaching a backoff pose, or the goal while the policy says so, is not arriving.
  result.goal_reached = plan.goal_reached && decision.goal_reached_reportable && !decision.goal_override;
  trajectory_ = std::move(plan.trajectory);
  human_trajectories_ = std::move(plan.human_trajectories);
  if (!plan.status) {
    need_plan_ = true;  // the band was dropped; a fresh global path helps when the way changed
    return finish(Status(plan.status.code(), "band planner: " + plan.status.message()));
  }
  result.command = plan.command;
  last_plan_ok_ = true;
  return finish(Status::ok());
}

double PipelineRunner::publish(const WorldSnapshot& world, const CycleResult& result) {
  CycleOutput out;
  out.time = world.time;
  out.robot = world.robot;
  out.command = result.command;
  out.status = result.status;
  out.mode = result.mode;
  out.global_path = global_path_.empty() ? nullptr : &global_path_;
  out.robot_trajectory = trajectory_.empty() ? nullptr : &trajectory_;
  out.humans = world.humans;
  out.human_trajectories = human_trajectories_;
  out.solve_time_ms = result.cycle_ms;
  out.goal_beliefs = prediction_->beliefs();
  if (modes_->active()) {
    out.banded_humans = modes_->decision().banded_humans;
    out.assessments = modes_->decision().humans;
    out.mode_reason = modes_->decision().reason;
  }
  out.solver_iterations = result.solver_iterations;
  out.overruns = overruns_;
  out.sources = source_report_;
  out.driver = driver_status_;
  for (std::size_t i = 0; i < costmaps_.size(); ++i) costmap_snapshots_[i].version = costmaps_[i]->version();
  out.costmaps = costmap_snapshots_;
  const auto t0 = std::chrono::steady_clock::now();
  sink_report_.clear();
  for (auto& [id, sink] : sinks_) {
    const Status s = guarded(id, [&, &sink = sink] { return sink->consume(out); });
    if (!s) sink_report_ += fmt::format("{}{}: {}", sink_report_.empty() ? "" : "; ", id, s.message());
  }
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void PipelineRunner::publish_stop(const WorldSnapshot& world, const std::string& reason) {
  CycleResult stop;
  stop.status = Status(StatusCode::kFailedPrecondition, reason);
  trajectory_.clear();
  human_trajectories_.clear();
  (void)publish(world, stop);
}

Status PipelineRunner::flush_sinks() {
  Status first = Status::ok();
  for (auto& [id, sink] : sinks_) {
    Status s = guarded(id, [&sink = sink] { return sink->flush(); });
    if (!s && first) first = Status(s.code(), fmt::format("sink '{}': {}", id, s.message()));
  }
  return first;
}

}  // namespace hanav::framework
