// The `replay:` block of a scenario file (real pedestrian tracks, ETH/UCY format) and the replayed
// humans it stands for: which people are chosen, where they start, and the `replay` model's params.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/scenario/scenario_detail.hpp"

namespace hanav::framework::scenario::detail {
namespace {

// The type each replay parameter has (the `replay` plugin's schema must agree, or its Params
// accessors would abort at configure time).
ParamType replay_param_type(const std::string& name) {
  if (name == "person_id" || name == "start_frame") return ParamType::kInt;
  if (name == "translate") return ParamType::kRealList;
  if (name == "file") return ParamType::kPath;
  return ParamType::kReal;
}

// The registered `replay` model must take exactly the parameters expand_humans fills in.
void check_replay_model(const YAML::Node& at, const Fields& fields, const PluginRegistry& registry) {
  const RegisteredPlugin* model = registry.find(PluginKind::kHumanModel, "replay");
  if (model == nullptr) {
    fields.error(
        at, "replay",
        fmt::format("the replay block needs the `replay` human_model plugin ({})", known_human_models(registry)));
    return;
  }
  const ParamSchema& schema = model->descriptor.schema;
  std::vector<std::string> problems;
  for (const char* name : kReplayParams) {
    const ParamSpec* spec = schema.find(name);
    const ParamType want = replay_param_type(name);
    const bool compatible =
        spec != nullptr && (spec->type == want || (want == ParamType::kPath && spec->type == ParamType::kString));
    if (!compatible) problems.push_back(fmt::format("'{}' ({})", name, to_string(want)));
  }
  for (const ParamSpec& spec : schema.specs()) {
    if (std::find_if(std::begin(kReplayParams), std::end(kReplayParams),
                     [&](const char* n) { return spec.name == n; }) == std::end(kReplayParams)) {
      problems.push_back(fmt::format("no '{}'", spec.name));
    }
  }
  if (!problems.empty()) {
    fields.error(at, "replay",
                 fmt::format("the registered `replay` model's parameters do not match what the scenario fills in "
                             "(expected exactly file, person_id, frame_period, start_frame, translate, rotate; "
                             "mismatched: {})",
                             fmt::join(problems, ", ")));
  }
}

Point2D transformed(const Replay& r, double x, double y) {
  // Rotation about the data origin, then the translation (spec/scenario.md `transform`).
  const double c = std::cos(r.rotate);
  const double s = std::sin(r.rotate);
  return {c * x - s * y + r.translate.x, s * x + c * y + r.translate.y};
}

}  // namespace

std::vector<int> select_replay_persons(const sdk::PedestrianTable& table, const Replay& replay) {
  std::vector<std::pair<double, int>> first;  // (first frame, person id)
  for (const auto& [id, rows] : table.tracks)
    if (!rows.empty() && rows.front().frame >= replay.start_frame) first.emplace_back(rows.front().frame, id);
  std::sort(first.begin(), first.end());
  std::vector<int> ids;
  for (std::size_t i = 0; i < first.size() && static_cast<int>(i) < replay.max_humans; ++i)
    ids.push_back(first[i].second);
  return ids;
}

bool parse_replay(const YAML::Node& r, const Fields& fields, const PluginRegistry& registry, Replay& out,
                  std::size_t& persons) {
  persons = 0;
  if (!check_keys(r, {{"file", true}, {"frame_period"}, {"start_frame"}, {"transform"}, {"max_humans"}}, "replay",
                  "the replay block", fields.context())) {
    return false;
  }
  const ValidationContext& ctx = fields.context();
  const std::size_t before = ctx.diagnostics->size();
  if (const auto v = r["frame_period"]) fields.real(v, "replay.frame_period", RealRange::positive(), out.frame_period);
  if (const auto v = r["start_frame"]) {
    std::int64_t frame = 0;
    if (fields.integer(v, "replay.start_frame", 0, 1000000000, frame)) out.start_frame = static_cast<int>(frame);
  }
  if (const auto v = r["max_humans"]) {
    std::int64_t n = 0;
    if (fields.integer(v, "replay.max_humans", 0, 1000, n)) out.max_humans = static_cast<int>(n);
  }
  if (const auto t = r["transform"]) {
    if (check_keys(t, {{"translate"}, {"rotate"}}, "replay.transform", "the replay transform", ctx)) {
      if (t["translate"]) fields.point(t["translate"], "replay.transform.translate", out.translate);
      if (t["rotate"]) fields.real(t["rotate"], "replay.transform.rotate", RealRange::any(), out.rotate);
    }
  }
  check_replay_model(r, fields, registry);
  if (const auto v = r["file"]; v && fields.existing_file(v, "replay.file", "the pedestrian file", out.file)) {
    sdk::PedestrianTable table;
    if (const Status s = sdk::load_eth_ucy(out.file.string(), table); !s) {
      fields.error(v, "replay.file", fmt::format("malformed pedestrian file: {}", s.message()));
    } else {
      persons = select_replay_persons(table, out).size();
      if (persons == 0 && out.max_humans > 0) {
        double last = -std::numeric_limits<double>::infinity();
        for (const auto& [id, rows] : table.tracks) last = std::max(last, rows.front().frame);
        fields.error(r["start_frame"] ? r["start_frame"] : r, "replay.start_frame",
                     fmt::format("no person appears at or after frame {} in {} (the last first appearance is frame {})",
                                 out.start_frame, out.file.string(), last));
      }
    }
  }
  return ctx.diagnostics->size() == before;
}

Status append_replay_humans(const Replay& replay, int first_id, std::vector<Human>& out) {
  sdk::PedestrianTable table;
  if (Status s = sdk::load_eth_ucy(replay.file.string(), table); !s) return s;
  int id = first_id;
  for (const int person : select_replay_persons(table, replay)) {
    const std::vector<sdk::PedestrianRow>& rows = table.tracks.at(person);
    Human h;
    h.model = "replay";
    h.where = {replay.file.string(), 0, 0};
    HumanAgent& a = h.agent;
    a.id = id++;
    const Point2D p0 = transformed(replay, rows.front().x, rows.front().y);
    double heading = 0.0;
    double length = 0.0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const Point2D p = transformed(replay, rows[i].x, rows[i].y);
      const Point2D q = transformed(replay, rows[i - 1].x, rows[i - 1].y);
      if (i == 1) heading = std::atan2(p.y - q.y, p.x - q.x);
      length += distance(p, q);
    }
    a.start = {p0.x, p0.y, normalize_angle(heading)};
    const double first = (rows.front().frame - replay.start_frame) * replay.frame_period;
    const double last = (rows.back().frame - replay.start_frame) * replay.frame_period;
    a.start_time = first;
    h.end_time = last;
    if (last > first && length > 0.0) a.speed = length / (last - first);
    h.params.set("file", replay.file.string());
    h.params.set("person_id", static_cast<std::int64_t>(person));
    h.params.set("frame_period", replay.frame_period);
    h.params.set("start_frame", static_cast<std::int64_t>(replay.start_frame));
    h.params.set("translate", std::vector<double>{replay.translate.x, replay.translate.y});
    h.params.set("rotate", replay.rotate);
    out.push_back(std::move(h));
  }
  return Status::ok();
}

}  // namespace hanav::framework::scenario::detail
