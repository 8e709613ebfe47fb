// Pipeline files (`hanav_pipeline: 1`): a graph of named nodes, validated strictly before anything
// is built (ARCHITECTURE.md §5; the keys are documented in docs/pipelines.md).
//
// Validation order: YAML syntax -> --set overrides -> every block against its schema (unknown keys,
// types, ranges, unknown plugins) -> graph (inputs name existing nodes of the right kind, no
// cycles). All problems are collected; the spec is returned only when there are none.
#pragma once

#include <filesystem>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "framework/config/yaml_file.hpp"
#include "framework/plugin_host/plugin_registry.hpp"
#include "hanav/params.hpp"
#include "hanav/types.hpp"

namespace hanav::framework {

// At most this many nodes in a pipeline, and layers, terms or predictors in one node
// (docs/pipelines.md): a file cannot make validation or a cycle do unbounded work.
inline constexpr std::size_t kMaxPipelineItems = 256;

// Built-in composite nodes, and nodes that are one plugin.
enum class NodeKind { kCostmap, kPredictors, kBandPlanner, kGlobalPlanner, kModePolicy, kDriver, kSource, kSink };
const char* to_string(NodeKind kind);

struct PluginUse {
  std::string plugin;     // plugin name
  std::string instance;   // dotted key of the block, e.g. nodes.global_costmap.layers.1
  Params params;
  SourceLocation where;
};

enum class TermRole { kPenalty, kConstraint };

struct TermUse : PluginUse {
  double weight = 1.0;
  bool enabled = true;
  TermRole role = TermRole::kPenalty;
  bool adaptive_weight = false;  // weight grows by weight_adapt_factor per outer iteration (TEB obstacles)
  std::array<bool, 4> modes{true, true, true, true};  // in which PlanningMode the term is used (`modes:`)
};

struct NodeSpec {
  std::string id;
  NodeKind kind = NodeKind::kSink;
  std::string plugin;                          // for plugin nodes
  Params params;                               // the plugin's or the built-in node's
  std::map<std::string, std::string> inputs;   // slot -> node id
  std::vector<PluginUse> layers;               // costmap
  std::vector<std::pair<std::string, PluginUse>> predictors;  // predictors: instance id -> plugin
  std::optional<PluginUse> solver;             // band_planner
  std::vector<TermUse> terms;                  // band_planner
  SourceLocation where;
};

struct PipelineSpec {
  std::filesystem::path file;
  std::string name;
  std::string description;
  double rate_hz = 10.0;
  std::string robot_profile;  // empty when the model is inline
  RobotLimits robot;
  std::vector<NodeSpec> nodes;       // in file order
  std::vector<std::string> order;    // topological order of node ids (inputs first)
  [[nodiscard]] const NodeSpec* node(const std::string& id) const;
};

// Schemas of the built-in nodes' `params:` blocks.
const ParamSchema& costmap_node_schema();
const ParamSchema& predictors_node_schema();
const ParamSchema& band_planner_node_schema();

std::optional<PipelineSpec> load_pipeline(const std::filesystem::path& path, const std::vector<Override>& overrides,
                                          const PluginRegistry& registry, Diagnostics& diagnostics);
// The same, on an already parsed (and overridden) file.
std::optional<PipelineSpec> validate_pipeline(const YamlFile& file, const PluginRegistry& registry,
                                              Diagnostics& diagnostics);

}  // namespace hanav::framework
