// `hanav soak SCENARIO [--duration S] [--every S] [--leg S] [--warmup S] [--max-growth-mib M]
// [--pipeline P] [--seed N] [--set k=v]...`: one long simulated run that looks for leaks and
// faults (issue #12; docs/robustness.md). The robot shuttles between its start and its goal (a new
// goal every `leg` s) so that the run lasts `duration` s of simulated time. Every `every` s the
// process's resident memory (/proc/self/statm) is sampled and the log rows of the window are
// counted and dropped - the episode only appends to them, so the soak holds one window of log,
// and what grows is what the planner, the plugins and the simulator keep. Prints one row per
// sample on standard output, then the verdict. Exit 0 when the resident memory after the warm-up
// grows by at most --max-growth-mib and the run lasted its duration, 1 when not, 2 on bad input.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>

#include "framework/app/commands.hpp"
#include "framework/app/scenario_runs.hpp"
#include "framework/app/scratch_dir.hpp"
#include "framework/core/log.hpp"

namespace hanav::framework::app {
namespace {

double resident_mib() {
  std::ifstream statm("/proc/self/statm");
  long total = 0;
  long resident = 0;
  statm >> total >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

struct Window {
  double t = 0.0;       // simulated
  double wall_s = 0.0;  // since the run started
  double resident_mib = 0.0;
  std::size_t steps = 0;
  std::size_t cycles = 0;
  std::size_t failed_cycles = 0;
  std::size_t contacts = 0;
  std::size_t events = 0;
  std::size_t humans = 0;  // in the window's last step
};

// Start -> goal, goal -> start (facing the way back), ... every `leg` s; one more change at the
// end, never reached, so the run lasts to its timeout instead of ending at a goal.
void shuttle(scenario::Scenario& sc, double leg, double duration) {
  const Pose2D out = sc.robot.goal;
  const Pose2D back{sc.robot.start.x, sc.robot.start.y, normalize_angle(sc.robot.start.theta + std::numbers::pi)};
  sc.robot.goal_changes.clear();
  int k = 1;
  for (; k * leg < duration; ++k) sc.robot.goal_changes.push_back({k * leg, k % 2 == 1 ? back : out});
  sc.robot.goal_changes.push_back({duration, k % 2 == 1 ? back : out});
}

}  // namespace

int run_soak(const GlobalOptions& options, const SoakCommandOptions& soak) {
  if (!(soak.every > 0.0) || !(soak.leg > 0.0) || !(soak.duration > 0.0) || !(soak.warmup >= 0.0) ||
      soak.warmup + soak.every > soak.duration) {
    fmt::print(stderr, "soak: needs duration > 0, every > 0, leg > 0 and warmup + every <= duration\n");
    return 2;
  }
  PluginRegistry registry;
  if (!load_plugins(options, registry)) return 2;
  ScratchDir scratch;
  std::optional<LoadedScenario> loaded;
  std::optional<PipelineSpec> pipeline;
  if (!load_run_inputs(soak.scenario, soak.pipeline, soak.sets, registry, scratch.path(), loaded, pipeline)) return 2;
  scenario::Scenario& sc = loaded->scenario;
  std::int64_t steps = 0;
  if (soak.duration > scenario::kMaxTimeout || !ceil_to_count(soak.duration / sc.run.sim_dt, scenario::kMaxSteps, steps)) {
    fmt::print(stderr, "soak: --duration {} s at run.sim_dt {} s is more than the {} steps (or the week) a run may have\n",
               soak.duration, sc.run.sim_dt, scenario::kMaxSteps);
    return 2;
  }
  sc.run.timeout = soak.duration;
  shuttle(sc, soak.leg, soak.duration);

  std::vector<Window> windows;
  const auto wall0 = std::chrono::steady_clock::now();
  sim::EpisodeRequest request;
  request.scenario = &sc;
  request.pipeline = &*pipeline;
  request.world = &loaded->world;
  request.registry = &registry;
  request.seed = soak.seed ? static_cast<std::uint64_t>(*soak.seed) : sc.run.seed;
  request.sample_every_s = soak.every;
  request.log_plan_context = false;
  request.on_sample = [&](double t, sim::EpisodeLog& log) {
    Window w;
    w.t = t;
    w.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    w.steps = log.steps.size();
    w.cycles = log.cycles.size();
    w.failed_cycles = static_cast<std::size_t>(
        std::count_if(log.cycles.begin(), log.cycles.end(), [](const sim::CycleSample& c) { return c.status != StatusCode::kOk; }));
    w.contacts = log.contacts.size();
    w.events = log.planner_events.size();
    w.humans = log.steps.empty() ? 0 : log.steps.back().human_count;
    for (const sim::PlannerEvent& e : log.planner_events) log::info("soak: {:.1f} s: {}", e.t, e.message);
    // The window's rows go; their capacity stays, so a steady run allocates nothing more for them.
    log.steps.clear();
    log.humans.clear();
    log.cycles.clear();
    log.plan_knots.clear();
    log.beliefs.clear();
    log.global_paths.clear();
    log.global_path_points.clear();
    log.costmaps.clear();
    log.contacts.clear();
    log.planner_events.clear();
    w.resident_mib = resident_mib();
    windows.push_back(w);
  };
  sim::EpisodeLog log;
  if (Status s = sim::run_episode(request, log); !s) {
    log::error("{}: {}", soak.scenario, s.message());
    return 2;
  }
  // The rows after the last sample (a run that ended between two), so nothing goes uncounted.
  if (!log.steps.empty() && (windows.empty() || log.end_time > windows.back().t + 1e-9)) request.on_sample(log.end_time, log);

  fmt::print("| sim t (s) | wall (s) | resident MiB | steps | cycles | failed cycles | contacts | planner events | humans |\n");
  fmt::print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Window& w : windows) {
    fmt::print("| {:.0f} | {:.1f} | {:.2f} | {} | {} | {} | {} | {} | {} |\n", w.t, w.wall_s, w.resident_mib, w.steps, w.cycles,
               w.failed_cycles, w.contacts, w.events, w.humans);
  }
  // The baseline: the first sample at or after the warm-up; growth: the largest sample after it
  // minus the baseline; the slope: least squares over the samples from the baseline on.
  const auto base = std::find_if(windows.begin(), windows.end(), [&](const Window& w) { return w.t + 1e-9 >= soak.warmup; });
  const bool lasted = log.end == sim::EpisodeEnd::kTimeout;
  if (base == windows.end()) {  // warmup + every <= duration: only a run that ended early has none
    fmt::print("soak {}: no sample after the warm-up\nFAILED: the run ended before its duration, at {:.1f} s: {}\n", sc.name,
               log.end_time, log.end_reason);
    return 1;
  }
  double peak = base->resident_mib;
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, n = 0.0;
  for (auto it = base; it != windows.end(); ++it) {
    peak = std::max(peak, it->resident_mib);
    const double x = it->t / 3600.0;
    sx += x, sy += it->resident_mib, sxx += x * x, sxy += x * it->resident_mib, n += 1.0;
  }
  const double slope = n > 1.0 && sxx * n - sx * sx > 0.0 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : 0.0;
  const double growth = peak - base->resident_mib;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const bool ok = lasted && growth <= soak.max_growth_mib;
  fmt::print(
      "soak {} | pipeline {} | {:.0f} s simulated in {:.1f} s wall ({:.1f}x real time) | {}\n"
      "resident memory after the warm-up (t >= {:.0f} s): {:.2f} MiB, at most {:.2f} MiB: growth {:.2f} MiB (limit {:.2f}), "
      "slope {:+.2f} MiB/h\n"
      "{}\n",
      sc.name, pipeline->name, log.end_time, wall, log.end_time / std::max(wall, 1e-9), log.end_reason, base->t,
      base->resident_mib, peak, growth, soak.max_growth_mib, slope,
      ok ? "ok" : (lasted ? "FAILED: memory grew after the warm-up" : "FAILED: the run ended before its duration"));
  return ok ? 0 : 1;
}

}  // namespace hanav::framework::app
