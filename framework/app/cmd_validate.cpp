#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "framework/app/commands.hpp"
#include "framework/config/pipeline.hpp"
#include "framework/config/robot_profile.hpp"
#include "framework/core/log.hpp"
#include "framework/scenario/scenario.hpp"
#include "hanav/sdk/map_io.hpp"

namespace hanav::framework::app {

namespace {

std::vector<Override> parse_overrides(const std::vector<std::string>& sets, Diagnostics& diagnostics) {
  std::vector<Override> overrides;
  for (const auto& s : sets) {
    Override o;
    if (parse_override(s, o, diagnostics)) overrides.push_back(o);
  }
  return overrides;
}

// Input files that path parameters (kPath: maps, pedestrian files) name must exist; the check is
// `validate`'s alone, since `run` replaces the maps with the scenario's before anything reads them.
void check_path(PluginKind kind, const std::string& plugin, const Params& params, const std::string& instance,
                const SourceLocation& where, const PluginRegistry& registry, Diagnostics& diagnostics) {
  const RegisteredPlugin* p = registry.find(kind, plugin);
  if (p == nullptr) return;
  for (const ParamSpec& spec : p->descriptor.schema.specs()) {
    if (spec.type != ParamType::kPath || !params.has(spec.name)) continue;
    const std::string& file = params.string(spec.name);
    std::error_code ec;
    if (!file.empty() && !std::filesystem::exists(file, ec)) {
      diagnostics.add(where, instance + ".params." + spec.name,
                      fmt::format("{} '{}': parameter '{}' names {}, which does not exist", to_string(kind), plugin, spec.name,
                                  file));
    }
  }
}

void check_paths(const PipelineSpec& spec, const PluginRegistry& registry, Diagnostics& diagnostics) {
  for (const NodeSpec& node : spec.nodes) {
    for (const PluginUse& use : node.layers) check_path(PluginKind::kLayer, use.plugin, use.params, use.instance, use.where, registry, diagnostics);
    for (const auto& [id, use] : node.predictors)
      check_path(PluginKind::kPredictor, use.plugin, use.params, use.instance, use.where, registry, diagnostics);
    for (const TermUse& use : node.terms) check_path(PluginKind::kTerm, use.plugin, use.params, use.instance, use.where, registry, diagnostics);
    if (!node.plugin.empty()) {
      for (const RegisteredPlugin* p : registry.find_by_name(node.plugin)) {
        check_path(p->descriptor.kind, node.plugin, node.params, "nodes." + node.id, node.where, registry, diagnostics);
      }
    }
  }
}

}  // namespace

int run_validate(const GlobalOptions& options, const std::vector<std::string>& files, const std::vector<std::string>& sets,
                 bool json) {
  PluginRegistry registry;
  const bool plugins_ok = load_plugins(options, registry);
  Diagnostics diagnostics;
  const std::vector<Override> overrides = parse_overrides(sets, diagnostics);
  nlohmann::json report = nlohmann::json::array();
  for (const std::string& path : files) {
    Diagnostics file_diagnostics;
    auto file = load_yaml_file(path, file_diagnostics);
    if (file) {
      apply_overrides(*file, overrides, file_diagnostics);
      if (!file_diagnostics.empty()) {
        // The overrides did not apply: validating the file as it stands would report the wrong thing.
      } else if (scenario::is_scenario_file(file->root)) {
        scenario::validate_scenario(*file, registry, file_diagnostics);
      } else if (file->root.IsMap() && file->root["hanav_robot"]) {
        (void)validate_robot_profile(*file, "robot profile " + path, file_diagnostics);
      } else if (file->root.IsMap() && file->root["image"] && file->root["resolution"]) {
        // A map_server map: read as the static_map layer reads it (the image too).
        const sdk::MapLoadResult map = sdk::load_map(path);
        if (!map.status) file_diagnostics.add({path, 0, 0}, "", map.status.message());
      } else if (!file->root.IsMap() || !file->root["hanav_pipeline"]) {
        file_diagnostics.add({path, 1, 1}, "",
                             "not a hanav file: expected `hanav_pipeline: 1`, `hanav_scenario: 1`, `hanav_robot: 1` or a "
                             "map_server map (image, resolution, origin)");
      } else if (const auto spec = validate_pipeline(*file, registry, file_diagnostics)) {
        check_paths(*spec, registry, file_diagnostics);
      }
    }
    nlohmann::json problems = nlohmann::json::array();
    for (const auto& d : file_diagnostics.items()) {
      problems.push_back({{"file", d.where.file}, {"line", d.where.line}, {"column", d.where.column}, {"key", d.key},
                          {"message", d.message}});
    }
    report.push_back({{"file", path}, {"valid", file_diagnostics.empty()}, {"problems", problems}});
    // "ok" only for a file that is valid with every plugin loaded (a refused library may be the
    // one that would have reported a problem).
    if (file_diagnostics.empty() && plugins_ok && !json) fmt::print("{}: ok\n", path);
    diagnostics.append(file_diagnostics);
  }
  if (!diagnostics.empty()) fmt::print(stderr, "{}", diagnostics.format());
  if (json) fmt::print("{}\n", report.dump(2));
  if (!diagnostics.empty()) {
    fmt::print(stderr, "{} problem{} found\n", diagnostics.size(), diagnostics.size() == 1 ? "" : "s");
    return 1;
  }
  return plugins_ok ? 0 : 1;
}

}  // namespace hanav::framework::app
