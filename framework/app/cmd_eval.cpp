// `hanav eval SCENARIO... [--pipeline P]... [--variant NAME:K=V,...]... [--repetitions N] [--out DIR] [--jobs N]
// [--set k=v]... [--json]`: scenarios × pipelines × variants × repetitions (seed + k), in parallel over the
// cores; summary.md/csv/json, per-run files and plots, report.html. --json prints summary.json to standard
// output. Runs whose pipeline uses a plugin that is not thread-safe (SolverCapabilities::thread_safe) never
// run at the same time as each other; the others run beside them.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "framework/app/commands.hpp"
#include "framework/app/eval_shards.hpp"
#include "framework/app/scenario_runs.hpp"
#include "framework/app/scratch_dir.hpp"
#include "framework/app/variants.hpp"
#include "framework/core/log.hpp"
#include "framework/eval/log_io.hpp"
#include "framework/eval/report.hpp"
#include "framework/eval/run_record_io.hpp"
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

// One run of the evaluation: done now, taken from an earlier attempt (--resume), or failed.
struct Result {
  Status status;
  bool resumed = false;
  eval::StoredRun run;  // wall_s: this run's wall time (episode, companion run, files)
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

std::string read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The summaries and the report of an evaluation from its runs in run-list order (`folders`: each
// run's folder relative to `out_dir`), and the table on standard output. The same for one machine
// and for merged shards.
Status write_evaluation(const std::filesystem::path& out_dir, const std::vector<const eval::StoredRun*>& runs,
                        const std::vector<std::string>& folders, const std::string& humans_markdown, bool json_out) {
  std::vector<eval::RunRecord> records;
  std::vector<eval::ReportRun> report_runs;
  std::error_code ec;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    records.push_back(runs[i]->record);
    const std::string& folder = folders[i];
    report_runs.push_back({runs[i]->record, runs[i]->end_reason, runs[i]->expectations, folder + "/timeseries.svg",
                           folder + "/trajectory.svg", folder,
                           std::filesystem::exists(out_dir / folder / "beliefs.svg", ec) ? folder + "/beliefs.svg" : std::string()});
  }
  const std::vector<eval::GroupSummary> groups = eval::aggregate(records);
  const std::string json = eval::summary_json(groups);
  std::filesystem::create_directories(out_dir, ec);
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"summary.md", eval::summary_markdown(groups) + humans_markdown},
           {"summary.csv", eval::summary_csv(groups)},
           {"summary.json", json},
           {"report.html", eval::report_html(groups, report_runs, "hanav eval")}}) {
    if (Status s = eval::write_text_file(out_dir / name, text); !s) return s;
  }
  if (json_out) {
    fmt::print("{}\n", json);
  } else {
    fmt::print("{}", eval::summary_markdown(groups));
  }
  return Status::ok();
}

// `hanav eval --merge DIR... --out OUT`: the shards' manifests must be one evaluation (same id,
// version and shard count, every shard once, every run once), every run folder complete.
int merge_eval(const EvalCommandOptions& options) {
  namespace fs = std::filesystem;
  const fs::path out_dir = options.out;
  struct Shard {
    ShardManifest manifest;
    fs::path file;
    fs::path dir;
  };
  std::vector<Shard> shards;
  std::vector<std::string> problems;
  for (const std::string& dir : options.merge) {
    std::vector<ShardManifest> manifests;
    std::vector<fs::path> files;
    if (Status s = read_manifests(dir, manifests, files); !s) {
      problems.push_back(s.message());
      continue;
    }
    if (manifests.empty()) problems.push_back(fmt::format("{}: no shard manifest (shard_K_of_N.json) in it", dir));
    for (std::size_t i = 0; i < manifests.size(); ++i) shards.push_back({std::move(manifests[i]), files[i], dir});
  }
  if (!problems.empty() || shards.empty()) {
    for (const std::string& p : problems) log::error("eval --merge: {}", p);
    return 2;
  }
  const Shard& first = shards.front();
  std::map<int, const Shard*> by_index;
  for (const Shard& sh : shards) {
    const ShardManifest& m = sh.manifest;
    const std::string where = sh.file.string();
    if (m.hanav_version != first.manifest.hanav_version) {
      problems.push_back(fmt::format("{}: written by hanav {}, {} by hanav {}", where, m.hanav_version, first.file.string(),
                                     first.manifest.hanav_version));
    } else if (m.eval_id != first.manifest.eval_id) {
      std::string why = "other inputs";
      for (std::size_t i = 0; i < std::max(m.inputs.size(), first.manifest.inputs.size()); ++i) {
        if (i >= m.inputs.size() || i >= first.manifest.inputs.size()) {
          why = "another number of inputs";
          break;
        }
        const ManifestInput &a = m.inputs[i], &b = first.manifest.inputs[i];
        if (a.name != b.name || a.hash != b.hash) {
          why = fmt::format("{} {} (hash {}) where the other has {} (hash {})", a.what, a.name, a.hash, b.name, b.hash);
          break;
        }
      }
      if (why == "other inputs" && m.arguments != first.manifest.arguments)
        why = fmt::format("other arguments ({} against {})", fmt::join(m.arguments, " "), fmt::join(first.manifest.arguments, " "));
      if (why == "other inputs" && m.plugins != first.manifest.plugins) why = "other plugins or plugin versions";
      problems.push_back(fmt::format("{}: not the evaluation of {}: {}", where, first.file.string(), why));
    } else if (m.shards != first.manifest.shards) {
      problems.push_back(fmt::format("{}: one of {} shards, {} is one of {}", where, m.shards, first.file.string(), first.manifest.shards));
    } else if (auto [it, added] = by_index.emplace(m.shard, &sh); !added) {
      problems.push_back(fmt::format("shard {}/{} given twice: {} and {}", m.shard, m.shards, it->second->file.string(), where));
    }
  }
  if (problems.empty()) {
    for (int k = 1; k <= first.manifest.shards; ++k)
      if (by_index.count(k) == 0) problems.push_back(fmt::format("shard {}/{} is missing", k, first.manifest.shards));
  }
  // Every run of the evaluation exactly once.
  const std::size_t total = first.manifest.total_runs;
  std::vector<const Shard*> owner(total, nullptr);
  std::vector<std::string> folders(total);
  if (problems.empty()) {
    for (const auto& [k, sh] : by_index) {
      for (const ManifestRun& r : sh->manifest.runs) {
        if (r.job >= total) {
          problems.push_back(fmt::format("{}: run {} is beyond the evaluation's {} runs", sh->file.string(), r.job, total));
        } else if (const fs::path rel(r.folder); !r.folder.starts_with("runs/") || rel.is_absolute() ||
                   std::any_of(rel.begin(), rel.end(), [](const fs::path& part) { return part == ".." || part == "."; })) {
          problems.push_back(fmt::format("{}: run {} has the folder '{}', not one under runs/", sh->file.string(), r.job, r.folder));
        } else if (owner[r.job] != nullptr) {
          problems.push_back(fmt::format("run {} ({}) is in two shards: {} and {}", r.job, r.folder, owner[r.job]->file.string(),
                                         sh->file.string()));
        } else {
          owner[r.job] = sh;
          folders[r.job] = r.folder;
        }
      }
    }
    for (std::size_t j = 0; j < total && problems.empty(); ++j)
      if (owner[j] == nullptr) problems.push_back(fmt::format("run {} of {} is in no shard", j, total));
    std::map<std::string, std::size_t> folder_job;
    for (std::size_t j = 0; j < total && problems.empty(); ++j) {
      if (auto [it, added] = folder_job.emplace(folders[j], j); !added)
        problems.push_back(fmt::format("runs {} and {} have one folder, {}", it->second, j, folders[j]));
    }
  }
  // Every run folder complete, then linked into the output.
  std::vector<eval::StoredRun> stored(problems.empty() ? total : 0);
  for (std::size_t j = 0; j < stored.size(); ++j) {
    const fs::path folder = owner[j]->dir / folders[j];
    if (Status s = eval::read_stored_run(folder, stored[j]); !s) {
      problems.push_back(s.message());
    } else if (stored[j].eval_id != first.manifest.eval_id) {
      problems.push_back(fmt::format("{}: a run of another evaluation ({} is not {})", folder.string(), stored[j].eval_id, first.manifest.eval_id));
    } else if (run_folder(stored[j].record.scenario, stored[j].record.pipeline, stored[j].record.seed) != folders[j]) {
      problems.push_back(fmt::format("{}: its record is of {} / {} / seed {}, not of this folder", folder.string(),
                                     stored[j].record.scenario, stored[j].record.pipeline, stored[j].record.seed));
    }
  }
  if (!problems.empty()) {
    for (const std::string& p : problems) log::error("eval --merge: {}", p);
    return 2;
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  for (std::size_t j = 0; j < total; ++j) {
    const fs::path from = owner[j]->dir / folders[j], to = out_dir / folders[j];
    if (fs::exists(to, ec) && fs::equivalent(from, to, ec)) continue;  // merging in place
    if (Status s = link_run_folder(from, to); !s) {
      log::error("eval --merge: {}", s.message());
      return 2;
    }
  }
  std::vector<const eval::StoredRun*> runs;
  for (const eval::StoredRun& r : stored) runs.push_back(&r);
  if (Status s = write_evaluation(out_dir, runs, folders, first.manifest.humans_markdown, options.json); !s) {
    log::error("{}", s.message());
    return 2;
  }
  (void)eval::write_text_file(out_dir / kEvalMarker, "written by hanav eval: an earlier evaluation here is replaced by the next\n");
  fmt::print(stderr, "{} runs of {} shards merged; summary.md, summary.csv, summary.json and report.html in {}\n", total,
             first.manifest.shards, out_dir.string());
  return 0;
}

}  // namespace

int run_eval(const GlobalOptions& options, const EvalCommandOptions& eval_options) {
  namespace fs = std::filesystem;
  if (!eval_options.merge.empty()) {
    if (!eval_options.scenarios.empty() || !eval_options.shard.empty() || eval_options.resume) {
      log::error("eval --merge takes shard folders only (no scenario files, --shard or --resume)");
      return 2;
    }
    return merge_eval(eval_options);
  }
  if (eval_options.scenarios.empty()) {
    log::error("eval: give scenario files (or --merge SHARD_FOLDER...)");
    return 2;
  }
  ShardSpec shard;
  if (std::string error; !eval_options.shard.empty() && !parse_shard(eval_options.shard, shard, error)) {
    log::error("{}", error);
    return 2;
  }
  const bool sharded = !eval_options.shard.empty();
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
  ShardManifest manifest;                           // what decides the results: the evaluation's id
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
    manifest.inputs.push_back({"scenario", fs::path(file).filename().string(), content_hash(read_bytes(file))});
    const Costmap& map = loaded->world.map;
    const GridGeometry& g = map.geometry();
    manifest.inputs.push_back({"map", loaded->scenario.name,
                               content_hash(fmt::format("{} {} {} {} {} ", g.size_x, g.size_y, g.resolution, g.origin_x, g.origin_y) +
                                            std::string(map.cells().begin(), map.cells().end()))});
    for (const PipelineRun& run : runs) {
      if (!run.spec.file.empty()) manifest.inputs.push_back({"pipeline", run.spec.file.filename().string(), content_hash(read_bytes(run.spec.file))});
    }
    scenarios.push_back(std::move(*loaded));
    pipelines.push_back(std::move(runs));
  }
  if (!diagnostics.empty()) {
    fmt::print(stderr, "{}", diagnostics.format());
    return 2;
  }

  std::vector<Job> jobs;
  std::vector<double> costs;  // expected cost of each run: its scenario's timeout
  std::vector<std::string> folders;
  for (std::size_t s = 0; s < scenarios.size(); ++s)
    for (std::size_t p = 0; p < pipelines[s].size(); ++p)
      for (int k = 0; k < eval_options.repetitions; ++k) {
        jobs.push_back({s, p, scenarios[s].scenario.run.seed + static_cast<std::uint64_t>(k), !pipelines[s][p].thread_safe});
        costs.push_back(scenarios[s].scenario.run.timeout);
        folders.push_back(run_folder(scenarios[s].scenario.name, pipelines[s][p].label, jobs.back().seed));
      }
  // Every run needs a folder of its own: two pipelines with one name (or a scenario given twice)
  // would write into each other's files, and merge and resume would count one run twice.
  {
    std::map<std::string, std::size_t> first_job;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      const std::string& spec_name = pipelines[jobs[i].scenario][jobs[i].pipeline].spec.name;
      if (spec_name.empty() || spec_name == "." || spec_name == ".." || spec_name.find_first_of("/\\") != std::string::npos) {
        log::error("eval: pipeline name '{}' cannot name a run folder (no '/', '\\', '.' or '..')", spec_name);
        return 2;
      }
      const auto [it, added] = first_job.emplace(folders[i], i);
      if (!added) {
        const Job& a = jobs[it->second];
        const Job& b = jobs[i];
        log::error("eval: two runs would share the folder {}: {} with {} and {} with {} (give each pipeline its own `name:`, "
                   "each scenario file once)",
                   folders[i], eval_options.scenarios[a.scenario], pipelines[a.scenario][a.pipeline].spec.file.string(),
                   eval_options.scenarios[b.scenario], pipelines[b.scenario][b.pipeline].spec.file.string());
        return 2;
      }
    }
  }
  manifest.hanav_version = HANAV_VERSION_STRING;
  manifest.arguments.push_back(fmt::format("--repetitions {}", eval_options.repetitions));
  for (const std::string& a : eval_options.sets) manifest.arguments.push_back("--set " + a);
  for (const std::string& a : eval_options.variants) manifest.arguments.push_back("--variant " + a);
  for (const RegisteredPlugin* p : registry.list())
    manifest.plugins.push_back(fmt::format("{} {} {}", to_string(p->descriptor.kind), p->descriptor.name, p->descriptor.version));
  std::string identity = manifest.hanav_version + "\n";
  for (const ManifestInput& i : manifest.inputs) identity += i.what + " " + i.name + " " + i.hash + "\n";
  for (const std::string& a : manifest.arguments) identity += a + "\n";
  for (const std::string& p : manifest.plugins) identity += p + "\n";
  manifest.eval_id = content_hash(identity);
  manifest.total_runs = jobs.size();
  manifest.shard = shard.index;
  manifest.shards = shard.count;
  manifest.humans_markdown = "\n## Simulated humans\n\n";
  for (const LoadedScenario& sc : scenarios) manifest.humans_markdown += scenario::humans_markdown(sc.scenario);

  // This machine's runs: all of them, or the shard's.
  std::vector<std::size_t> mine;
  const std::vector<int> shard_of = assign_shards(costs, shard.count);
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (!sharded || shard_of[i] == shard.index - 1) mine.push_back(i);

  const fs::path out_dir = eval_options.out;
  // A folder that holds an earlier hanav evaluation (its marker file): once this one has written
  // its files, the run folders it did not write go, so the folder is this evaluation's only (stale
  // run folders of other scenarios stayed before). Another non-empty folder is only warned about.
  // Shards (which may share a folder) and --resume leave other folders alone.
  std::error_code out_ec;
  const bool earlier = !sharded && !eval_options.resume && fs::exists(out_dir / kEvalMarker, out_ec);
  if (earlier) {
    log::warn("eval: {} holds an earlier evaluation; it is replaced (its other run folders go once this one is written)",
              out_dir.string());
  } else if (std::error_code ec; !sharded && !eval_options.resume && fs::is_directory(out_dir, ec) && !fs::is_empty(out_dir, ec)) {
    log::warn("eval: {} is not empty and holds no hanav evaluation; files with the names eval writes are replaced",
              out_dir.string());
  }
  std::vector<Result> results(jobs.size());
  std::vector<Job> to_run;
  std::vector<std::size_t> to_run_index;
  for (const std::size_t i : mine) {
    if (eval_options.resume) {
      eval::StoredRun earlier_run;
      if (eval::read_stored_run(out_dir / folders[i], earlier_run) && earlier_run.eval_id == manifest.eval_id &&
          earlier_run.record.seed == jobs[i].seed &&
          run_folder(earlier_run.record.scenario, earlier_run.record.pipeline, earlier_run.record.seed) == folders[i]) {
        results[i].resumed = true;
        results[i].run = std::move(earlier_run);
        continue;
      }
    }
    to_run.push_back(jobs[i]);
    to_run_index.push_back(i);
  }
  if (eval_options.resume)
    log::warn("eval --resume: {} of {} runs complete from before, {} to run", mine.size() - to_run.size(), mine.size(), to_run.size());
  JobQueue queue(to_run);
  Progress progress(std::max<std::size_t>(to_run.size(), 1));
  const auto worker = [&] {
    for (std::optional<std::size_t> taken = queue.take(); taken; taken = queue.take()) {
      const std::size_t i = to_run_index[*taken];
      const Job& job = jobs[i];
      const LoadedScenario& sc = scenarios[job.scenario];
      const PipelineRun& pipeline = pipelines[job.scenario][job.pipeline];
      RunOutcome outcome;
      Result& r = results[i];
      const auto t0 = std::chrono::steady_clock::now();
      r.status = run_once(sc, pipeline.spec, registry, job.seed, outcome);
      queue.done(*taken);
      r.run.simulated_s = outcome.log.end_time;
      if (r.status) {
        r.status = write_run_files(outcome, sc.world.map, out_dir / folders[i]);
        r.run.eval_id = manifest.eval_id;
        r.run.record = {sc.scenario.name, pipeline.label, pipeline.overrides, job.seed, outcome.metrics, outcome.expectations_held,
                        sim::to_string(outcome.log.end)};
        r.run.end_reason = outcome.log.end_reason;
        r.run.expectations = std::move(outcome.expectations);
      }
      r.run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      // Last: the record that says the run folder is complete (--resume, --merge).
      if (r.status) r.status = eval::write_stored_run(out_dir / folders[i], r.run);
      progress.tick();
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const unsigned threads = static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(
      to_run.size(), eval_options.jobs > 0 ? static_cast<unsigned>(eval_options.jobs) : cores)));
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads && !to_run.empty(); ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();

  int failures = 0;
  std::vector<const eval::StoredRun*> runs;
  std::vector<std::string> run_folders;
  double wall = 0.0, simulated = 0.0;
  for (const std::size_t i : mine) {
    if (!results[i].resumed && !results[i].status) {
      log::error("{} seed {}: {}", scenarios[jobs[i].scenario].scenario.name, jobs[i].seed, results[i].status.message());
      ++failures;
      continue;
    }
    runs.push_back(&results[i].run);
    run_folders.push_back(folders[i]);
    if (!results[i].resumed) wall += results[i].run.wall_s, simulated += results[i].run.simulated_s;
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (sharded) {
    for (const std::size_t i : mine) {
      manifest.runs.push_back({i, folders[i]});
      manifest.seeds.push_back(jobs[i].seed);
    }
    if (failures > 0) {
      log::error("shard {}/{}: {} runs failed; no manifest written (re-run it, with --resume to keep the finished runs)",
                 shard.index, shard.count, failures);
      return 2;
    }
    if (Status s = eval::write_text_file(out_dir / manifest_name(shard.index, shard.count), manifest_json(manifest)); !s) {
      log::error("{}", s.message());
      return 2;
    }
    fmt::print(stderr, "{:.0f} s simulated in {:.1f} s of run time on {} threads\n", simulated, wall, threads);
    fmt::print("shard {}/{}: {} of {} runs in {} ({}); merge all shards with: hanav eval --merge FOLDER... --out DIR\n",
               shard.index, shard.count, mine.size(), jobs.size(), out_dir.string(), manifest_name(shard.index, shard.count));
    return 0;
  }
  if (Status s = write_evaluation(out_dir, runs, run_folders, manifest.humans_markdown, eval_options.json); !s) {
    log::error("{}", s.message());
    return 2;
  }
  std::set<fs::path> written;
  for (const std::string& folder : folders) written.insert((out_dir / folder).lexically_normal());
  if (earlier) remove_stale_runs(out_dir / "runs", written);
  if (Status s = eval::write_text_file(out_dir / kEvalMarker, "written by hanav eval: an earlier evaluation here is replaced by the next\n");
      !s) {
    log::warn("{}", s.message());
  }
  fmt::print(stderr, "{:.0f} s simulated in {:.1f} s of run time on {} threads: {:.1f}x real time per run\n", simulated, wall, threads,
             wall > 0.0 ? simulated / wall : 0.0);
  fmt::print(stderr, "{} runs; summary.md (with the simulated humans' models and parameters), summary.csv, summary.json and report.html in {}\n",
             runs.size(), out_dir.string());
  return failures == 0 ? 0 : 2;
}

}  // namespace hanav::framework::app
