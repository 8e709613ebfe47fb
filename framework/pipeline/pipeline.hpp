// A pipeline built from a validated PipelineSpec: plugin instances created and configured.
//
// This host builds costmap, global_planner and sink nodes. The other node kinds arrive
// with the band planner (band_planner, predictors, mode_policy) and the simulator (driver,
// source); building a pipeline that contains one fails with kNotImplemented naming the node.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/config/pipeline.hpp"
#include "framework/costmap/layered_costmap.hpp"
#include "framework/pipeline/plugin_host_impl.hpp"
#include "framework/plugin_host/plugin_registry.hpp"
#include "hanav/global_planner.hpp"
#include "hanav/sink.hpp"

namespace hanav::framework {

class Pipeline {
 public:
  // Creates and configures every node. On failure returns a status naming the node and plugin.
  static Status build(const PipelineSpec& spec, const PluginRegistry& registry, std::unique_ptr<Pipeline>& out);

  [[nodiscard]] const PipelineSpec& spec() const { return spec_; }
  LayeredCostmap* costmap(const std::string& node_id);
  GlobalPlanner* global_planner(const std::string& node_id);
  // The first node of a kind in topological order, or empty.
  [[nodiscard]] std::string first_node(NodeKind kind) const;
  // Every sink, in topological order.
  std::vector<std::pair<std::string, Sink*>> sinks();

 private:
  explicit Pipeline(PipelineSpec spec) : spec_(std::move(spec)) {}
  PipelineSpec spec_;
  std::vector<std::unique_ptr<PluginHostImpl>> hosts_;  // outlive the plugins that refer to them
  std::map<std::string, std::unique_ptr<LayeredCostmap>> costmaps_;
  std::map<std::string, PluginPtr<GlobalPlanner>> planners_;
  std::map<std::string, PluginPtr<Sink>> sinks_;
};

}  // namespace hanav::framework
