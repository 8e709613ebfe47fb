// The base of every plugin and the services the host offers it.
//
// What it is for: every plugin kind (layer.hpp, global_planner.hpp, ...) derives from `Plugin`.
// Lifecycle: the host creates the object through the library's registration entry, calls
// `configure(params, host)` once with parameters already validated against the plugin's schema,
// then calls the kind's hot method once per cycle, then destroys it (before unloading its library).
// `configure` is cold: it may allocate and must report problems as a `Status`, never throw.
// Hot methods (see each kind) may not allocate, throw or log.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "hanav/params.hpp"
#include "hanav/status.hpp"
#include "hanav/types.hpp"

namespace hanav {

enum class PluginKind : int {
  kLayer = 0,
  kGlobalPlanner,
  kPredictor,
  kTerm,
  kSolver,
  kModePolicy,
  kDriver,
  kHumanModel,
  kSource,
  kSink,
};
inline constexpr int kPluginKindCount = 10;

constexpr const char* to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::kLayer: return "layer";
    case PluginKind::kGlobalPlanner: return "global_planner";
    case PluginKind::kPredictor: return "predictor";
    case PluginKind::kTerm: return "term";
    case PluginKind::kSolver: return "solver";
    case PluginKind::kModePolicy: return "mode_policy";
    case PluginKind::kDriver: return "driver";
    case PluginKind::kHumanModel: return "human_model";
    case PluginKind::kSource: return "source";
    case PluginKind::kSink: return "sink";
  }
  return "unknown";
}

inline std::optional<PluginKind> plugin_kind_from_string(std::string_view name) {
  for (int k = 0; k < kPluginKindCount; ++k)
    if (name == to_string(static_cast<PluginKind>(k))) return static_cast<PluginKind>(k);
  return std::nullopt;
}

enum class LogLevel : int { kDebug = 0, kInfo, kWarn, kError };

// Services of the host, valid during `configure` and for the plugin's whole life.
class PluginHost {
 public:
  PluginHost() = default;
  PluginHost(const PluginHost&) = delete;
  PluginHost& operator=(const PluginHost&) = delete;
  virtual ~PluginHost() = default;

  // Cold paths only (configure, reset): hot methods do not log.
  virtual void log(LogLevel level, std::string_view message) = 0;
  // The robot the pipeline runs (configs/robots/<profile>.yaml).
  [[nodiscard]] virtual const RobotLimits& robot() const = 0;
  // The instance name of this plugin in the pipeline (e.g. "global_costmap.inflation").
  [[nodiscard]] virtual std::string_view instance_name() const = 0;
};

class Plugin {
 public:
  Plugin() = default;
  Plugin(const Plugin&) = delete;
  Plugin& operator=(const Plugin&) = delete;
  Plugin(Plugin&&) = delete;
  Plugin& operator=(Plugin&&) = delete;
  virtual ~Plugin() = default;

  [[nodiscard]] virtual PluginKind kind() const = 0;
  // Cold. `params` holds every key of the plugin's schema with its declared type.
  virtual Status configure(const Params& params, PluginHost& host) = 0;
};

}  // namespace hanav
