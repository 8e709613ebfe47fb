// What publishing costs a planning cycle (issue #11 target: at most 0.2 ms): one
// `dds_publisher` consume of a busy cycle's output - a 60-pose band, a 300-pose global path, two
// 50-knot human bands, ten tracked humans, a status - with nobody listening and with one reader
// per topic in this process (loopback, domain 190); and the rarer cycles that also publish a new
// global path (every re-plan) or both costmaps (at most once a second). The cycle without the sink
// is the same cycle minus this time: the runner calls each sink after the cycle's own work.
// `cycle` is what the control cycle pays (consume: the copy handed to the sink's publishing
// thread; the thread's work is waited for outside the timing, as a 10 Hz cycle leaves it 100 ms);
// `all_work` times consume and flush together: the serialisation and writes the thread does.
//   build/tests/benchmarks/hanav_sink_benchmarks
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "framework/config/param_validation.hpp"
#include "framework/pipeline/plugin_host_impl.hpp"
#include "framework/plugin_host/plugin_registry.hpp"
#include "hanav/dds/dds.hpp"
#include "hanav/sink.hpp"

namespace hf = hanav::framework;
namespace hd = hanav::dds;

namespace {

struct BusyCycle {
  hanav::Path global;
  hanav::TimedPath band;
  std::vector<hanav::HumanPrediction> bands;
  std::vector<hanav::HumanTrack> humans;
  std::vector<int> banded{3, 5};
  hanav::CycleOutput out;
  BusyCycle() {
    for (int i = 0; i < 300; ++i) global.push_back({0.05 * i, 0.01 * i, 0.1});
    for (int i = 0; i < 60; ++i) band.push_back({{0.1 * i, 0.0, 0.0}, {0.5, 0.0, 0.0}, 0.2 * i});
    for (const int id : banded) {
      hanav::HumanPrediction p;
      p.human_id = id;
      for (int i = 0; i < 50; ++i) p.path.push_back({{5.0 - 0.1 * i, 1.0 * id, 3.14}, {-1.0, 0.0, 0.0}, 0.1 * i});
      bands.push_back(p);
    }
    for (int i = 0; i < 10; ++i) humans.push_back({i + 1, {1.0 * i, 2.0, 0.0}, {0.5, 0.0, 0.0}, 0.3});
    out.time = 12.5;
    out.command = {0.4, 0.0, 0.1};
    out.mode = hanav::PlanningMode::kDualBand;
    out.global_path = &global;
    out.robot_trajectory = &band;
    out.human_trajectories = bands;
    out.humans = humans;
    out.banded_humans = banded;
    out.mode_reason = "DualBand: humans 3, 5 visible within 10 m";
    out.solve_time_ms = 6.0;
    out.solver_iterations = 20;
  }
};

enum class Load { kSteady, kReplanEveryCycle, kCostmapsEveryCycle };

enum class Measure { kCycle, kAllWork };

void consume(benchmark::State& state, bool listening, Load load, Measure measure) {
  hf::PluginRegistry registry;
  hf::PluginSearchPath path;
  path.entries = {HANAV_PLUGIN_DIR};
  registry.load_search_path(path);
  hanav::framework::PluginPtr<hanav::Sink> sink;
  if (hanav::Status s = registry.create<hanav::Sink>("dds_publisher", sink); !s) {
    state.SkipWithError(s.message().c_str());
    return;
  }
  const hf::RegisteredPlugin* plugin = registry.find(hanav::PluginKind::kSink, "dds_publisher");
  hanav::Params params;
  (void)hf::default_params(plugin->descriptor.schema, params);
  params.set("domain", std::int64_t{190});
  params.set("costmap_period_s", 0.0);
  hf::PluginHostImpl host("bench.publish", {});
  if (hanav::Status s = sink->configure(params, host); !s) {
    state.SkipWithError(s.message().c_str());
    return;
  }
  hd::Participant viewer;
  hd::Reader<geometry_msgs_msg_dds__Twist_> cmd;
  hd::Reader<nav_msgs_msg_dds__Path_> local, global;
  hd::Reader<visualization_msgs_msg_dds__MarkerArray_> human_plans;
  hd::Reader<hanav_msgs_msg_dds__PlannerStatus_> status;
  hd::Reader<nav_msgs_msg_dds__OccupancyGrid_> local_grid, global_grid;
  if (listening) {
    (void)viewer.open(190);
    (void)local_grid.open(viewer, "rt/hanav/local_costmap", hd::QosProfile::latched());
    (void)global_grid.open(viewer, "rt/hanav/global_costmap", hd::QosProfile::latched());
    (void)cmd.open(viewer, "rt/hanav/cmd_vel");
    (void)local.open(viewer, "rt/hanav/local_plan");
    (void)global.open(viewer, "rt/hanav/global_plan");
    (void)human_plans.open(viewer, "rt/hanav/human_plans");
    (void)status.open(viewer, "rt/hanav/status");
  }
  BusyCycle cycle;
  // The shipped pipelines' costmaps: a 10 m x 10 m rolling window and the ADREAM map, 5 cm cells.
  hanav::GridGeometry local_geometry{200, 200, 0.05, 0.0, 0.0};
  hanav::GridGeometry global_geometry{384, 800, 0.05, -5.0, -10.0};
  hanav::Costmap local_map(local_geometry, 0), global_map(global_geometry, 0);
  std::vector<hanav::CostmapSnapshot> costmaps{{"local_costmap", &local_map, 1}, {"global_costmap", &global_map, 1}};
  if (load == Load::kCostmapsEveryCycle) cycle.out.costmaps = costmaps;
  long n = 0;
  for (auto _ : state) {
    cycle.out.time += 0.1;
    if (load == Load::kReplanEveryCycle) cycle.global.back().x += 1e-6;  // a new global path
    if (load == Load::kCostmapsEveryCycle)
      for (hanav::CostmapSnapshot& c : costmaps) ++c.version;
    benchmark::DoNotOptimize(sink->consume(cycle.out));
    if (measure == Measure::kAllWork) {
      benchmark::DoNotOptimize(sink->flush());
    } else {
      state.PauseTiming();
      benchmark::DoNotOptimize(sink->flush());
      state.ResumeTiming();
    }
    if (listening && ++n % 8 == 0) {  // the readers' history is kept short (not timed)
      state.PauseTiming();
      cmd.take_all([](const auto&) {});
      local.take_all([](const auto&) {});
      global.take_all([](const auto&) {});
      human_plans.take_all([](const auto&) {});
      status.take_all([](const auto&) {});
      local_grid.take_all([](const auto&) {});
      global_grid.take_all([](const auto&) {});
      state.ResumeTiming();
    }
  }
}

// A cycle as most are: the global path unchanged since the last re-plan, the costmaps not due.
BENCHMARK_CAPTURE(consume, steady/no_reader/cycle, false, Load::kSteady, Measure::kCycle)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(consume, steady/one_reader_per_topic/cycle, true, Load::kSteady, Measure::kCycle)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(consume, steady/one_reader_per_topic/all_work, true, Load::kSteady, Measure::kAllWork)
    ->Unit(benchmark::kMicrosecond);
// A re-planning cycle (every replan_period, 2 s): the 300-pose global path too.
BENCHMARK_CAPTURE(consume, replan/one_reader_per_topic/cycle, true, Load::kReplanEveryCycle, Measure::kCycle)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(consume, replan/one_reader_per_topic/all_work, true, Load::kReplanEveryCycle, Measure::kAllWork)
    ->Unit(benchmark::kMicrosecond);
// A cycle that also publishes both costmaps (at most once per costmap_period_s, 1 s).
BENCHMARK_CAPTURE(consume, costmaps/one_reader_per_topic/cycle, true, Load::kCostmapsEveryCycle, Measure::kCycle)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(consume, costmaps/one_reader_per_topic/all_work, true, Load::kCostmapsEveryCycle, Measure::kAllWork)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
