// `hanav bench`: planning-cycle and solver benchmark on the fixed problems of framework/bench.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "framework/app/commands.hpp"
#include "framework/bench/bench_problems.hpp"
#include "framework/bench/bench_runner.hpp"
#include "framework/core/log.hpp"

namespace hanav::framework::app {

int run_bench(const GlobalOptions& options, const BenchCommandOptions& bench) {
  PluginRegistry registry;
  if (!load_plugins(options, registry)) return 1;
  std::vector<std::string> known;
  for (const auto* p : registry.list())
    if (p->descriptor.kind == PluginKind::kSolver) known.push_back(p->descriptor.name);
  if (known.empty()) {
    log::error("bench: no solver plugin is registered (see `hanav plugins`)");
    return 1;
  }
  // --solver and --problem that match nothing: exit 2 with what exists (not an empty table).
  for (const std::string& s : bench.solvers) {
    if (std::find(known.begin(), known.end(), s) == known.end()) {
      log::error("bench: no solver '{}' (solvers: {})", s, fmt::join(known, ", "));
      return 2;
    }
  }
  const std::vector<std::string> solvers = bench.solvers.empty() ? known : bench.solvers;
  if (!bench.problem_filter.empty()) {
    std::vector<std::string> names;
    bool any = false;
    for (const bench::BenchProblem& p : bench::make_bench_problems()) {
      names.push_back(p.name);
      any = any || p.name.find(bench.problem_filter) != std::string::npos;
    }
    if (!any) {
      log::error("bench: no problem name contains '{}' (problems: {})", bench.problem_filter, fmt::join(names, ", "));
      return 2;
    }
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
    fmt::print("{}", bench::markdown_table(records));
  }
  return 0;
}

}  // namespace hanav::framework::app
