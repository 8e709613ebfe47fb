// A pipeline built from a validated PipelineSpec: plugin instances created and configured.
//
// This host builds costmap, global_planner, band_planner, driver and sink nodes. predictors and
// mode_policy nodes arrive with the human-aware issues, source nodes with the DDS work; building a
// pipeline that contains one fails with kNotImplemented naming the node.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/config/pipeline.hpp"
#include "framework/costmap/layered_costmap.hpp"
#include "framework/optim/band_planner.hpp"
#include "framework/pipeline/plugin_host_impl.hpp"
#include "framework/plugin_host/plugin_registry.hpp"
#include "hanav/driver.hpp"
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
  optim::BandPlanner* band_planner(const std::string& node_id);
  Driver* driver(const std::string& node_id);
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
  std::map<std::string, PluginPtr<Driver>> drivers_;
  std::map<std::string, std::unique_ptr<optim::BandPlanner>> band_planners_;
};

}  // namespace hanav::framework
