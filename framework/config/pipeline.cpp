#include "framework/config/pipeline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "framework/config/node_order.hpp"
#include "framework/config/param_validation.hpp"
#include "framework/config/robot_profile.hpp"
#include "hanav/world.hpp"
#include "hanav/solver.hpp"

namespace hanav::framework {

const char* to_string(NodeKind kind) {
  switch (kind) {
    case NodeKind::kCostmap: return "costmap";
    case NodeKind::kPredictors: return "predictors";
    case NodeKind::kBandPlanner: return "band_planner";
    case NodeKind::kGlobalPlanner: return "global_planner";
    case NodeKind::kModePolicy: return "mode_policy";
    case NodeKind::kDriver: return "driver";
    case NodeKind::kSource: return "source";
    case NodeKind::kSink: return "sink";
  }
  return "unknown";
}

const NodeSpec* PipelineSpec::node(const std::string& id) const {
  for (const auto& n : nodes)
    if (n.id == id) return &n;
  return nullptr;
}

namespace {

struct NodeKindInfo {
  NodeKind kind;
  std::optional<PluginKind> plugin_kind;  // for plugin nodes
};

constexpr NodeKindInfo kNodeKinds[] = {
    {NodeKind::kCostmap, std::nullopt},
    {NodeKind::kPredictors, std::nullopt},
    {NodeKind::kBandPlanner, std::nullopt},
    {NodeKind::kGlobalPlanner, PluginKind::kGlobalPlanner},
    {NodeKind::kModePolicy, PluginKind::kModePolicy},
    {NodeKind::kDriver, PluginKind::kDriver},
    {NodeKind::kSource, PluginKind::kSource},
    {NodeKind::kSink, PluginKind::kSink},
};

std::optional<NodeKindInfo> node_kind_from_string(const std::string& s) {
  for (const auto& info : kNodeKinds)
    if (s == to_string(info.kind)) return info;
  return std::nullopt;
}

struct Slot {
  const char* name;
  std::vector<NodeKind> kinds;
  bool required;
};

// Input slots per node kind (sinks accept any slot name and any kind).
std::vector<Slot> slots_of(NodeKind kind) {
  switch (kind) {
    case NodeKind::kGlobalPlanner: return {{"costmap", {NodeKind::kCostmap}, true}};
    case NodeKind::kModePolicy:
      return {{"costmap", {NodeKind::kCostmap}, false}, {"path", {NodeKind::kGlobalPlanner}, false}};
    case NodeKind::kPredictors:
      return {{"modes", {NodeKind::kModePolicy}, false},
              {"planner", {NodeKind::kGlobalPlanner}, false},
              {"costmap", {NodeKind::kCostmap}, false}};
    case NodeKind::kBandPlanner:
      return {{"costmap", {NodeKind::kCostmap}, true},
              {"path", {NodeKind::kGlobalPlanner}, true},
              {"modes", {NodeKind::kModePolicy}, false},
              {"predictions", {NodeKind::kPredictors}, false}};
    case NodeKind::kDriver: return {{"command", {NodeKind::kBandPlanner}, true}};
    case NodeKind::kCostmap:
    case NodeKind::kSource:
    case NodeKind::kSink: return {};
  }
  return {};
}

std::string known_plugins(const PluginRegistry& registry, PluginKind kind) {
  std::vector<std::string> names;
  for (const auto* p : registry.list())
    if (p->descriptor.kind == kind) names.push_back(p->descriptor.name);
  return names.empty() ? std::string("none are registered") : fmt::format("known: {}", fmt::join(names, ", "));
}

class PipelineValidator {
 public:
  PipelineValidator(const YamlFile& file, const PluginRegistry& registry, Diagnostics& diagnostics)
      : file_(file), registry_(registry), diagnostics_(diagnostics), ctx_{&file, &diagnostics} {}

  std::optional<PipelineSpec> run() {
    const YAML::Node& root = file_.root;
    const std::size_t before = diagnostics_.size();
    if (root.IsMap() && root["hanav_scenario"] && !root["hanav_pipeline"]) {  // one line, not one per key
      ctx_.error(root["hanav_scenario"], "hanav_scenario",
                 "this is a scenario file (hanav_scenario: 1), not a pipeline: `hanav run` it (its run.pipeline is "
                 "used, or --pipeline)");
      return std::nullopt;
    }
    check_keys(root,
               {{"hanav_pipeline", true}, {"name", true}, {"description"}, {"rate_hz"}, {"robot", true},
                {"nodes", true}},
               "", "a pipeline file", ctx_);
    spec_.file = file_.path;
    if (const auto v = root["hanav_pipeline"]; v && (!v.IsScalar() || v.Scalar() != "1")) {
      ctx_.error(v, "hanav_pipeline", "unsupported pipeline format version (this hanav reads hanav_pipeline: 1)");
    }
    if (const auto v = root["name"]) spec_.name = scalar(v, "name", "a pipeline name");
    if (const auto v = root["description"]) spec_.description = scalar(v, "description", "a description");
    if (const auto v = root["rate_hz"]) {
      try {
        spec_.rate_hz = v.as<double>();
        if (!(spec_.rate_hz > 0.0 && spec_.rate_hz <= 1000.0)) ctx_.error(v, "rate_hz", "rate_hz must be in (0, 1000]");
      } catch (const YAML::Exception&) {
        ctx_.error(v, "rate_hz", "rate_hz must be a number");
      }
    }
    if (const auto v = root["robot"]) parse_robot(v);
    if (const auto v = root["nodes"]) parse_nodes(v);
    // Graph problems are reported together with the others; sorting needs a clean graph.
    const bool structure_ok = diagnostics_.size() == before;
    if (check_graph() && structure_ok) order_nodes(spec_, diagnostics_);
    if (diagnostics_.size() != before) return std::nullopt;
    return std::move(spec_);
  }

 private:
  std::string scalar(const YAML::Node& node, const std::string& key, const char* what) {
    if (!node.IsScalar()) {
      ctx_.error(node, key, fmt::format("{} must be {}, got a {}", key, what, yaml_type_name(node)));
      return {};
    }
    return node.Scalar();
  }

  void parse_robot(const YAML::Node& robot) {
    if (!check_keys(robot, {{"profile"}, {"model"}}, "robot", "the robot block", ctx_)) return;
    Params merged;
    bool have = false;
    if (const auto profile = robot["profile"]) {
      spec_.robot_profile = scalar(profile, "robot.profile", "a profile name");
      if (!spec_.robot_profile.empty()) {
        if (auto p = load_robot_profile(spec_.robot_profile, profile, ctx_, diagnostics_)) {
          merged = std::move(*p);
          have = true;
        }
      }
    }
    if (const auto model = robot["model"]) {
      // Inline keys override the profile's (or the schema defaults when there is no profile).
      Params inline_params = validate_params(model, robot, robot_model_schema(), "robot.model", "robot model", ctx_);
      if (model.IsMap()) {
        for (const auto& item : model) {
          const std::string name = item.first.Scalar();
          if (inline_params.has(name)) merged.set(name, inline_params.values().at(name));
        }
      }
      for (const auto& [name, value] : inline_params.values())
        if (!merged.has(name)) merged.set(name, value);
      have = true;
    }
    if (!robot["profile"] && !robot["model"]) {
      ctx_.error(robot, "robot", "the robot block needs `profile: <name>` (configs/robots/) or `model: {...}`");
    }
    if (have) spec_.robot = robot_limits_from(merged);
  }

  // A list or map with more than kMaxPipelineItems entries: an error at it, and true.
  bool too_many(const YAML::Node& items, const std::string& key, const char* what) {
    if (items.size() <= kMaxPipelineItems) return false;
    ctx_.error(items, key, fmt::format("{} {}: at most {} are allowed", items.size(), what, kMaxPipelineItems));
    return true;
  }

  void parse_nodes(const YAML::Node& nodes) {
    if (!nodes.IsMap()) {
      ctx_.error(nodes, "nodes", fmt::format("nodes must be a map of node id -> node, got a {}", yaml_type_name(nodes)));
      return;
    }
    if (nodes.size() == 0) ctx_.error(nodes, "nodes", "a pipeline needs at least one node");
    if (too_many(nodes, "nodes", "nodes")) return;
    for (const auto& item : nodes) {
      NodeSpec node;
      node.id = item.first.Scalar();
      node.where = location_of(file_, item.first);
      const std::string key = "nodes." + node.id;
      if (!declared_ids_.insert(node.id).second) {
        ctx_.error(item.first, key, fmt::format("node id '{}' is declared twice", node.id));
        continue;
      }
      if (node.id.empty() || !std::all_of(node.id.begin(), node.id.end(), [](char c) {
            return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
          })) {
        ctx_.error(item.first, key, fmt::format("node id '{}' must match [a-z0-9_]+", node.id));
      }
      if (parse_node(item.second, key, node)) spec_.nodes.push_back(std::move(node));
    }
  }

  bool parse_node(const YAML::Node& n, const std::string& key, NodeSpec& node) {
    if (!check_keys(n,
                    {{"kind"}, {"plugin"}, {"params"}, {"inputs"}, {"layers"}, {"predictors"}, {"solver"}, {"terms"},
                     {"description"}},
                    key, fmt::format("node '{}'", node.id), ctx_)) {
      return false;
    }
    std::optional<NodeKindInfo> info;
    if (const auto kind = n["kind"]) {
      const std::string k = scalar(kind, key + ".kind", "a node kind");
      info = node_kind_from_string(k);
      if (!info) {
        std::vector<std::string> names;
        for (const auto& i : kNodeKinds) names.emplace_back(to_string(i.kind));
        ctx_.error(kind, key + ".kind", fmt::format("unknown node kind '{}' (allowed: {})", k, fmt::join(names, ", ")));
        return false;
      }
    }
    const auto plugin = n["plugin"];
    if (!info) {
      if (!plugin) {
        ctx_.error(n, key, fmt::format("node '{}' needs `kind:` (costmap, predictors, band_planner) or `plugin:`", node.id));
        return false;
      }
      // Infer the kind from the registered plugins that can be nodes.
      const std::string name = scalar(plugin, key + ".plugin", "a plugin name");
      std::vector<NodeKindInfo> matches;
      for (const auto& i : kNodeKinds)
        if (i.plugin_kind && registry_.find(*i.plugin_kind, name)) matches.push_back(i);
      if (matches.empty()) {
        ctx_.error(plugin, key + ".plugin",
                   fmt::format("unknown plugin '{}': no global_planner, mode_policy, driver, source or sink plugin "
                               "has that name (see `hanav plugins`)", name));
        return false;
      }
      if (matches.size() > 1) {
        ctx_.error(plugin, key + ".plugin", fmt::format("plugin name '{}' exists in several kinds: add `kind:`", name));
        return false;
      }
      info = matches.front();
    }
    node.kind = info->kind;
    const auto only_in = [&](const char* field, NodeKind allowed) {
      if (n[field] && node.kind != allowed) {
        ctx_.error(n[field], key + "." + field,
                   fmt::format("key '{}' belongs in {} nodes, not in a {} node", field, to_string(allowed),
                               to_string(node.kind)));
      }
    };
    only_in("layers", NodeKind::kCostmap);
    only_in("predictors", NodeKind::kPredictors);
    only_in("solver", NodeKind::kBandPlanner);
    only_in("terms", NodeKind::kBandPlanner);

    if (info->plugin_kind) {
      if (!plugin) {
        ctx_.error(n, key + ".plugin", fmt::format("a {} node needs `plugin: <name>`", to_string(node.kind)));
        return false;
      }
      PluginUse use;
      if (!parse_plugin_params(n, key, *info->plugin_kind, use)) return false;
      node.plugin = use.plugin;
      node.params = std::move(use.params);
    } else {
      if (plugin) {
        ctx_.error(plugin, key + ".plugin",
                   fmt::format("a {} node is built in; it takes no `plugin:`", to_string(node.kind)));
      }
      const ParamSchema& schema = node.kind == NodeKind::kCostmap      ? costmap_node_schema()
                                  : node.kind == NodeKind::kPredictors ? predictors_node_schema()
                                                                       : band_planner_node_schema();
      node.params = validate_params(n["params"], n, schema, key + ".params", fmt::format("{} node", to_string(node.kind)), ctx_);
    }
    if (const auto inputs = n["inputs"]) parse_inputs(inputs, key, node);
    if (node.kind == NodeKind::kCostmap) parse_layers(n["layers"], n, key, node);
    if (node.kind == NodeKind::kPredictors) parse_predictors(n["predictors"], n, key, node);
    if (node.kind == NodeKind::kBandPlanner) parse_band(n, key, node);
    return true;
  }

  // Reads `plugin:` and `params:` of `n` as a plugin of `kind`.
  bool parse_plugin_params(const YAML::Node& n, const std::string& key, PluginKind kind, PluginUse& use) {
    const auto plugin = n["plugin"];
    if (!plugin) {
      ctx_.error(n, key + ".plugin", "missing the required key 'plugin'");
      return false;
    }
    use.plugin = scalar(plugin, key + ".plugin", "a plugin name");
    use.instance = key;
    use.where = location_of(file_, n);
    const RegisteredPlugin* entry = registry_.find(kind, use.plugin);
    if (entry == nullptr) {
      ctx_.error(plugin, key + ".plugin",
                 fmt::format("unknown plugin: no {} plugin named '{}' ({})", to_string(kind), use.plugin,
                             known_plugins(registry_, kind)));
      return false;
    }
    use.params = validate_params(n["params"], n, entry->descriptor.schema, key + ".params",
                                 fmt::format("plugin {}", describe_plugin(kind, use.plugin)), ctx_);
    return true;
  }

  void parse_inputs(const YAML::Node& inputs, const std::string& key, NodeSpec& node) {
    if (!inputs.IsMap()) {
      ctx_.error(inputs, key + ".inputs", "inputs must be a map of slot -> node id");
      return;
    }
    for (const auto& item : inputs) {
      const std::string slot = item.first.Scalar();
      if (!item.second.IsScalar()) {
        ctx_.error(item.second, key + ".inputs." + slot, "an input names one node id");
        continue;
      }
      node.inputs[slot] = item.second.Scalar();
      input_marks_[node.id + "/" + slot] = item.second;
    }
  }

  void parse_layers(const YAML::Node& layers, const YAML::Node& n, const std::string& key, NodeSpec& node) {
    if (!layers) {
      ctx_.error(n, key + ".layers", "a costmap node needs a `layers:` list");
      return;
    }
    if (!layers.IsSequence()) {
      ctx_.error(layers, key + ".layers", "layers must be a list of {plugin: ..., params: {...}}");
      return;
    }
    if (too_many(layers, key + ".layers", "layers")) return;
    for (std::size_t i = 0; i < layers.size(); ++i) {
      const std::string k = fmt::format("{}.layers.{}", key, i);
      if (!check_keys(layers[i], {{"plugin", true}, {"params"}}, k, "a layer", ctx_)) continue;
      PluginUse use;
      if (parse_plugin_params(layers[i], k, PluginKind::kLayer, use)) node.layers.push_back(std::move(use));
    }
  }

  void parse_predictors(const YAML::Node& predictors, const YAML::Node& n, const std::string& key, NodeSpec& node) {
    if (!predictors || !predictors.IsMap()) {
      ctx_.error(predictors ? predictors : n, key + ".predictors",
                 "a predictors node needs `predictors:`, a map of instance id -> {plugin: ..., params: {...}}");
      return;
    }
    if (too_many(predictors, key + ".predictors", "predictors")) return;
    for (const auto& item : predictors) {
      const std::string id = item.first.Scalar();
      const std::string k = key + ".predictors." + id;
      if (!check_keys(item.second, {{"plugin", true}, {"params"}}, k, "a predictor", ctx_)) continue;
      PluginUse use;
      if (parse_plugin_params(item.second, k, PluginKind::kPredictor, use)) node.predictors.emplace_back(id, std::move(use));
    }
    const std::string& fallback = node.params.has("default") ? node.params.string("default") : std::string();
    if (!fallback.empty() && std::none_of(node.predictors.begin(), node.predictors.end(),
                                          [&](const auto& p) { return p.first == fallback; })) {
      ctx_.error(n["params"], key + ".params.default", fmt::format("default predictor '{}' is not defined under predictors", fallback));
    }
  }

  void parse_band(const YAML::Node& n, const std::string& key, NodeSpec& node) {
    if (const auto solver = n["solver"]) {
      if (check_keys(solver, {{"plugin", true}, {"params"}}, key + ".solver", "the solver block", ctx_)) {
        PluginUse use;
        if (parse_plugin_params(solver, key + ".solver", PluginKind::kSolver, use)) node.solver = std::move(use);
      }
    } else {
      ctx_.error(n, key + ".solver", "a band_planner node needs `solver: {plugin: lm}` (or ceres, ipopt)");
    }
    const auto terms = n["terms"];
    if (!terms || !terms.IsSequence()) {
      ctx_.error(terms ? terms : n, key + ".terms", "a band_planner node needs `terms:`, a list of {plugin, weight, params}");
      return;
    }
    if (too_many(terms, key + ".terms", "terms")) return;
    for (std::size_t i = 0; i < terms.size(); ++i) {
      const std::string k = fmt::format("{}.terms.{}", key, i);
      const YAML::Node t = terms[i];
      if (!check_keys(t, {{"plugin", true}, {"weight"}, {"enabled"}, {"role"}, {"adaptive_weight"}, {"modes"}, {"params"}},
                      k, "a term", ctx_)) {
        continue;
      }
      TermUse use;
      if (const auto w = t["weight"]) {
        try {
          use.weight = w.as<double>();
          if (!std::isfinite(use.weight) || use.weight < 0.0) ctx_.error(w, k + ".weight", "a term weight must be a finite number >= 0");
        } catch (const YAML::Exception&) {
          ctx_.error(w, k + ".weight", "a term weight must be a number");
        }
      }
      if (const auto e = t["enabled"]) {
        if (e.IsScalar() && (e.Scalar() == "true" || e.Scalar() == "false")) use.enabled = e.Scalar() == "true";
        else ctx_.error(e, k + ".enabled", "enabled must be true or false");
      }
      if (const auto a = t["adaptive_weight"]) {
        if (a.IsScalar() && (a.Scalar() == "true" || a.Scalar() == "false")) use.adaptive_weight = a.Scalar() == "true";
        else ctx_.error(a, k + ".adaptive_weight", "adaptive_weight must be true or false");
      }
      if (const auto m = t["modes"]) parse_term_modes(m, k + ".modes", use);
      if (const auto r = t["role"]) {
        if (r.IsScalar() && r.Scalar() == "penalty") use.role = TermRole::kPenalty;
        else if (r.IsScalar() && r.Scalar() == "constraint") use.role = TermRole::kConstraint;
        else ctx_.error(r, k + ".role", "role must be penalty or constraint");
      }
      if (parse_plugin_params(t, k, PluginKind::kTerm, use)) node.terms.push_back(std::move(use));
    }
    check_solver_capabilities(n, key, node);
  }

  // `modes: [SingleBand, DualBand, VelObs, Backoff]`: the planning modes in which the term is used.
  void parse_term_modes(const YAML::Node& m, const std::string& key, TermUse& use) {
    if (!m.IsSequence() || m.size() == 0) {
      ctx_.error(m, key, "modes must be a non-empty list of SingleBand, DualBand, VelObs, Backoff");
      return;
    }
    use.modes.fill(false);
    for (std::size_t i = 0; i < m.size(); ++i) {
      const YAML::Node v = m[i];
      PlanningMode mode = PlanningMode::kSingleBand;
      if (v.IsScalar() && planning_mode_from_string(v.Scalar(), mode)) {
        use.modes[static_cast<std::size_t>(mode)] = true;
      } else {
        ctx_.error(v, fmt::format("{}.{}", key, i),
                   fmt::format("unknown planning mode '{}' (SingleBand, DualBand, VelObs, Backoff)",
                               v.IsScalar() ? v.Scalar() : std::string("?")));
      }
    }
  }

  // A solver must be able to do what the terms ask of it (constraints), checked on an instance.
  void check_solver_capabilities(const YAML::Node& n, const std::string& key, const NodeSpec& node) {
    if (!node.solver) return;
    PluginPtr<Solver> solver;
    if (!registry_.create<Solver>(node.solver->plugin, solver)) return;
    const SolverCapabilities caps = solver->capabilities();
    for (std::size_t i = 0; i < node.terms.size(); ++i) {
      if (node.terms[i].role == TermRole::kConstraint && !caps.constraints) {
        ctx_.error(n["terms"][i]["role"], fmt::format("{}.terms.{}.role", key, i),
                   fmt::format("term '{}' has role constraint, but solver '{}' cannot handle constraints (it is "
                               "least-squares only); use role: penalty or a solver with constraints, e.g. ipopt",
                               node.terms[i].plugin, node.solver->plugin));
      }
    }
  }

  // Checks inputs; returns false when it found a problem.
  bool check_graph() {
    const std::size_t before = diagnostics_.size();
    for (const auto& n : spec_.nodes) by_id_[n.id] = &n;
    const auto& by_id = by_id_;
    for (const auto& n : spec_.nodes) {
      const std::vector<Slot> slots = slots_of(n.kind);
      for (const auto& [slot, target] : n.inputs) {
        const YAML::Node& at = input_marks_[n.id + "/" + slot];
        const std::string key = fmt::format("nodes.{}.inputs.{}", n.id, slot);
        const auto found = by_id.find(target);
        if (found == by_id.end()) {
          // A node that exists but failed its own validation was reported already.
          if (!declared_ids_.count(target)) {
            ctx_.error(at, key, fmt::format("input '{}' of node '{}' names no node '{}'", slot, n.id, target));
          }
          continue;
        }
        if (n.kind == NodeKind::kSink) continue;
        const std::string& slot_name = slot;  // clang 14 cannot capture a structured binding
        const auto s = std::find_if(slots.begin(), slots.end(), [&](const Slot& x) { return slot_name == x.name; });
        if (s == slots.end()) {
          std::vector<std::string> names;
          for (const auto& x : slots) names.emplace_back(x.name);
          ctx_.error(at, key, fmt::format("a {} node has no input '{}' ({})", to_string(n.kind), slot,
                                          names.empty() ? std::string("it takes no inputs")
                                                        : fmt::format("inputs: {}", fmt::join(names, ", "))));
          continue;
        }
        if (std::find(s->kinds.begin(), s->kinds.end(), found->second->kind) == s->kinds.end()) {
          ctx_.error(at, key, fmt::format("input '{}' of node '{}' must be a {} node, but '{}' is a {} node", slot, n.id,
                                          to_string(s->kinds.front()), target, to_string(found->second->kind)));
        }
      }
      for (const auto& s : slots) {
        if (s.required && n.inputs.count(s.name) == 0) {
          diagnostics_.add(n.where, fmt::format("nodes.{}.inputs.{}", n.id, s.name),
                           fmt::format("node '{}' ({}) needs input '{}'", n.id, to_string(n.kind), s.name));
        }
      }
    }
    check_band_predictors();
    return diagnostics_.size() == before;
  }

  // A band planner's `predictor` must be an instance of the predictors node it reads.
  void check_band_predictors() {
    for (const auto& n : spec_.nodes) {
      if (n.kind != NodeKind::kBandPlanner || !n.params.has("predictor")) continue;
      const std::string& wanted = n.params.string("predictor");
      if (wanted.empty()) continue;
      std::string source;
      if (auto it = n.inputs.find("predictions"); it != n.inputs.end()) source = it->second;
      for (const auto& m : spec_.nodes)
        if (source.empty() && m.kind == NodeKind::kPredictors) source = m.id;
      const auto found = by_id_.find(source);
      const std::string key = fmt::format("nodes.{}.params.predictor", n.id);
      if (found == by_id_.end()) {
        diagnostics_.add(n.where, key, fmt::format("predictor '{}' named, but the pipeline has no predictors node", wanted));
        continue;
      }
      const auto& instances = found->second->predictors;
      if (std::none_of(instances.begin(), instances.end(), [&](const auto& p) { return p.first == wanted; })) {
        std::vector<std::string> names;
        for (const auto& p : instances) names.push_back(p.first);
        diagnostics_.add(n.where, key, fmt::format("predictor '{}' is not an instance of predictors node '{}' ({})", wanted,
                                                   source, fmt::join(names, ", ")));
      }
    }
  }

  const YamlFile& file_;
  const PluginRegistry& registry_;
  Diagnostics& diagnostics_;
  ValidationContext ctx_;
  PipelineSpec spec_;
  std::map<std::string, YAML::Node> input_marks_;
  std::set<std::string> declared_ids_;
  std::map<std::string, const NodeSpec*> by_id_;
};

}  // namespace

std::optional<PipelineSpec> validate_pipeline(const YamlFile& file, const PluginRegistry& registry,
                                              Diagnostics& diagnostics) {
  return PipelineValidator(file, registry, diagnostics).run();
}

std::optional<PipelineSpec> load_pipeline(const std::filesystem::path& path, const std::vector<Override>& overrides,
                                          const PluginRegistry& registry, Diagnostics& diagnostics) {
  auto file = load_yaml_with_overrides(path, overrides, diagnostics);
  if (!file) return std::nullopt;
  return validate_pipeline(*file, registry, diagnostics);
}

}  // namespace hanav::framework
