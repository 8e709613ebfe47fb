// record.json of a run folder (run_record_io.hpp).
#include "framework/eval/run_record_io.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "framework/eval/log_io.hpp"

namespace hanav::framework::eval {

namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

Json exact(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

double number_of(const Json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();  // throws on anything else: a parse error
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  throw std::invalid_argument("not a number: " + s);
}

PlanningMode mode_of(const std::string& name) {
  for (PlanningMode m : {PlanningMode::kSingleBand, PlanningMode::kDualBand, PlanningMode::kVelObs, PlanningMode::kBackoff})
    if (name == to_string(m)) return m;
  throw std::invalid_argument("unknown mode " + name);
}

Json metrics_json(const EpisodeMetrics& m) {
  Json j;
  j["success"] = m.success;
  j["collisions"] = m.collisions;
  for (const auto& [key, value] : std::initializer_list<std::pair<const char*, double>>{
           {"time_to_goal", m.time_to_goal}, {"path_length", m.path_length}, {"path_efficiency", m.path_efficiency},
           {"min_human_distance", m.min_human_distance}, {"min_clearance", m.min_clearance},
           {"mean_clearance", m.mean_clearance}, {"intimate_pct", m.intimate_pct}, {"personal_pct", m.personal_pct},
           {"social_pct", m.social_pct}, {"min_ttc", m.min_ttc}, {"ttc_below_5s_pct", m.ttc_below_5s_pct},
           {"time_not_moving", m.time_not_moving}, {"mean_jerk", m.mean_jerk}, {"heading_changes", m.heading_changes},
           {"human_delay", m.human_delay}, {"cycle_ms_median", m.cycle_ms.median}, {"cycle_ms_p95", m.cycle_ms.p95},
           {"cycle_ms_p99", m.cycle_ms.p99}, {"cycle_ms_max", m.cycle_ms.max},
           {"solver_iterations_median", m.solver_iterations.median}, {"solver_iterations_max", m.solver_iterations.max}})
    j[key] = exact(value);
  j["human_delays"] = Json::array();
  for (const HumanDelay& d : m.human_delays)
    j["human_delays"].push_back({{"id", d.id}, {"with_robot", exact(d.with_robot)}, {"without_robot", exact(d.without_robot)},
                                 {"delay", exact(d.delay)}});
  j["modes"] = Json::array();
  for (const ModeSegment& s : m.modes)
    j["modes"].push_back({{"mode", to_string(s.mode)}, {"start", exact(s.start)}, {"duration", exact(s.duration)}});
  return j;
}

EpisodeMetrics metrics_of(const Json& j) {
  EpisodeMetrics m;
  m.success = j.at("success").get<bool>();
  m.collisions = j.at("collisions").get<int>();
  for (const auto& [key, field] : std::initializer_list<std::pair<const char*, double*>>{
           {"time_to_goal", &m.time_to_goal}, {"path_length", &m.path_length}, {"path_efficiency", &m.path_efficiency},
           {"min_human_distance", &m.min_human_distance}, {"min_clearance", &m.min_clearance},
           {"mean_clearance", &m.mean_clearance}, {"intimate_pct", &m.intimate_pct}, {"personal_pct", &m.personal_pct},
           {"social_pct", &m.social_pct}, {"min_ttc", &m.min_ttc}, {"ttc_below_5s_pct", &m.ttc_below_5s_pct},
           {"time_not_moving", &m.time_not_moving}, {"mean_jerk", &m.mean_jerk}, {"heading_changes", &m.heading_changes},
           {"human_delay", &m.human_delay}, {"cycle_ms_median", &m.cycle_ms.median}, {"cycle_ms_p95", &m.cycle_ms.p95},
           {"cycle_ms_p99", &m.cycle_ms.p99}, {"cycle_ms_max", &m.cycle_ms.max},
           {"solver_iterations_median", &m.solver_iterations.median}, {"solver_iterations_max", &m.solver_iterations.max}})
    *field = number_of(j.at(key));
  for (const Json& d : j.at("human_delays"))
    m.human_delays.push_back({d.at("id").get<int>(), number_of(d.at("with_robot")), number_of(d.at("without_robot")),
                              number_of(d.at("delay"))});
  for (const Json& s : j.at("modes"))
    m.modes.push_back({mode_of(s.at("mode").get<std::string>()), number_of(s.at("start")), number_of(s.at("duration"))});
  return m;
}

}  // namespace

std::string stored_run_json(const StoredRun& run) {
  Json j;
  j["format"] = "hanav-run-record";
  j["version"] = 1;
  j["eval_id"] = run.eval_id;
  j["scenario"] = run.record.scenario;
  j["pipeline"] = run.record.pipeline;
  j["overrides"] = run.record.overrides;
  j["seed"] = run.record.seed;
  j["end"] = run.record.end;
  j["end_reason"] = run.end_reason;
  j["expectations_held"] = run.record.expectations_held;
  j["expectations"] = Json::array();
  for (const ExpectationResult& e : run.expectations) j["expectations"].push_back({{"name", e.name}, {"held", e.held}, {"detail", e.detail}});
  j["metrics"] = metrics_json(run.record.metrics);
  j["wall_s"] = exact(run.wall_s);
  j["simulated_s"] = exact(run.simulated_s);
  j["files"] = Json::array();
  for (const RunFileSize& f : run.files) j["files"].push_back({{"name", f.name}, {"bytes", f.bytes}});
  return j.dump(1, ' ', false, Json::error_handler_t::replace) + "\n";
}

Status parse_stored_run(const std::string& text, StoredRun& out) {
  const Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Status::invalid("not a JSON object (truncated?)");
  try {
    if (j.at("format") != "hanav-run-record" || j.at("version") != 1) return Status::invalid("not a hanav run record of version 1");
    StoredRun r;
    r.eval_id = j.at("eval_id").get<std::string>();
    r.record.scenario = j.at("scenario").get<std::string>();
    r.record.pipeline = j.at("pipeline").get<std::string>();
    r.record.overrides = j.at("overrides").get<std::vector<std::string>>();
    r.record.seed = j.at("seed").get<std::uint64_t>();
    r.record.end = j.at("end").get<std::string>();
    r.end_reason = j.at("end_reason").get<std::string>();
    r.record.expectations_held = j.at("expectations_held").get<bool>();
    for (const Json& e : j.at("expectations"))
      r.expectations.push_back({e.at("name").get<std::string>(), e.at("held").get<bool>(), e.at("detail").get<std::string>()});
    r.record.metrics = metrics_of(j.at("metrics"));
    r.wall_s = number_of(j.at("wall_s"));
    r.simulated_s = number_of(j.at("simulated_s"));
    for (const Json& f : j.at("files")) r.files.push_back({f.at("name").get<std::string>(), f.at("bytes").get<std::uintmax_t>()});
    out = std::move(r);
  } catch (const std::exception& e) {
    return Status::invalid(fmt::format("a key is missing or has the wrong type ({})", e.what()));
  }
  return Status::ok();
}

Status write_stored_run(const fs::path& folder, StoredRun run) {
  std::error_code ec;
  run.files.clear();
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file(ec) || name == kRunRecordFile || name.ends_with(".tmp")) continue;
    run.files.push_back({name, entry.file_size(ec)});
  }
  if (ec) return Status::invalid(fmt::format("{}: cannot list the run folder: {}", folder.string(), ec.message()));
  std::sort(run.files.begin(), run.files.end(), [](const RunFileSize& a, const RunFileSize& b) { return a.name < b.name; });
  return write_text_file(folder / kRunRecordFile, stored_run_json(run));  // a new file renamed into place
}

Status read_stored_run(const fs::path& folder, StoredRun& out) {
  const fs::path file = folder / kRunRecordFile;
  std::ifstream in(file, std::ios::binary);
  if (!in) return Status::invalid(fmt::format("{}: incomplete run: no {} (the run did not finish)", folder.string(), kRunRecordFile));
  std::ostringstream text;
  text << in.rdbuf();
  if (Status s = parse_stored_run(text.str(), out); !s) return Status::invalid(fmt::format("{}: {}", file.string(), s.message()));
  for (const RunFileSize& f : out.files) {
    std::error_code ec;
    const std::uintmax_t bytes = fs::file_size(folder / f.name, ec);
    if (ec) return Status::invalid(fmt::format("{}: incomplete run: {} is missing", folder.string(), f.name));
    if (bytes != f.bytes)
      return Status::invalid(fmt::format("{}: truncated or changed run: {} has {} bytes, {} when written", folder.string(), f.name, bytes, f.bytes));
  }
  return Status::ok();
}

}  // namespace hanav::framework::eval
