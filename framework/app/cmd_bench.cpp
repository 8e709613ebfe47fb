// `hanav bench`: planning-cycle and solver benchmark on the fixed problems of framework/bench.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "framework/app/commands.hpp"
#include "framework/bench/bench_runner.hpp"
#include "framework/core/log.hpp"

namespace hanav::framework::app {

int run_bench(const GlobalOptions& options, const BenchCommandOptions& bench) {
  PluginRegistry registry;
  if (!load_plugins(options, registry)) return 1;
  std::vector<std::string> solvers = bench.solvers;
  if (solvers.empty()) {
    for (const auto* p : registry.list())
      if (p->descriptor.kind == PluginKind::kSolver) solvers.push_back(p->descriptor.name);
  }
  if (solvers.empty()) {
    log::error("bench: no solver plugin is registered (see `hanav plugins`)");
    return 1;
  }
  bench::BenchOptions bench_options;
  bench_options.repetitions = bench.repetitions;
  bench_options.problem_filter = bench.problem_filter;
  bench_options.mode = bench.mode;
  Status status;
  const auto records = bench::run_bench(registry, solvers, bench_options, status);
  if (!status) {
    log::error("{}", status.message());
    return 1;
  }
  if (bench.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& r : records) {
      out.push_back({{"problem", r.problem},   {"solver", r.solver},         {"poses", r.poses},
                     {"humans", r.humans},     {"human_bands", r.human_bands},     {"median_ms", r.median_ms},   {"p95_ms", r.p95_ms},
                     {"max_ms", r.max_ms},     {"iterations", r.iterations}, {"final_cost", r.final_cost},
                     {"max_violation", r.max_violation}, {"status", r.status}});
    }
    fmt::print("{}\n", out.dump(2));
  } else {
    fmt::print(stderr, "{}", bench::markdown_table(records));
  }
  return 0;
}

}  // namespace hanav::framework::app
