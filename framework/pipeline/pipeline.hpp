// A pipeline built from a validated PipelineSpec: plugin instances created and configured.
//
// This host builds every node kind: costmap, predictors, global_planner, mode_policy, band_planner,
// driver, source and sink.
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
#include "hanav/mode_policy.hpp"
#include "hanav/predictor.hpp"
#include "hanav/sink.hpp"
#include "hanav/source.hpp"

namespace hanav::framework {

// A built `predictors` node: its predictor instances and the horizon they predict.
struct PredictorSet {
  double horizon_s = 5.0;
  double dt_s = 0.1;
  double history_s = 3.2;  // observations kept per human for predictors that read the history
  std::string default_id;  // the instance used when the mode policy names none (else the first)
  std::vector<std::pair<std::string, PluginPtr<Predictor>>> predictors;
  [[nodiscard]] Predictor* find(const std::string& id) const;
  [[nodiscard]] Predictor* fallback() const;
};

class Pipeline {
 public:
  // Creates and configures every node. On failure returns a status naming the node and plugin.
  static Status build(const PipelineSpec& spec, const PluginRegistry& registry, std::unique_ptr<Pipeline>& out);

  [[nodiscard]] const PipelineSpec& spec() const { return spec_; }
  LayeredCostmap* costmap(const std::string& node_id);
  GlobalPlanner* global_planner(const std::string& node_id);
  optim::BandPlanner* band_planner(const std::string& node_id);
  Driver* driver(const std::string& node_id);
  ModePolicy* mode_policy(const std::string& node_id);
  PredictorSet* predictors(const std::string& node_id);
  // The first node of a kind in topological order, or empty.
  [[nodiscard]] std::string first_node(NodeKind kind) const;
  // Every sink, in topological order.
  std::vector<std::pair<std::string, Sink*>> sinks();
  // Every source, in topological order.
  std::vector<std::pair<std::string, Source*>> sources();

 private:
  explicit Pipeline(PipelineSpec spec) : spec_(std::move(spec)) {}
  PipelineSpec spec_;
  std::vector<std::unique_ptr<PluginHostImpl>> hosts_;  // outlive the plugins that refer to them
  std::map<std::string, std::unique_ptr<LayeredCostmap>> costmaps_;
  std::map<std::string, PluginPtr<GlobalPlanner>> planners_;
  std::map<std::string, PluginPtr<Sink>> sinks_;
  std::map<std::string, PluginPtr<Source>> sources_;
  std::map<std::string, PluginPtr<Driver>> drivers_;
  std::map<std::string, PluginPtr<ModePolicy>> mode_policies_;
  std::map<std::string, std::unique_ptr<optim::BandPlanner>> band_planners_;
  std::map<std::string, std::unique_ptr<PredictorSet>> predictor_sets_;
};

}  // namespace hanav::framework
