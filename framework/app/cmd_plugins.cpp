#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "framework/app/commands.hpp"
#include "framework/config/param_validation.hpp"
#include "framework/config/pipeline.hpp"
#include "framework/core/log.hpp"

namespace hanav::framework::app {

bool load_plugins(const GlobalOptions& options, PluginRegistry& registry) {
  for (const std::string& dir : options.plugin_path) {
    std::error_code ec;
    if (!std::filesystem::exists(dir, ec)) log::warn("--plugin-path {}: no such file or folder", dir);
  }
  const auto problems = registry.load_search_path(PluginSearchPath::standard(options.plugin_path));
  for (const Status& s : problems) log::error("{}", s.message());
  return problems.empty();
}

namespace {

nlohmann::json value_json(const ParamValue& value) {
  return std::visit([](const auto& v) { return nlohmann::json(v); }, value);
}

nlohmann::json param_json(const ParamSpec& spec) {
  nlohmann::json j{{"name", spec.name}, {"type", to_string(spec.type)}, {"unit", spec.units},
                   {"description", spec.description}, {"required", !spec.default_value.has_value()}};
  j["default"] = spec.default_value ? value_json(*spec.default_value) : nlohmann::json(nullptr);
  j["min"] = spec.min ? nlohmann::json(*spec.min) : nlohmann::json(nullptr);
  j["max"] = spec.max ? nlohmann::json(*spec.max) : nlohmann::json(nullptr);
  if (!spec.choices.empty()) j["choices"] = spec.choices;
  return j;
}

std::string range_text(const ParamSpec& spec) {
  if (!spec.choices.empty()) return fmt::format("{{{}}}", fmt::join(spec.choices, "|"));
  if (spec.min && spec.max) return fmt::format("[{}, {}]", *spec.min, *spec.max);
  if (spec.min) return fmt::format(">= {}", *spec.min);
  if (spec.max) return fmt::format("<= {}", *spec.max);
  return "";
}

}  // namespace

int run_plugins(const GlobalOptions& options, const std::string& filter, bool json) {
  PluginRegistry registry;
  const bool ok = load_plugins(options, registry);
  // The plugins, then the built-in composite nodes (kind "node"), whose parameters a pipeline sets too.
  struct Entry {
    std::string kind, name, version, library, summary;
    const ParamSchema* schema;
  };
  std::vector<Entry> all;
  for (const auto* p : registry.list()) {
    all.push_back({to_string(p->descriptor.kind), p->descriptor.name, p->descriptor.version, p->library_path.string(),
                   p->descriptor.summary, &p->descriptor.schema});
  }
  all.push_back({"node", "costmap", "built-in", "(hanav)", "kind: costmap - a layered costmap: `layers:` in order, these params",
                 &costmap_node_schema()});
  all.push_back({"node", "predictors", "built-in", "(hanav)",
                 "kind: predictors - named predictor instances under `predictors:`, these params", &predictors_node_schema()});
  all.push_back({"node", "band_planner", "built-in", "(hanav)",
                 "kind: band_planner - the TEB band planner: `solver:`, `terms:`, these params", &band_planner_node_schema()});
  std::vector<const Entry*> shown;
  for (const Entry& e : all)
    if (filter.empty() || e.kind == filter || e.name == filter) shown.push_back(&e);
  if (shown.empty()) {
    std::set<std::string> kinds, names;
    for (const Entry& e : all) kinds.insert(e.kind), names.insert(e.name);
    log::error("plugins: no plugin kind or name '{}' (kinds: {}; names: {})", filter, fmt::join(kinds, ", "),
               fmt::join(names, ", "));
    return 2;
  }
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const Entry* e : shown) {
      nlohmann::json params = nlohmann::json::array();
      for (const auto& spec : e->schema->specs()) params.push_back(param_json(spec));
      out.push_back({{"kind", e->kind},
                     {"name", e->name},
                     {"version", e->version},
                     {"summary", e->summary},
                     {"library", e->library},
                     {"parameters", params}});
    }
    fmt::print("{}\n", out.dump(2));
  } else {
    if (registry.list().empty()) fmt::print(stderr, "no plugins found (search path: --plugin-path, HANAV_PLUGIN_PATH, defaults)\n");
    for (const Entry* e : shown) {
      fmt::print("{:<15} {:<22} {:<7} {}\n", e->kind, e->name, e->version, e->library);
      fmt::print("    {}\n", e->summary);
      for (const auto& spec : e->schema->specs()) {
        fmt::print("    {:<28} {:<11} {:<10} {:<6} {:<16} {}\n", spec.name, to_string(spec.type),
                   spec.default_value ? format_param_value(*spec.default_value) : std::string("(required)"), spec.units,
                   range_text(spec), spec.description);
      }
    }
  }
  return ok ? 0 : 1;
}

}  // namespace hanav::framework::app
