#include "framework/sim/episode.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "framework/config/param_validation.hpp"
#include "framework/pipeline/pipeline.hpp"
#include "framework/pipeline/runner.hpp"
#include "framework/plugin_host/guard.hpp"
#include "framework/render/map_svg.hpp"
#include "framework/sim/contacts.hpp"
#include "framework/sim/humans.hpp"
#include "framework/sim/perception.hpp"
#include "hanav/numeric.hpp"

namespace hanav::framework::sim {

namespace {

// What the episode player shows besides the plans (docs/simulation.md): the global path when it
// changed, and each costmap node every kCostmapLogPeriod s when its version changed.
class PlanContextLog {
 public:
  void record(double t, const PipelineRunner& runner, EpisodeLog& log) {
    const Path& path = runner.global_path();
    if (log.global_paths.empty() || !same(path, last_path_)) {
      log.global_paths.push_back({t, static_cast<std::uint32_t>(log.global_path_points.size()),
                                  static_cast<std::uint32_t>(path.size())});
      log.global_path_points.insert(log.global_path_points.end(), path.begin(), path.end());
      last_path_ = path;
    }
    if (t + 1e-9 < next_costmap_t_) return;
    next_costmap_t_ = (std::floor(t / kCostmapLogPeriod + 1e-9) + 1.0) * kCostmapLogPeriod;
    const std::vector<CostmapSnapshot>& maps = runner.costmaps();
    versions_.resize(maps.size(), 0);
    logged_.resize(maps.size(), false);
    for (std::size_t i = 0; i < maps.size(); ++i) {
      if (maps[i].costmap == nullptr || (logged_[i] && versions_[i] == maps[i].version)) continue;
      logged_[i] = true;
      versions_[i] = maps[i].version;
      log.costmaps.push_back({t, std::string(maps[i].name), maps[i].costmap->geometry(), render::costmap_png(*maps[i].costmap)});
    }
  }

 private:
  static bool same(const Path& a, const Path& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Pose2D& p, const Pose2D& q) {
      return p.x == q.x && p.y == q.y && p.theta == q.theta;
    });
  }
  Path last_path_;
  double next_costmap_t_ = 0.0;
  std::vector<std::uint64_t> versions_;
  std::vector<bool> logged_;
};

}  // namespace

Status prepare_world(const scenario::Scenario& scenario, const std::filesystem::path& work_dir, PreparedWorld& out) {
  if (Status s = scenario::world_costmap(scenario.world, out.map); !s) return s;
  if (!scenario.world.map.empty()) {
    out.map_file = scenario.world.map;
    return Status::ok();
  }
  std::error_code ec;
  std::filesystem::create_directories(work_dir, ec);
  if (ec) return Status::invalid(fmt::format("{}: cannot create the folder: {}", work_dir.string(), ec.message()));
  out.map_file = work_dir / (scenario.name + "_map.yaml");
  return scenario::write_map_files(out.map, out.map_file);
}

void fit_pipeline(PipelineSpec& spec, const scenario::Scenario& scenario, const PreparedWorld& world) {
  spec.robot = scenario.robot.limits;
  for (NodeSpec& node : spec.nodes) {
    for (PluginUse& layer : node.layers)
      if (layer.plugin == "static_map") layer.params.set("map", world.map_file.string());
    if (node.kind == NodeKind::kBandPlanner) node.params.set("solve_budget_ms", 10000.0);
  }
}

namespace {

// The planner humans plan with (conflict_aware): A* with its defaults, on the simulator's map.
PluginPtr<GlobalPlanner> human_planner(const PluginRegistry& registry, PluginHostImpl& host) {
  PluginPtr<GlobalPlanner> planner;
  const RegisteredPlugin* astar = registry.find(PluginKind::kGlobalPlanner, "astar");
  Params params;
  if (astar == nullptr || !default_params(astar->descriptor.schema, params) || !registry.create<GlobalPlanner>("astar", planner)) {
    return {};
  }
  if (!guarded("astar", [&] { return planner->configure(params, host); })) return {};
  return planner;
}

bool at_goal(const Pose2D& p, const Pose2D& goal, double xy_tolerance, double yaw_tolerance) {
  return planar_norm(p.x - goal.x, p.y - goal.y) <= xy_tolerance && std::abs(normalize_angle(p.theta - goal.theta)) <= yaw_tolerance;
}

}  // namespace

Status run_episode(const EpisodeRequest& request, EpisodeLog& log) {
  const scenario::Scenario& sc = *request.scenario;
  const Costmap& map = request.world->map;
  const double dt = sc.run.sim_dt;
  log = EpisodeLog{};
  log.scenario = sc.name;
  log.pipeline = request.pipeline->name;
  log.seed = request.seed;
  log.sim_dt = dt;
  log.timeout = sc.run.timeout;
  log.robot_radius = sc.robot.limits.footprint_radius;
  log.start = sc.robot.start;
  log.goal = sc.robot.goal;
  log.robot_present = request.robot_present;

  // The pipeline, its runner and the base. Without the robot no cycle runs: the sinks and sources
  // are left out, so human_delay's companion run publishes nothing and truncates no log file (a
  // `run_log` sink was re-created, emptying the robot run's CSV; a DDS sink showed a second writer).
  const PipelineSpec* spec = request.pipeline;
  PipelineSpec cycle_free;
  if (!request.robot_present) {
    cycle_free = *request.pipeline;
    std::erase_if(cycle_free.nodes, [](const NodeSpec& n) { return n.kind == NodeKind::kSink || n.kind == NodeKind::kSource; });
    std::erase_if(cycle_free.order, [&](const std::string& id) { return cycle_free.node(id) == nullptr; });
    spec = &cycle_free;
  }
  std::unique_ptr<Pipeline> pipeline;
  if (Status s = Pipeline::build(*spec, *request.registry, pipeline); !s) return s;
  std::unique_ptr<PipelineRunner> runner;
  if (Status s = PipelineRunner::create(*pipeline, RunnerSettings{}, runner); !s) return s;
  const optim::BandPlannerSettings& planner_settings = runner->band_planner().settings();
  log.xy_goal_tolerance = planner_settings.xy_goal_tolerance;
  log.yaw_goal_tolerance = planner_settings.yaw_goal_tolerance;
  Driver* driver = nullptr;
  PluginPtr<Driver> own_driver;
  PluginHostImpl sim_host("simulator", sc.robot.limits);
  if (const std::string id = pipeline->first_node(NodeKind::kDriver); !id.empty()) {
    driver = pipeline->driver(id);
  } else {
    const RegisteredPlugin* base = request.registry->find(PluginKind::kDriver, "sim_base");
    Params params;
    if (base == nullptr) return Status::not_found("the simulator needs the driver plugin 'sim_base', which is not loaded");
    if (Status s = default_params(base->descriptor.schema, params); !s) return s;
    if (Status s = request.registry->create<Driver>("sim_base", own_driver); !s) return s;
    if (Status s = guarded("sim_base", [&] { return own_driver->configure(params, sim_host); }); !s) return s;
    driver = own_driver.get();
  }
  RobotState robot;
  robot.pose = sc.robot.start;
  if (Status s = guarded("driver", [&] { return driver->reset(robot); }); !s) return s;

  // The humans.
  std::vector<scenario::Human> agents;
  if (Status s = scenario::expand_humans(sc, request.seed, agents); !s) return s;
  Humans humans;
  if (Status s = humans.create(*request.registry, sc, std::move(agents), request.seed, sc.robot.limits); !s) return s;
  PluginHostImpl planner_host("simulator.human_planner", sc.robot.limits);
  PluginPtr<GlobalPlanner> planner = human_planner(*request.registry, planner_host);

  Perception perception(sc.run.perception, sdk::Random::derive(request.seed, 0xfeedULL));
  ContactTracker contacts(log.robot_radius);
  std::vector<HumanTrack> seen;
  WorldSnapshot world;
  humans.candidate_goals(world.candidate_goals);
  std::size_t next_goal_change = 0;
  Pose2D goal = sc.robot.goal;
  runner->set_goal(goal);
  const double cycle_period = 1.0 / request.pipeline->rate_hz;
  double next_cycle = 0.0;
  Twist2D command;
  PlanningMode mode = PlanningMode::kSingleBand;
  bool planned_once = false;
  PlanContextLog plan_context;
  std::int64_t steps = 0;
  if (!(dt > 0.0) || !ceil_to_count(sc.run.timeout / dt, scenario::kMaxSteps, steps)) {
    return Status::invalid(fmt::format("run.timeout / run.sim_dt ({} s / {} s) is more than the {} steps a run may have",
                                       sc.run.timeout, dt, scenario::kMaxSteps));
  }
  std::string fault;
  double no_path_since = -1.0;  // >= 0: the global planner has found no path since then
  std::string no_path_message;
  bool in_plugin_fault = false;
  bool in_sink_fault = false;
  log.end = EpisodeEnd::kTimeout;
  log.end_reason = fmt::format("timeout after {:.1f} s", sc.run.timeout);
  const RobotState far_away{{1e6, 1e6, 0.0}, {}, 0.0};
  double next_sample = 0.0;
  if (request.on_sample && !(request.sample_every_s > 0.0)) return Status::invalid("sample_every_s must be positive");

  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    while (next_goal_change < sc.robot.goal_changes.size() && sc.robot.goal_changes[next_goal_change].at <= t + 1e-9) {
      goal = sc.robot.goal_changes[next_goal_change++].goal;
      log.goal = goal;
      no_path_since = -1.0;  // a new goal may be reachable
      runner->set_goal(goal);
    }
    humans.update_presence(t);
    if (request.robot_present) {
      bool have_state = false;
      const Status read = guarded("driver", [&] {
        have_state = driver->read_state(robot);
        return Status::ok();
      });
      if (!have_state) {
        log.end = EpisodeEnd::kSimulatorFault;
        log.end_reason = read ? "the driver reported no state" : read.message();
        log.end_time = t;
        break;
      }
      if (perception.due(t)) perception.observe(t, robot.pose, map, humans.present(), seen);
      if (t + 1e-9 >= next_cycle) {
        next_cycle += cycle_period;
        world.time = t;
        world.robot = robot;
        world.goal = goal;
        world.humans = seen;
        humans.intents(world.intents);
        const CycleResult cycle = runner->cycle(world);
        command = cycle.command;
        mode = cycle.mode;
        if (!planned_once && !runner->global_path().empty()) {
          planned_once = true;
          log.reference_length = runner->global_path_length();
        }
        sim::CycleSample sample_cycle{t, cycle.cycle_ms, cycle.solver_iterations, cycle.status.code(), cycle.mode};
        for (const int id : runner->mode_decision().banded_humans)
          sample_cycle.banded += (sample_cycle.banded.empty() ? "" : " ") + std::to_string(id);
        sample_cycle.reason = runner->mode_decision().reason;
        sample_cycle.plan_begin = static_cast<std::uint32_t>(log.plan_knots.size());
        for (const TimedPose& p : runner->trajectory()) log.plan_knots.push_back({0, p.pose.x, p.pose.y, p.pose.theta, p.t});
        for (const HumanPrediction& h : runner->human_trajectories())
          for (const TimedPose& p : h.path) log.plan_knots.push_back({h.human_id, p.pose.x, p.pose.y, p.pose.theta, p.t});
        sample_cycle.plan_count = static_cast<std::uint32_t>(log.plan_knots.size()) - sample_cycle.plan_begin;
        for (const GoalBelief& b : runner->goal_beliefs()) log.beliefs.push_back({t, b.human_id, b.goal.x, b.goal.y, b.probability});
        log.cycles.push_back(sample_cycle);
        if (request.log_plan_context) plan_context.record(t, *runner, log);
        if (cycle.status.code() == StatusCode::kStalled || cycle.status.code() == StatusCode::kOscillating)
          log.planner_events.push_back({t, cycle.status.code(), cycle.status.message()});
        // An unreachable goal: the global planner finds no path. An event when it starts, and the
        // end reason says so if the run times out that way (issue #12: it only said "timeout").
        const bool no_path = cycle.no_global_path;
        // A plugin that threw in a hot call (kInternal: the guard's status names it) or a solver
        // that failed numerically, and a sink that failed: an event when it starts, so the run's
        // events say who and when.
        const bool plugin_fault =
            cycle.status.code() == StatusCode::kInternal || cycle.status.code() == StatusCode::kNumericalFailure;
        if (plugin_fault && !in_plugin_fault) log.planner_events.push_back({t, cycle.status.code(), cycle.status.message()});
        in_plugin_fault = plugin_fault;
        const bool sink_fault = !runner->sink_report().empty();
        if (sink_fault && !in_sink_fault) {
          log.planner_events.push_back({t, StatusCode::kInternal, "sink " + runner->sink_report()});
        }
        in_sink_fault = sink_fault;
        if (no_path && no_path_since < 0.0) {
          no_path_since = t;
          no_path_message = cycle.status.message();
          log.planner_events.push_back({t, cycle.status.code(), cycle.status.message()});
        } else if (!no_path) {  // any other outcome: no claim that the goal is unreachable
          no_path_since = -1.0;
        }
        guarded("driver", [&] { return driver->send(command, t); });
      }
    }
    StepSample sample;
    sample.t = t;
    sample.robot = request.robot_present ? robot.pose : far_away.pose;
    sample.robot_velocity = robot.velocity;
    sample.command = command;
    sample.mode = mode;
    sample.human_begin = static_cast<std::uint32_t>(log.humans.size());
    for (const HumanTrack& h : humans.present())
      log.humans.push_back({h.id, h.pose.x, h.pose.y, h.velocity.vx, h.velocity.vy, h.pose.theta, h.radius});
    sample.human_count = static_cast<std::uint32_t>(log.humans.size()) - sample.human_begin;
    log.steps.push_back(sample);
    if (request.on_sample && t + 1e-9 >= next_sample) {
      request.on_sample(t, log);
      next_sample += request.sample_every_s;
    }

    if (request.robot_present && at_goal(robot.pose, goal, log.xy_goal_tolerance, log.yaw_goal_tolerance) &&
        next_goal_change >= sc.robot.goal_changes.size()) {
      log.end = EpisodeEnd::kGoalReached;
      log.end_reason = fmt::format("goal reached at {:.2f} s", t);
      log.end_time = t;
      break;
    }
    if (!request.robot_present && humans.all_goals_done() && next_goal_change >= sc.robot.goal_changes.size()) {
      log.end = EpisodeEnd::kGoalReached;
      log.end_reason = fmt::format("every human reached its goal at {:.2f} s", t);
      log.end_time = t;
      break;
    }
    if (k >= steps) {
      log.end_time = t;
      if (no_path_since >= 0.0) {
        log.end_reason = fmt::format("timeout after {:.1f} s: no path to the goal since {:.2f} s ({})", sc.run.timeout,
                                     no_path_since, no_path_message);
      }
      break;
    }
    // Advance the world by one step.
    const Pose2D before = robot.pose;
    if (request.robot_present) {
      const Status stepped = guarded("driver", [&] {
        driver->step(dt);
        (void)driver->read_state(robot);
        return Status::ok();
      });
      if (!stepped) {  // a simulated base that throws ends the run, saying so
        log.end = EpisodeEnd::kSimulatorFault;
        log.end_reason = stepped.message();
        log.end_time = t;
        break;
      }
    }
    if (!humans.step(t, dt, map, planner ? planner.get() : nullptr, request.robot_present ? robot : far_away,
                     request.robot_present ? log.robot_radius : 0.0,
                     request.robot_present ? std::span<const HumanPrediction>(runner->human_trajectories())
                                           : std::span<const HumanPrediction>(),
                     fault)) {
      log.end = EpisodeEnd::kSimulatorFault;
      log.end_reason = fault;
      log.end_time = t;
      break;
    }
    humans.update_presence(t + dt);
    if (request.robot_present) {
      contacts.step(t + dt, map, {before.x, before.y}, {robot.pose.x, robot.pose.y}, humans.previous(), humans.present(),
                    log.contacts);
    }
  }
  if (log.reference_length <= 0.0) log.reference_length = planar_norm(sc.robot.goal.x - sc.robot.start.x, sc.robot.goal.y - sc.robot.start.y);
  humans.outcomes(log.human_outcomes);
  driver->stop();
  runner->flush_sinks();
  return Status::ok();
}

}  // namespace hanav::framework::sim
