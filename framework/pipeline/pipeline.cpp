#include "framework/pipeline/pipeline.hpp"

#include <fmt/format.h>

#include "framework/core/log.hpp"
#include "framework/plugin_host/guard.hpp"

namespace hanav::framework {

void PluginHostImpl::log(LogLevel level, std::string_view message) {
  log::write(level, fmt::format("{}: {}", instance_name_, message));
}

namespace {

// Creates plugin `use` of type T and configures it. Errors name the instance.
template <class T>
Status create_configured(const PluginRegistry& registry, const PluginUse& use, const RobotLimits& robot,
                         std::vector<std::unique_ptr<PluginHostImpl>>& hosts, PluginPtr<T>& out) {
  PluginPtr<T> instance;
  if (Status s = registry.create<T>(use.plugin, instance); !s) {
    return Status(s.code(), fmt::format("{}: {}", use.instance, s.message()));
  }
  hosts.push_back(std::make_unique<PluginHostImpl>(use.instance, robot));
  PluginHostImpl& host = *hosts.back();
  Status s = guarded(use.plugin, [&] { return instance->configure(use.params, host); });
  if (!s) {
    const std::string where = use.where.line > 0 ? fmt::format("{}:{}:{}: ", use.where.file, use.where.line, use.where.column)
                                                 : (use.where.file.empty() ? std::string() : use.where.file + ": ");
    return Status(s.code(), fmt::format("{}{} (plugin {}): {}", where, use.instance, describe_plugin(T::kKind, use.plugin),
                                        s.message()));
  }
  out = std::move(instance);
  return Status::ok();
}

}  // namespace

Status Pipeline::build(const PipelineSpec& spec, const PluginRegistry& registry, std::unique_ptr<Pipeline>& out) {
  std::unique_ptr<Pipeline> p(new Pipeline(spec));
  for (const std::string& id : p->spec_.order) {
    const NodeSpec& node = *p->spec_.node(id);
    const PluginUse as_use{node.plugin, "nodes." + node.id, node.params, node.where};
    switch (node.kind) {
      case NodeKind::kCostmap: {
        CostmapSettings settings{node.params.real("resolution"), node.params.boolean("rolling_window"),
                                 node.params.real("width"),      node.params.real("height"),
                                 node.params.real("origin_x"),   node.params.real("origin_y")};
        std::vector<LayeredCostmap::NamedLayer> layers;
        for (const PluginUse& use : node.layers) {
          PluginPtr<Layer> layer;
          if (Status s = create_configured(registry, use, p->spec_.robot, p->hosts_, layer); !s) return s;
          layers.push_back({use.instance, std::move(layer)});
        }
        p->costmaps_[id] = std::make_unique<LayeredCostmap>(settings, std::move(layers));
        break;
      }
      case NodeKind::kGlobalPlanner: {
        PluginPtr<GlobalPlanner> planner;
        if (Status s = create_configured(registry, as_use, p->spec_.robot, p->hosts_, planner); !s) return s;
        p->planners_[id] = std::move(planner);
        break;
      }
      case NodeKind::kSink: {
        PluginPtr<Sink> sink;
        if (Status s = create_configured(registry, as_use, p->spec_.robot, p->hosts_, sink); !s) return s;
        p->sinks_[id] = std::move(sink);
        break;
      }
      case NodeKind::kBandPlanner: {
        std::vector<optim::PlannerTerm> terms;
        for (const TermUse& use : node.terms) {
          if (!use.enabled) continue;
          PluginPtr<Term> term;
          if (Status s = create_configured(registry, use, p->spec_.robot, p->hosts_, term); !s) return s;
          terms.push_back({use.instance, std::move(term), use.weight, use.role == TermRole::kConstraint, use.adaptive_weight,
                           use.modes});
        }
        PluginPtr<Solver> solver;
        if (Status s = create_configured(registry, *node.solver, p->spec_.robot, p->hosts_, solver); !s) return s;
        auto planner = std::make_unique<optim::BandPlanner>();
        if (Status s = planner->configure(optim::BandPlannerSettings::from(node.params), p->spec_.robot, std::move(terms),
                                          std::move(solver), node.solver->plugin);
            !s) {
          return Status(s.code(), fmt::format("node '{}': {}", id, s.message()));
        }
        p->band_planners_[id] = std::move(planner);
        break;
      }
      case NodeKind::kDriver: {
        PluginPtr<Driver> driver;
        if (Status s = create_configured(registry, as_use, p->spec_.robot, p->hosts_, driver); !s) return s;
        p->drivers_[id] = std::move(driver);
        break;
      }
      case NodeKind::kPredictors: {
        auto set = std::make_unique<PredictorSet>();
        set->horizon_s = node.params.real("horizon_s");
        set->dt_s = node.params.real("dt_s");
        set->history_s = node.params.real("history_s");
        set->default_id = node.params.string("default");
        for (const auto& [instance, use] : node.predictors) {
          PluginPtr<Predictor> predictor;
          if (Status s = create_configured(registry, use, p->spec_.robot, p->hosts_, predictor); !s) return s;
          set->predictors.emplace_back(instance, std::move(predictor));
        }
        p->predictor_sets_[id] = std::move(set);
        break;
      }
      case NodeKind::kModePolicy: {
        PluginPtr<ModePolicy> policy;
        if (Status s = create_configured(registry, as_use, p->spec_.robot, p->hosts_, policy); !s) return s;
        p->mode_policies_[id] = std::move(policy);
        break;
      }
      case NodeKind::kSource: {
        PluginPtr<Source> source;
        if (Status s = create_configured(registry, as_use, p->spec_.robot, p->hosts_, source); !s) return s;
        p->sources_[id] = std::move(source);
        break;
      }
    }
  }
  out = std::move(p);
  return Status::ok();
}

LayeredCostmap* Pipeline::costmap(const std::string& node_id) {
  const auto it = costmaps_.find(node_id);
  return it == costmaps_.end() ? nullptr : it->second.get();
}

optim::BandPlanner* Pipeline::band_planner(const std::string& node_id) {
  const auto it = band_planners_.find(node_id);
  return it == band_planners_.end() ? nullptr : it->second.get();
}

GlobalPlanner* Pipeline::global_planner(const std::string& node_id) {
  const auto it = planners_.find(node_id);
  return it == planners_.end() ? nullptr : it->second.get();
}

ModePolicy* Pipeline::mode_policy(const std::string& node_id) {
  const auto it = mode_policies_.find(node_id);
  return it == mode_policies_.end() ? nullptr : it->second.get();
}

Driver* Pipeline::driver(const std::string& node_id) {
  const auto it = drivers_.find(node_id);
  return it == drivers_.end() ? nullptr : it->second.get();
}

PredictorSet* Pipeline::predictors(const std::string& node_id) {
  const auto it = predictor_sets_.find(node_id);
  return it == predictor_sets_.end() ? nullptr : it->second.get();
}

Predictor* PredictorSet::find(const std::string& id) const {
  for (const auto& [instance, predictor] : predictors)
    if (instance == id) return predictor.get();
  return nullptr;
}

Predictor* PredictorSet::fallback() const {
  if (!default_id.empty()) return find(default_id);
  return predictors.empty() ? nullptr : predictors.front().second.get();
}

std::string Pipeline::first_node(NodeKind kind) const {
  for (const auto& id : spec_.order)
    if (spec_.node(id)->kind == kind) return id;
  return {};
}

namespace {
template <class T>
std::vector<std::pair<std::string, T*>> in_order(const std::vector<std::string>& order,
                                                 const std::map<std::string, PluginPtr<T>>& nodes) {
  std::vector<std::pair<std::string, T*>> out;
  for (const auto& id : order)
    if (auto it = nodes.find(id); it != nodes.end()) out.emplace_back(id, it->second.get());
  return out;
}
}  // namespace

std::vector<std::pair<std::string, Sink*>> Pipeline::sinks() { return in_order(spec_.order, sinks_); }

std::vector<std::pair<std::string, Source*>> Pipeline::sources() { return in_order(spec_.order, sources_); }

}  // namespace hanav::framework
