// `hanav eval SCENARIO... [--pipeline P]... [--variant NAME:K=V,...]... [--repetitions N] [--out DIR] [--jobs N]
// [--set k=v]... [--json]`: scenarios × pipelines × variants × repetitions (seed + k), in parallel over the
// cores; summary.md/csv/json, per-run files and plots, report.html. --json prints summary.json to standard
// output. Runs whose pipeline uses a plugin that is not thread-safe (SolverCapabilities::thread_safe) never
// run at the same time as each other; the others run beside them.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <fstream>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "framework/app/commands.hpp"
#include "framework/app/scenario_runs.hpp"
#include "framework/app/scratch_dir.hpp"
#include "framework/app/variants.hpp"
#include "framework/core/log.hpp"
#include "framework/eval/report.hpp"
#include "framework/eval/summary.hpp"

namespace hanav::framework::app {
namespace {

struct Job {
  std::size_t scenario = 0;
  std::size_t pipeline = 0;  // index into the scenario's pipeline runs
  std::uint64_t seed = 0;
  bool exclusive = false;    // uses a plugin that is not thread-safe: never two such runs at once
};

// One pipeline as eval runs it: a file, or a file with a variant's overrides.
struct PipelineRun {
  PipelineSpec spec;
  std::string label;                   // "name" or "name/variant": rows, folders, records
  std::vector<std::string> overrides;  // the variant's KEY=VALUE texts
  bool thread_safe = true;
};

// Hands out jobs in order, but never two exclusive ones at the same time (a worker that finds only
// exclusive jobs left while one runs waits for it).
class JobQueue {
 public:
  explicit JobQueue(const std::vector<Job>& jobs) : jobs_(jobs), taken_(jobs.size(), false) {}
  std::optional<std::size_t> take() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      while (first_ < jobs_.size() && taken_[first_]) ++first_;
      if (first_ == jobs_.size()) return std::nullopt;
      for (std::size_t i = first_; i < jobs_.size(); ++i) {
        if (taken_[i] || (jobs_[i].exclusive && exclusive_busy_)) continue;
        taken_[i] = true;
        exclusive_busy_ = exclusive_busy_ || jobs_[i].exclusive;
        return i;
      }
      changed_.wait(lock);
    }
  }
  void done(std::size_t i) {
    if (!jobs_[i].exclusive) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      exclusive_busy_ = false;
    }
    changed_.notify_all();
  }

 private:
  const std::vector<Job>& jobs_;
  std::vector<bool> taken_;
  std::size_t first_ = 0;
  bool exclusive_busy_ = false;
  std::mutex mutex_;
  std::condition_variable changed_;
};

struct Result {
  double wall_s = 0.0;       // this run's wall time (episode, companion run, files)
  double simulated_s = 0.0;  // simulated time of the episode
  Status status;
  eval::RunRecord record;
  std::string end_reason;
  std::vector<eval::ExpectationResult> expectations;
};

class Progress {
 public:
  Progress(std::size_t total) : total_(total), tty_(::isatty(2) != 0) {}
  void tick() {
    const std::size_t done = ++done_;
    if (!tty_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * done / total_);
    fmt::print(stderr, "\r[{}{}] {}/{} runs", std::string(filled, '#'), std::string(kWidth - filled, ' '), done, total_);
    if (done == total_) fmt::print(stderr, "\n");
  }

 private:
  std::size_t total_;
  bool tty_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
};

Status write_file(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  return out ? Status::ok() : Status::invalid(fmt::format("{}: cannot write the file", file.string()));
}

constexpr const char* kEvalMarker = ".hanav_eval";

// Removes the folders under `dir` that are neither in `keep` nor above one of them.
void remove_stale_runs(const std::filesystem::path& dir, const std::set<std::filesystem::path>& keep) {
  std::error_code ec;
  std::vector<std::filesystem::path> children;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.is_directory(ec)) children.push_back(e.path().lexically_normal());
  for (const std::filesystem::path& child : children) {
    if (keep.count(child) != 0) continue;
    const std::string prefix = child.string() + "/";
    const bool above = std::any_of(keep.begin(), keep.end(), [&](const auto& k) { return k.string().rfind(prefix, 0) == 0; });
    if (above) {
      remove_stale_runs(child, keep);
    } else {
      std::filesystem::remove_all(child, ec);
    }
  }
}

std::string run_folder(const std::string& scenario, const std::string& pipeline, std::uint64_t seed) {
  return fmt::format("runs/{}/{}/seed_{}", scenario, pipeline, seed);
}

}  // namespace

int run_eval(const GlobalOptions& options, const EvalCommandOptions& eval_options) {
  PluginRegistry registry;
  if (!load_plugins(options, registry)) return 2;
  // Many episodes: every plugin's info line (e.g. "loaded map ...") would drown the progress bar.
  if (log::level() == LogLevel::kInfo) log::set_level(LogLevel::kWarn);
  Diagnostics diagnostics;
  SplitOverrides overrides;
  split_overrides(eval_options.sets, overrides, diagnostics);
  std::vector<Variant> variants;
  parse_variants(eval_options.variants, variants, diagnostics);
  ScratchDir scratch;
  std::vector<LoadedScenario> scenarios;
  std::vector<std::vector<PipelineRun>> pipelines;  // per scenario
  for (const std::string& file : eval_options.scenarios) {
    if (!diagnostics.empty()) break;
    std::optional<LoadedScenario> loaded = load_scenario_for_run(file, overrides.scenario, registry, scratch.path(), diagnostics);
    if (!loaded) continue;
    std::vector<PipelineRun> runs;
    const std::vector<std::string> files = eval_options.pipelines.empty() ? std::vector<std::string>{""} : eval_options.pipelines;
    for (const std::string& p : files) {
      if (variants.empty()) {
        if (auto spec = load_pipeline_for(*loaded, p, overrides.pipeline, registry, diagnostics))
          runs.push_back({std::move(*spec), "", {}, true});
        continue;
      }
      for (const Variant& v : variants) {
        std::vector<Override> all = overrides.pipeline;
        all.insert(all.end(), v.overrides.begin(), v.overrides.end());
        if (auto spec = load_pipeline_for(*loaded, p, all, registry, diagnostics))
          runs.push_back({std::move(*spec), v.name, v.texts, true});
      }
    }
    for (PipelineRun& run : runs) {
      run.label = run.label.empty() ? run.spec.name : run.spec.name + "/" + run.label;
      run.thread_safe = runs_in_threads(run.spec, registry);
    }
    scenarios.push_back(std::move(*loaded));
    pipelines.push_back(std::move(runs));
  }
  if (!diagnostics.empty()) {
    fmt::print(stderr, "{}", diagnostics.format());
    return 2;
  }

  std::vector<Job> jobs;
  for (std::size_t s = 0; s < scenarios.size(); ++s)
    for (std::size_t p = 0; p < pipelines[s].size(); ++p)
      for (int k = 0; k < eval_options.repetitions; ++k)
        jobs.push_back({s, p, scenarios[s].scenario.run.seed + static_cast<std::uint64_t>(k), !pipelines[s][p].thread_safe});
  const std::filesystem::path out_dir = eval_options.out;
  // A folder that holds an earlier hanav evaluation (its marker file): once this one has written
  // its files, the run folders it did not write go, so the folder is this evaluation's only (stale
  // run folders of other scenarios stayed before). Another non-empty folder is only warned about.
  const bool earlier = std::filesystem::exists(out_dir / kEvalMarker);
  if (earlier) {
    log::warn("eval: {} holds an earlier evaluation; it is replaced (its other run folders go once this one is written)",
              out_dir.string());
  } else if (std::error_code ec; std::filesystem::is_directory(out_dir, ec) && !std::filesystem::is_empty(out_dir, ec)) {
    log::warn("eval: {} is not empty and holds no hanav evaluation; files with the names eval writes are replaced",
              out_dir.string());
  }
  std::vector<Result> results(jobs.size());
  JobQueue queue(jobs);
  Progress progress(jobs.size());
  const auto worker = [&] {
    for (std::optional<std::size_t> taken = queue.take(); taken; taken = queue.take()) {
      const std::size_t i = *taken;
      const Job& job = jobs[i];
      const LoadedScenario& sc = scenarios[job.scenario];
      const PipelineRun& pipeline = pipelines[job.scenario][job.pipeline];
      RunOutcome outcome;
      Result& r = results[i];
      const auto t0 = std::chrono::steady_clock::now();
      r.status = run_once(sc, pipeline.spec, registry, job.seed, outcome);
      queue.done(i);
      r.simulated_s = outcome.log.end_time;
      if (r.status) {
        r.status = write_run_files(outcome, sc.world.map, out_dir / run_folder(sc.scenario.name, pipeline.label, job.seed));
        r.record = {sc.scenario.name, pipeline.label, pipeline.overrides, job.seed, outcome.metrics, outcome.expectations_held,
                    sim::to_string(outcome.log.end)};
        r.end_reason = outcome.log.end_reason;
        r.expectations = std::move(outcome.expectations);
      }
      r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      progress.tick();
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const unsigned threads = static_cast<unsigned>(std::min<std::size_t>(
      jobs.size(), eval_options.jobs > 0 ? static_cast<unsigned>(eval_options.jobs) : cores));
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  std::vector<eval::RunRecord> records;
  std::vector<eval::ReportRun> report_runs;
  int failures = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (!results[i].status) {
      log::error("{} seed {}: {}", scenarios[jobs[i].scenario].scenario.name, jobs[i].seed, results[i].status.message());
      ++failures;
      continue;
    }
    records.push_back(results[i].record);
    const std::string folder = run_folder(results[i].record.scenario, results[i].record.pipeline, results[i].record.seed);
    report_runs.push_back({results[i].record, results[i].end_reason, results[i].expectations, folder + "/timeseries.svg",
                           folder + "/trajectory.svg", folder,
                           std::filesystem::exists(out_dir / folder / "beliefs.svg") ? folder + "/beliefs.svg" : std::string()});
  }
  double wall = 0.0, simulated = 0.0;
  for (const Result& r : results) wall += r.wall_s, simulated += r.simulated_s;
  const std::vector<eval::GroupSummary> groups = eval::aggregate(records);
  const std::string json = eval::summary_json(groups);
  // The humans every row was measured against, beside the table (the scenario files' models and
  // parameters with the defaults filled in).
  std::string humans = "\n## Simulated humans\n\n";
  for (const LoadedScenario& sc : scenarios) humans += scenario::humans_markdown(sc.scenario);
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"summary.md", eval::summary_markdown(groups) + humans},
           {"summary.csv", eval::summary_csv(groups)},
           {"summary.json", json},
           {"report.html", eval::report_html(groups, report_runs, "hanav eval")}}) {
    if (Status s = write_file(out_dir / name, text); !s) {
      log::error("{}", s.message());
      return 2;
    }
  }
  std::set<std::filesystem::path> written;
  for (const Job& job : jobs) {
    const LoadedScenario& sc = scenarios[job.scenario];
    written.insert((out_dir / run_folder(sc.scenario.name, pipelines[job.scenario][job.pipeline].label, job.seed)).lexically_normal());
  }
  if (earlier) remove_stale_runs(out_dir / "runs", written);
  if (Status s = write_file(out_dir / kEvalMarker, "written by hanav eval: an earlier evaluation here is replaced by the next\n");
      !s) {
    log::warn("{}", s.message());
  }
  if (eval_options.json) {
    fmt::print("{}\n", json);
  } else {
    fmt::print("{}", eval::summary_markdown(groups));
  }
  fmt::print(stderr, "{:.0f} s simulated in {:.1f} s of run time on {} threads: {:.1f}x real time per run\n", simulated, wall, threads,
             wall > 0.0 ? simulated / wall : 0.0);
  fmt::print(stderr, "{} runs; summary.md (with the simulated humans' models and parameters), summary.csv, summary.json and report.html in {}\n",
             records.size(), out_dir.string());
  return failures == 0 ? 0 : 2;
}

}  // namespace hanav::framework::app
