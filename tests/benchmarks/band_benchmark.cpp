// Google Benchmark target over the same fixed problems as `hanav bench`: one planning cycle
// (outer x inner iterations from a fresh band) per iteration, for every registered solver.
//   build/tests/benchmarks/hanav_benchmarks --benchmark_filter=lm/
#include <benchmark/benchmark.h>

#include <memory>

#include "framework/bench/bench_runner.hpp"

namespace hb = hanav::framework::bench;
namespace hf = hanav::framework;

namespace {

struct Fixture {
  Fixture() {
    hf::PluginSearchPath path;
    path.entries = {HANAV_PLUGIN_DIR};
    registry.load_search_path(path);
  }
  hf::PluginRegistry registry;
  std::vector<hb::BenchProblem> problems = hb::make_bench_problems();
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void plan_cycle(benchmark::State& state, std::string solver, std::size_t problem_index) {
  Fixture& f = fixture();
  hanav::framework::optim::BandPlanner planner;
  std::vector<std::unique_ptr<hanav::PluginHost>> hosts;
  const hb::BenchProblem& problem = f.problems[problem_index];
  if (hanav::Status s = hb::make_bench_planner(f.registry, solver, {}, planner, hosts, problem.human_bands > 0); !s) {
    state.SkipWithError(s.message().c_str());
    return;
  }
  int poses = 0;
  for (auto _ : state) {
    const auto result = hb::plan_once(planner, problem);
    poses = static_cast<int>(result.band.size());
    benchmark::DoNotOptimize(result.command);
  }
  state.counters["poses"] = poses;
}

const bool kRegistered = [] {
  Fixture& f = fixture();
  for (const auto* p : f.registry.list()) {
    if (p->descriptor.kind != hanav::PluginKind::kSolver) continue;
    for (std::size_t i = 0; i < f.problems.size(); ++i) {
      benchmark::RegisterBenchmark((p->descriptor.name + "/" + f.problems[i].name).c_str(), plan_cycle,
                                   p->descriptor.name, i)
          ->Unit(benchmark::kMillisecond);
    }
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
