// Google Benchmark of the predictor plugins on the LAAS ADREAM map (issue #9's targets: <= 0.05 ms
// per human per cycle for constant_velocity, <= 2 ms for behind_robot and goal_bayes). Five humans
// walk at 1.2 m/s along A* paths between CoHAN's ADREAM goals; one iteration is one 10 Hz cycle:
// the humans advance 0.12 m and every human is predicted in one call (5 s at 0.1 s, the global
// costmap and planner of hateb_local.yaml). `*_cold` gives every human a new id each cycle, so
// nothing is cached and every path is planned.
//   build/tests/benchmarks/hanav_predictor_benchmarks
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "framework/config/param_validation.hpp"
#include "framework/config/pipeline.hpp"
#include "framework/pipeline/pipeline.hpp"
#include "framework/pipeline/plugin_host_impl.hpp"

namespace hf = hanav::framework;

namespace {

// CoHAN's goals of laas_adream (mission_spec.md §4, predict_goal.py).
const std::vector<double> kGoalsX = {1.5, 7.0, 9.0, 10.5, 1.5, 10.3, 8.5};
const std::vector<double> kGoalsY = {2.0, 8.0, 12.5, 15.0, 15.0, 1.5, -4.5};
constexpr int kHumans = 5;

struct Fixture {
  Fixture() {
    hf::PluginSearchPath path;
    path.entries = {HANAV_PLUGIN_DIR};
    registry.load_search_path(path);
    hf::Diagnostics diagnostics;
    spec = hf::load_pipeline(std::string(HANAV_SOURCE_DIR) + "/configs/pipelines/hateb_local.yaml", {}, registry, diagnostics);
    if (!spec || !hf::Pipeline::build(*spec, registry, pipeline)) return;
    costmap = pipeline->costmap("global_costmap");
    planner = pipeline->global_planner("global_planner");
    hanav::WorldSnapshot world;
    if (!costmap->initialise(world) || !costmap->update(world)) return;
    for (int h = 0; h < kHumans; ++h) {
      const hanav::Pose2D a{kGoalsX[h], kGoalsY[h], 0.0}, b{kGoalsX[h + 1], kGoalsY[h + 1], 0.0};
      hanav::Path p;
      if (planner->plan(costmap->costmap(), a, b, p, nullptr)) routes.push_back(std::move(p));
    }
    ready = routes.size() == kHumans;
  }
  hf::PluginRegistry registry;
  std::optional<hf::PipelineSpec> spec;
  std::unique_ptr<hf::Pipeline> pipeline;
  hf::LayeredCostmap* costmap = nullptr;
  hanav::GlobalPlanner* planner = nullptr;
  std::vector<hanav::Path> routes;
  bool ready = false;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// The pose `s` metres along `route` (looping), heading along it.
hanav::Pose2D along(const hanav::Path& route, double s) {
  double length = 0.0;
  for (std::size_t i = 1; i < route.size(); ++i) length += hanav::distance(route[i - 1], route[i]);
  s = std::fmod(s, length);
  for (std::size_t i = 1; i < route.size(); ++i) {
    const double d = hanav::distance(route[i - 1], route[i]);
    if (s <= d && d > 0.0) {
      const double f = s / d;
      return {route[i - 1].x + f * (route[i].x - route[i - 1].x), route[i - 1].y + f * (route[i].y - route[i - 1].y),
              std::atan2(route[i].y - route[i - 1].y, route[i].x - route[i - 1].x)};
    }
    s -= d;
  }
  return route.back();
}

hanav::Pose2D robot_pose(const Fixture& f) {
  const hanav::Costmap& map = f.costmap->costmap();
  for (double s = 4.0; s < 40.0; s += 0.05) {
    const hanav::Pose2D p = along(f.routes[0], s);
    int mx = 0;
    int my = 0;
    if (map.world_to_map(p.x - std::cos(p.theta), p.y - std::sin(p.theta), mx, my) &&
        map.at(static_cast<unsigned>(mx), static_cast<unsigned>(my)) == hanav::cost::kFree)
      return p;
  }
  return along(f.routes[0], 4.0);
}

void predict_cycle(benchmark::State& state, std::string name, bool cold) {
  Fixture& f = fixture();
  if (!f.ready) {
    state.SkipWithError("the hateb_local pipeline or the ADREAM paths could not be built");
    return;
  }
  const hf::RegisteredPlugin* entry = f.registry.find(hanav::PluginKind::kPredictor, name);
  hf::PluginPtr<hanav::Predictor> predictor;
  hanav::Params params;
  if (entry == nullptr || !hf::default_params(entry->descriptor.schema, params) || !f.registry.create(name, predictor)) {
    state.SkipWithError(("predictor plugin not found: " + name).c_str());
    return;
  }
  if (name == "goal_bayes") {
    params.set("goals_x", kGoalsX);
    params.set("goals_y", kGoalsY);
  }
  hf::PluginHostImpl host(name, hanav::RobotLimits{});
  if (!predictor->configure(params, host)) {
    state.SkipWithError("configure failed");
    return;
  }
  hanav::WorldSnapshot world;
  // On the first human's way, from 4 m along it, at the first pose whose point 1 m behind (where
  // behind_robot sends the humans, its default dist_behind) is free floor: the benchmark times
  // predictions, not "goal in an obstacle" answers.
  world.robot.pose = robot_pose(f);
  world.humans.resize(kHumans);
  std::vector<int> ids(kHumans);
  std::vector<hanav::HumanPrediction> out;
  std::vector<std::vector<hanav::HumanTrack>> history(kHumans);
  std::vector<hanav::TrackHistory> view(kHumans);
  std::vector<hanav::GoalBelief> beliefs;
  long cycle = 0;
  long failed = 0;
  std::string first_failure;
  for (auto _ : state) {
    state.PauseTiming();
    world.time = 0.1 * static_cast<double>(cycle);
    for (int h = 0; h < kHumans; ++h) {
      hanav::HumanTrack& t = world.humans[h];
      t.id = cold ? static_cast<int>(cycle * kHumans + h + 1) : h + 1;
      t.pose = along(f.routes[h], 1.2 * world.time);
      t.velocity = {1.2 * std::cos(t.pose.theta), 1.2 * std::sin(t.pose.theta), 0.0};
      t.stamp = world.time;
      ids[h] = t.id;
      if (cold) history[h].clear();
      history[h].push_back(t);
      if (history[h].size() > 32) history[h].erase(history[h].begin());
      view[h] = {t.id, history[h]};
    }
    beliefs.clear();
    hanav::PredictionRequest request;
    request.world = &world;
    request.human_ids = ids;
    request.costmap = &f.costmap->costmap();
    request.planner = f.planner;
    request.horizon_s = 5.0;
    request.dt_s = 0.1;
    request.history = view;
    request.beliefs = &beliefs;
    state.ResumeTiming();
    const hanav::Status status = predictor->predict(request, out);
    benchmark::DoNotOptimize(status);
    if (!status) {
      ++failed;
      if (first_failure.empty()) first_failure = status.message();
    }
    ++cycle;
  }
  // A benchmark of calls that fail measures the failure path: say so.
  if (failed > 0) state.SkipWithError((std::to_string(failed) + " predict calls failed: " + first_failure).c_str());
  // Seconds per predicted human (printed with an SI prefix, e.g. "180us").
  state.counters["per_human"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kHumans, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

const bool kRegistered = [] {
  for (const char* name : {"constant_velocity", "goal_bayes", "behind_robot"}) {
    benchmark::RegisterBenchmark((std::string(name) + "/adream/5_humans").c_str(), predict_cycle, name, false)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string(name) + "/adream/5_humans_cold").c_str(), predict_cycle, name, true)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
