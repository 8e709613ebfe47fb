// `hanav live PIPELINE`: the pipeline on the wall clock (docs/live.md). Every 1/rate_hz seconds:
// read the base's odometry from the pipeline's driver node, run one PipelineRunner::cycle (the
// sources bring humans, goal and odometry), send the command to the driver. A cycle that ends after
// its deadline (the start of the next period) is an overrun: counted, handed to the sinks
// (PlannerStatus.overruns), and the missed periods are skipped rather than run late. SIGINT and
// SIGTERM end the loop; then the driver stops (a zero command), the sinks get a last output with a
// zero command, and the statistics are printed (stderr; --json: one document on stdout).
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <limits>
#include <nlohmann/json.hpp>
#include <thread>

#include "framework/app/commands.hpp"
#include "framework/config/pipeline.hpp"
#include "framework/core/log.hpp"
#include "framework/core/time_histogram.hpp"
#include "framework/pipeline/pipeline.hpp"
#include "framework/pipeline/runner.hpp"
#include "framework/plugin_host/guard.hpp"

namespace hanav::framework::app {

namespace {

std::atomic<int> g_signal{0};
extern "C" void on_stop_signal(int signal) { g_signal = signal; }

using Clock = std::chrono::steady_clock;
double seconds_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

struct LiveStats {
  long cycles = 0;
  long periods = 0;           // cycles run plus periods skipped after an overrun
  std::uint32_t overruns = 0; // missed deadlines: late cycles and the periods they skipped
  long driver_faults = 0;   // cycles whose send or read_state failed
  long source_faults = 0;   // cycles with a source's non-ok status
  long failed_cycles = 0;   // cycles whose status was not ok (zero command)
  TimeHistogram cycle_ms;  // the whole period's work: odometry, cycle, sinks, send
  TimeHistogram sink_ms;   // the sinks' share of it
  double goal_reached_at = -1.0;
};

// Failed cycles on the log, at most one line a second (10 Hz of the same failure would drown
// it): the first failure after a success or of another code at once, then the repeats counted.
class FailureLog {
 public:
  void observe(double t, const Status& status) {
    if (status) {
      if (failing_) log::info("live: {:.1f} s: cycles ok again after {} failed", t, run_);
      failing_ = false;
      run_ = 0;
      unreported_ = 0;
      return;
    }
    ++run_;
    ++unreported_;
    if (failing_ && status.code() == code_ && t - reported_at_ < 1.0) return;
    log::warn("live: {:.1f} s: cycle failed{}: {} ({})", t,
              unreported_ > 1 ? fmt::format(" ({} since the last report)", unreported_) : std::string(), status.message(),
              to_string(status.code()));
    failing_ = true;
    code_ = status.code();
    reported_at_ = t;
    unreported_ = 0;
  }

 private:
  bool failing_ = false;
  StatusCode code_ = StatusCode::kOk;
  double reported_at_ = 0.0;
  long run_ = 0;         // failed cycles in a row
  long unreported_ = 0;  // failed cycles since the last line
};

}  // namespace

int run_live(const GlobalOptions& options, const LiveCommandOptions& live) {
  PluginRegistry registry;
  if (!load_plugins(options, registry)) return 1;
  Diagnostics diagnostics;
  std::vector<Override> overrides;
  for (const auto& s : live.sets) {
    Override o;
    if (parse_override(s, o, diagnostics)) overrides.push_back(o);
  }
  if (!diagnostics.empty()) {  // a malformed --set is an error, never ignored
    fmt::print(stderr, "{}", diagnostics.format());
    return 1;
  }
  auto spec = load_pipeline(live.pipeline, overrides, registry, diagnostics);
  if (!spec) {
    fmt::print(stderr, "{}", diagnostics.format());
    return 1;
  }
  std::unique_ptr<Pipeline> pipeline;
  if (Status s = Pipeline::build(*spec, registry, pipeline); !s) {
    log::error("{}: {}", live.pipeline, s.message());
    return s.code() == StatusCode::kNotImplemented ? 2 : 1;
  }
  std::unique_ptr<PipelineRunner> runner;
  if (Status s = PipelineRunner::create(*pipeline, RunnerSettings{}, runner); !s) {
    log::error("{}", s.message());
    return 1;
  }
  Driver* driver = nullptr;
  if (const std::string id = pipeline->first_node(NodeKind::kDriver); !id.empty()) {
    driver = pipeline->driver(id);
  } else {
    log::warn("{}: no driver node: the commands go only to the sinks, the robot state only comes from sources", live.pipeline);
  }
  if (live.goal.size() == 3) runner->set_goal({live.goal[0], live.goal[1], live.goal[2]});
  // A simulated base (sim_base) is placed at --start and stepped on the wall clock; a real one
  // cannot be placed (kNotImplemented) and ignores step.
  bool simulated_base = false;
  if (driver != nullptr) {
    RobotState initial;
    if (live.start.size() == 3) initial.pose = {live.start[0], live.start[1], live.start[2]};
    const Status placed = guarded("driver", [&] { return driver->reset(initial); });
    if (placed) {
      simulated_base = true;
      log::info("live: a simulated base at ({}, {}, {}), stepped on the wall clock", initial.pose.x, initial.pose.y, initial.pose.theta);
    } else if (placed.code() != StatusCode::kNotImplemented) {
      log::error("{}: driver: {}", live.pipeline, placed.message());
      return 1;
    } else if (live.start.size() == 3) {
      log::warn("live: --start is ignored: the driver cannot place a real base ({})", placed.message());
    }
  }

  g_signal = 0;
  struct sigaction action{}, old_int{}, old_term{};
  action.sa_handler = on_stop_signal;
  action.sa_flags = SA_RESETHAND;  // a second Ctrl-C during a hung shutdown kills the process
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &old_int);
  sigaction(SIGTERM, &action, &old_term);

  const double period = 1.0 / spec->rate_hz;
  const auto period_d = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period));
  log::info("live: {} at {} Hz{}", live.pipeline, spec->rate_hz,
            live.duration > 0.0 ? fmt::format(" for {} s", live.duration) : std::string(" until SIGINT/SIGTERM"));
  LiveStats stats;  // the whole run's, in fixed memory
  WorldSnapshot world;
  RobotState robot;
  std::string driver_status;
  const Clock::time_point t0 = Clock::now();
  Clock::time_point last_step = t0;
  long k = 0;
  std::string end = "stopped";
  FailureLog failures;
  while (true) {
    if (g_signal != 0) {
      end = g_signal == SIGINT ? "SIGINT" : "SIGTERM";
      break;
    }
    const Clock::time_point start = Clock::now();
    const double t = seconds_between(t0, start);
    if (live.duration > 0.0 && t >= live.duration) {
      end = fmt::format("duration {} s", live.duration);
      break;
    }
    world.time = t;
    // Without a driver the robot must come from a source this cycle (dds_odometry stamps it).
    if (driver == nullptr) world.robot.stamp = std::numeric_limits<double>::quiet_NaN();
    if (simulated_base) {
      driver->step(seconds_between(last_step, start));
      last_step = start;
    }
    bool have_state = true;
    if (driver != nullptr) {
      bool read = false;
      (void)guarded("driver", [&] {
        read = driver->read_state(robot);
        return Status::ok();
      });
      have_state = read;
      if (!read) driver_status = "no odometry from the base (none yet or stale)";
      world.robot = robot;
      // Fresh odometry (read_state is false on stale): stamped on this loop's clock, as the
      // sources stamp what they receive (a driver's own stamps are the sender's wall time).
      if (read) world.robot.stamp = t;
    }
    runner->set_health(stats.overruns, driver_status, !have_state);
    const CycleResult result = runner->cycle(world);  // zero command while holding (no state)
    const Twist2D command = result.command;
    if (driver != nullptr) {
      const Status sent = guarded("driver", [&] { return driver->send(command, t); });
      driver_status = sent ? (have_state ? std::string() : driver_status) : sent.message();
      if (!sent || !have_state) ++stats.driver_faults;
    }
    ++stats.cycles;
    ++stats.periods;
    if (!result.status) ++stats.failed_cycles;
    failures.observe(t, result.status);
    if (!runner->source_report().empty()) ++stats.source_faults;
    const Clock::time_point done = Clock::now();
    stats.cycle_ms.add(std::chrono::duration<double, std::milli>(done - start).count());
    stats.sink_ms.add(result.sink_ms);
    if (result.goal_reached && stats.goal_reached_at < 0.0) {
      stats.goal_reached_at = t;
      log::info("live: goal reached at {:.2f} s", t);
      if (live.stop_at_goal) {
        end = "goal reached";
        break;
      }
    }
    // The deadline is the start of the next period; a late cycle skips the periods it overran.
    const Clock::time_point deadline = t0 + period_d * (k + 1);
    if (done > deadline) {
      // Every period whose start passed while this cycle ran is a missed deadline.
      const long next = static_cast<long>(seconds_between(t0, done) / period) + 1;
      stats.overruns += static_cast<std::uint32_t>(next - (k + 1));
      stats.overruns += 1;
      stats.periods += next - (k + 1);
      k = next;
    } else {
      ++k;
    }
    std::this_thread::sleep_until(t0 + period_d * k);
  }
  // Shutdown: the base stops first, then everyone listening to the sinks hears it.
  if (driver != nullptr) guarded("driver", [&] {
      driver->stop();
      return Status::ok();
    });
  world.time = seconds_between(t0, Clock::now());
  runner->publish_stop(world, fmt::format("hanav live stopped ({}): zero command", end));
  const Status flushed = runner->flush_sinks();
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);

  const double on_time =
      stats.periods > 0 ? 100.0 * (1.0 - std::min(1.0, static_cast<double>(stats.overruns) / static_cast<double>(stats.periods))) : 0.0;
  nlohmann::json j = {{"pipeline", live.pipeline},
                      {"end", end},
                      {"rate_hz", spec->rate_hz},
                      {"duration_s", world.time},
                      {"cycles", stats.cycles},
                      {"periods", stats.periods},
                      {"overruns", stats.overruns},
                      {"on_time_percent", on_time},
                      {"failed_cycles", stats.failed_cycles},
                      {"driver_faults", stats.driver_faults},
                      {"source_faults", stats.source_faults},
                      {"cycle_ms_p50", stats.cycle_ms.percentile(0.5)},
                      {"cycle_ms_p99", stats.cycle_ms.percentile(0.99)},
                      {"sink_ms_p50", stats.sink_ms.percentile(0.5)},
                      {"sink_ms_p99", stats.sink_ms.percentile(0.99)},
                      {"cycle_ms_max", stats.cycle_ms.max()},
                      {"goal_reached_s", stats.goal_reached_at >= 0.0 ? nlohmann::json(stats.goal_reached_at) : nlohmann::json()}};
  // The run's statistics are its result: on standard output, unless --json puts the document there.
  fmt::print(live.json ? stderr : stdout,
             "live: {} after {:.1f} s: {} cycles, {} overruns ({:.2f} % on time), {} failed, driver faults {}, source faults {}, "
             "cycle p50 {:.2f} ms p99 {:.2f} ms (sinks p50 {:.3f} ms)\n",
             end, world.time, stats.cycles, stats.overruns, on_time, stats.failed_cycles, stats.driver_faults, stats.source_faults,
             j["cycle_ms_p50"].get<double>(), j["cycle_ms_p99"].get<double>(), j["sink_ms_p50"].get<double>());
  if (!flushed) log::warn("live: {}", flushed.message());
  if (live.json) fmt::print("{}\n", j.dump());
  return 0;
}

}  // namespace hanav::framework::app
