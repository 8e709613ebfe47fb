// Pipeline validation: every kind of bad input is reported with file, line, column and key, all
// problems at once, before anything is built.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "framework/config/pipeline.hpp"
#include "hanav/global_planner.hpp"
#include "hanav/layer.hpp"
#include "hanav/register.hpp"
#include "hanav/sink.hpp"
#include "hanav/solver.hpp"
#include "hanav/term.hpp"

namespace hf = hanav::framework;
namespace fs = std::filesystem;

namespace {

struct NullLayer final : hanav::Layer {
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::Status on_geometry(const hanav::GridGeometry&) override { return {}; }
  void update_bounds(const hanav::LayerContext&, hanav::WorldBounds&) override {}
  void update_costs(const hanav::LayerContext&, hanav::Costmap&, const hanav::CellBounds&) override {}
};
struct NullPlanner final : hanav::GlobalPlanner {
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::Status plan(const hanav::Costmap&, const hanav::Pose2D&, const hanav::Pose2D&, hanav::Path&,
                     hanav::PlanStatistics*) override {
    return {};
  }
};
struct NullSink final : hanav::Sink {
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::Status consume(const hanav::CycleOutput&) override { return {}; }
  hanav::Status flush() override { return {}; }
};
struct NullTerm final : hanav::Term {
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::TermSignature signature() const override { return {}; }
  bool evaluate(const hanav::TermInput&, std::span<double> r, double*) const override {
    r[0] = 0;
    return true;
  }
};
struct NullSolver final : hanav::Solver {
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::SolverCapabilities capabilities() const override { return {}; }
  hanav::SolveResult solve(hanav::ProblemView&, const hanav::SolveOptions&) override { return {}; }
};

class PipelineValidation : public ::testing::Test {
 protected:
  void SetUp() override {
    using hanav::ParamSpec;
    ASSERT_TRUE(registry_.add_static(hanav::describe<NullLayer>(
        "grid", "1", "test layer",
        {ParamSpec::real("radius", 0.5).unit("m").range(0.0, 10.0), ParamSpec::boolean("flag", false),
         ParamSpec::string("mode", "a").one_of({"a", "b"}), ParamSpec::path("file", "x.txt")})));
    ASSERT_TRUE(registry_.add_static(hanav::describe<NullLayer>(
        "needs_map", "1", "test layer with a required key", {ParamSpec::required("map", hanav::ParamType::kPath)})));
    ASSERT_TRUE(registry_.add_static(hanav::describe<NullPlanner>("planner", "1", "test planner", {})));
    ASSERT_TRUE(registry_.add_static(hanav::describe<NullSink>("log", "1", "test sink", {})));
    ASSERT_TRUE(registry_.add_static(
        hanav::describe<NullTerm>("speed", "1", "test term", {ParamSpec::integer("count", 3).range(1, 10)})));
    ASSERT_TRUE(registry_.add_static(hanav::describe<NullSolver>("lm", "1", "test solver", {})));
    dir_ = fs::path(::testing::TempDir()) / ("hanav_pipeline_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_ / "pipelines");
    fs::create_directories(dir_ / "robots");
    fs::copy_file(fs::path(HANAV_TEST_FIXTURES) / "robots" / "test_bot.yaml", dir_ / "robots" / "test_bot.yaml",
                  fs::copy_options::overwrite_existing);
  }

  // Writes `text` as pipelines/p.yaml and validates it.
  std::optional<hf::PipelineSpec> validate(const std::string& text, const std::vector<std::string>& sets = {}) {
    path_ = dir_ / "pipelines" / "p.yaml";
    std::ofstream(path_) << text;
    diagnostics_ = {};
    std::vector<hf::Override> overrides;
    for (const auto& s : sets) {
      hf::Override o;
      EXPECT_TRUE(hf::parse_override(s, o, diagnostics_));
      overrides.push_back(o);
    }
    return hf::load_pipeline(path_, overrides, registry_, diagnostics_);
  }

  // True when some diagnostic is at `line` (1-based), names `key` and contains `text`.
  ::testing::AssertionResult has(int line, const std::string& key, const std::string& text) const {
    for (const auto& d : diagnostics_.items()) {
      if (d.where.line == line && d.where.file == path_.string() && d.key == key &&
          d.message.find(text) != std::string::npos && d.where.column > 0) {
        return ::testing::AssertionSuccess();
      }
    }
    return ::testing::AssertionFailure() << "no diagnostic at line " << line << " key '" << key << "' with '" << text
                                         << "'; got:\n" << diagnostics_.format();
  }

  hf::PluginRegistry registry_;
  fs::path dir_;
  fs::path path_;
  hf::Diagnostics diagnostics_;
};

const char* kGood = R"(hanav_pipeline: 1
name: good
robot: {profile: test_bot}
nodes:
  map:
    kind: costmap
    params: {resolution: 0.1}
    layers:
      - {plugin: grid, params: {radius: 1.5, mode: b}}
  planner: {plugin: planner, inputs: {costmap: map}}
  log: {plugin: log, inputs: {plan: planner}}
)";

}  // namespace

TEST_F(PipelineValidation, AcceptsAGoodPipelineAndSortsNodes) {
  const auto spec = validate(kGood);
  ASSERT_TRUE(spec) << diagnostics_.format();
  EXPECT_EQ(spec->name, "good");
  EXPECT_DOUBLE_EQ(spec->robot.max_vel_x, 0.7);
  EXPECT_DOUBLE_EQ(spec->robot.footprint_radius, 0.34);
  ASSERT_EQ(spec->order.size(), 3u);
  EXPECT_EQ(spec->order[0], "map");
  EXPECT_EQ(spec->order[1], "planner");
  EXPECT_EQ(spec->order[2], "log");
  const hf::NodeSpec* map = spec->node("map");
  ASSERT_EQ(map->layers.size(), 1u);
  EXPECT_DOUBLE_EQ(map->layers[0].params.real("radius"), 1.5);
  EXPECT_FALSE(map->layers[0].params.boolean("flag"));  // default filled in
  EXPECT_EQ(map->layers[0].params.string("mode"), "b");
  // Paths are resolved relative to the pipeline file.
  EXPECT_EQ(fs::path(map->layers[0].params.string("file")), (dir_ / "pipelines" / "x.txt").lexically_normal());
  EXPECT_DOUBLE_EQ(map->params.real("resolution"), 0.1);
  EXPECT_EQ(spec->node("planner")->kind, hf::NodeKind::kGlobalPlanner);  // inferred from the plugin
}

TEST_F(PipelineValidation, MalformedYamlNamesLineAndColumn) {
  EXPECT_FALSE(validate("hanav_pipeline: 1\nname: x\nnodes: {a: [1, 2}\n"));
  ASSERT_EQ(diagnostics_.size(), 1u);
  EXPECT_EQ(diagnostics_.items()[0].where.line, 3);
  EXPECT_NE(diagnostics_.items()[0].message.find("YAML syntax error"), std::string::npos);
}

TEST_F(PipelineValidation, UnknownKeysAtEveryLevel) {
  const std::string text = R"(hanav_pipeline: 1
name: x
colour: blue
robot: {profile: test_bot}
nodes:
  map:
    kind: costmap
    layerz: []
    layers:
      - {plugin: grid, params: {radius: 1.0, radious: 2.0}}
  planner: {plugin: planner, inputs: {costmap: map}, extra: 1}
)";
  EXPECT_FALSE(validate(text));
  EXPECT_TRUE(has(3, "colour", "unknown key 'colour'"));
  EXPECT_TRUE(has(8, "nodes.map.layerz", "unknown key 'layerz'"));
  EXPECT_TRUE(has(10, "nodes.map.layers.0.params.radious", "unknown parameter 'radious'"));
  EXPECT_TRUE(has(11, "nodes.planner.extra", "unknown key 'extra'"));
  EXPECT_EQ(diagnostics_.size(), 4u) << diagnostics_.format();
}

TEST_F(PipelineValidation, WrongTypesAndOutOfRangeValues) {
  const std::string text = R"(hanav_pipeline: 1
name: x
robot: {profile: test_bot, model: {max_vel_x: -1.0}}
nodes:
  map:
    kind: costmap
    params: {resolution: fine}
    layers:
      - plugin: grid
        params:
          radius: 11.0
          flag: maybe
          mode: c
  planner: {plugin: planner, inputs: {costmap: map}}
)";
  EXPECT_FALSE(validate(text));
  EXPECT_TRUE(has(3, "robot.model.max_vel_x", "out of range"));
  EXPECT_TRUE(has(7, "nodes.map.params.resolution", "must be a finite number"));
  EXPECT_TRUE(has(11, "nodes.map.layers.0.params.radius", "11 is out of range [0, 10]"));
  EXPECT_TRUE(has(12, "nodes.map.layers.0.params.flag", "must be true or false"));
  EXPECT_TRUE(has(13, "nodes.map.layers.0.params.mode", "is not one of: a, b"));
}

TEST_F(PipelineValidation, MissingRequiredParameterAndKeys) {
  const std::string text = R"(hanav_pipeline: 1
robot: {profile: test_bot}
nodes:
  map:
    kind: costmap
    layers:
      - {plugin: needs_map}
)";
  EXPECT_FALSE(validate(text));
  EXPECT_TRUE(has(1, "name", "missing the required key 'name'"));
  EXPECT_TRUE(has(7, "nodes.map.layers.0.params.map", "missing required parameter 'map'"));
}

TEST_F(PipelineValidation, MissingPluginNamesKindAndKnownPlugins) {
  const std::string text = R"(hanav_pipeline: 1
name: x
robot: {profile: test_bot}
nodes:
  map:
    kind: costmap
    layers:
      - {plugin: gird}
  local:
    kind: band_planner
    inputs: {costmap: map, path: planner}
    solver: {plugin: ceres}
    terms:
      - {plugin: speed, weight: 2.0, params: {count: 4}}
      - {plugin: velocity, weight: 1.0}
  planner: {plugin: astar, inputs: {costmap: map}}
)";
  EXPECT_FALSE(validate(text));
  EXPECT_TRUE(has(8, "nodes.map.layers.0.plugin", "no layer plugin named 'gird' (known: grid, needs_map)"));
  EXPECT_TRUE(has(12, "nodes.local.solver.plugin", "no solver plugin named 'ceres'"));
  EXPECT_TRUE(has(15, "nodes.local.terms.1.plugin", "no term plugin named 'velocity'"));
  EXPECT_TRUE(has(16, "nodes.planner.plugin", "unknown plugin 'astar'"));
}

TEST_F(PipelineValidation, TermModesAreKnownModeNames) {
  const std::string text = R"(hanav_pipeline: 1
name: x
robot: {profile: test_bot}
nodes:
  map:
    kind: costmap
    layers: [{plugin: grid}]
  local:
    kind: band_planner
    inputs: {costmap: map, path: planner}
    solver: {plugin: lm}
    terms:
      - {plugin: speed, modes: [SingleBand, Backof]}
      - {plugin: speed, modes: []}
      - {plugin: speed, modes: [DualBand, VelObs]}
  planner: {plugin: planner, inputs: {costmap: map}}
)";
  EXPECT_FALSE(validate(text));
  EXPECT_TRUE(has(13, "nodes.local.terms.0.modes.1", "unknown planning mode 'Backof'")) << diagnostics_.format();
  EXPECT_TRUE(has(14, "nodes.local.terms.1.modes", "non-empty list")) << diagnostics_.format();
  EXPECT_EQ(diagnostics_.size(), 2u) << diagnostics_.format();
  std::string good = text;
  good.replace(good.find("[SingleBand, Backof]"), 20, "[SingleBand, Backoff]");
  good.replace(good.find("modes: []"), 9, "weight: 1");
  diagnostics_ = {};
  const auto spec = validate(good);
  ASSERT_TRUE(spec) << diagnostics_.format();
  const auto& terms = spec->node("local")->terms;
  EXPECT_EQ(terms[0].modes, (std::array<bool, 4>{true, false, false, true}));
  EXPECT_EQ(terms[1].modes, (std::array<bool, 4>{true, true, true, true})) << "all modes without `modes:`";
  EXPECT_EQ(terms[2].modes, (std::array<bool, 4>{false, true, true, false}));
}

TEST_F(PipelineValidation, DanglingInputAndWrongInputKind) {
  const std::string text = R"(hanav_pipeline: 1
name: x
robot: {profile: test_bot}
nodes:
  map:
    kind: costmap
    layers: [{plugin: grid}]
  planner: {plugin: planner, inputs: {costmap: mapp}}
  other: {plugin: planner, inputs: {costmap: planner}}
  third: {plugin: planner, inputs: {costmap: map, sky: map}}
)";
  EXPECT_FALSE(validate(text));
  EXPECT_TRUE(has(8, "nodes.planner.inputs.costmap", "names no node 'mapp'"));
  EXPECT_TRUE(has(9, "nodes.other.inputs.costmap", "must be a costmap node, but 'planner' is a global_planner node"));
  EXPECT_TRUE(has(10, "nodes.third.inputs.sky", "has no input 'sky'"));
}

TEST_F(PipelineValidation, CycleIsReportedWithItsNodes) {
  const std::string text = R"(hanav_pipeline: 1
name: x
robot: {profile: test_bot}
nodes:
  a: {plugin: log, inputs: {x: b}}
  b: {plugin: log, inputs: {x: c}}
  c: {plugin: log, inputs: {x: a}}
  d: {plugin: log}
)";
  EXPECT_FALSE(validate(text));
  ASSERT_EQ(diagnostics_.size(), 1u) << diagnostics_.format();
  const std::string& m = diagnostics_.items()[0].message;
  EXPECT_NE(m.find("cycle"), std::string::npos) << m;
  EXPECT_NE(m.find("a -> "), std::string::npos) << m;
  EXPECT_NE(m.find("b"), std::string::npos) << m;
  EXPECT_NE(m.find("c"), std::string::npos) << m;
  EXPECT_GT(diagnostics_.items()[0].where.line, 4);
}

TEST_F(PipelineValidation, MissingRobotProfileNamesWhereItLooked) {
  const std::string text = "hanav_pipeline: 1\nname: x\nrobot: {profile: r2d2}\nnodes:\n  d: {plugin: log}\n";
  EXPECT_FALSE(validate(text));
  EXPECT_TRUE(has(3, "robot.profile", "robot profile 'r2d2' not found"));
}

TEST_F(PipelineValidation, OverridesApplyBeforeValidation) {
  auto spec = validate(kGood, {"nodes.map.layers.0.params.radius=2.5", "nodes.map.params.resolution=0.2"});
  ASSERT_TRUE(spec) << diagnostics_.format();
  EXPECT_DOUBLE_EQ(spec->node("map")->layers[0].params.real("radius"), 2.5);
  EXPECT_DOUBLE_EQ(spec->node("map")->params.real("resolution"), 0.2);
  // A bad override is validated like file content, and says it came from --set.
  EXPECT_FALSE(validate(kGood, {"nodes.map.layers.0.params.radius=far"}));
  ASSERT_EQ(diagnostics_.size(), 1u);
  EXPECT_NE(diagnostics_.items()[0].where.file.find("--set"), std::string::npos) << diagnostics_.format();
  EXPECT_EQ(diagnostics_.items()[0].key, "nodes.map.layers.0.params.radius");
  // Indexing past the end of a list is an error naming the override.
  EXPECT_FALSE(validate(kGood, {"nodes.map.layers.3.params.radius=1"}));
  EXPECT_NE(diagnostics_.format().find("not an index"), std::string::npos) << diagnostics_.format();
}

TEST_F(PipelineValidation, AllProblemsAreReportedTogether) {
  const std::string text = R"(hanav_pipeline: 2
name: x
robot: {profile: test_bot}
nodes:
  map: {kind: costmap, layers: [{plugin: grid, params: {radius: -1}}, {plugin: nope}]}
  planner: {plugin: planner, inputs: {costmap: map}, params: {speed: 1}}
)";
  EXPECT_FALSE(validate(text));
  EXPECT_GE(diagnostics_.size(), 4u) << diagnostics_.format();
}

// Bounded work (issue #12): the graph sort is linear, so a long chain declared backwards sorts
// into dependency order; more than kMaxPipelineItems nodes or layers is a located error.
TEST_F(PipelineValidation, ALongChainDeclaredBackwardsIsSortedIntoDependencyOrder) {
  const int n = static_cast<int>(hf::kMaxPipelineItems);
  std::string text = "hanav_pipeline: 1\nname: x\nrobot: {profile: test_bot}\nnodes:\n";
  for (int i = 0; i < n; ++i) {
    text += "  n" + std::to_string(i) + ": {plugin: log" + (i + 1 < n ? ", inputs: {x: n" + std::to_string(i + 1) + "}" : "") + "}\n";
  }
  const auto spec = validate(text);
  ASSERT_TRUE(spec) << diagnostics_.format();
  ASSERT_EQ(spec->order.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) EXPECT_EQ(spec->order[static_cast<std::size_t>(i)], "n" + std::to_string(n - 1 - i));
}

TEST_F(PipelineValidation, TooManyNodesOrLayersIsALocatedError) {
  const int n = static_cast<int>(hf::kMaxPipelineItems) + 1;
  std::string nodes = "hanav_pipeline: 1\nname: x\nrobot: {profile: test_bot}\nnodes:\n";
  for (int i = 0; i < n; ++i) nodes += "  n" + std::to_string(i) + ": {plugin: log}\n";
  EXPECT_FALSE(validate(nodes));
  EXPECT_TRUE(has(5, "nodes", "257 nodes: at most 256 are allowed"));
  std::string layers = "hanav_pipeline: 1\nname: x\nrobot: {profile: test_bot}\nnodes:\n  map:\n    kind: costmap\n    layers:\n";
  for (int i = 0; i < n; ++i) layers += "      - {plugin: grid}\n";
  EXPECT_FALSE(validate(layers));
  EXPECT_TRUE(has(8, "nodes.map.layers", "257 layers: at most 256 are allowed"));
}

TEST_F(PipelineValidation, ANodeIdDeclaredTwiceIsALocatedError) {
  EXPECT_FALSE(validate("hanav_pipeline: 1\nname: x\nrobot: {profile: test_bot}\nnodes:\n  a: {plugin: log}\n  a: {plugin: log}\n"));
  EXPECT_TRUE(has(6, "nodes.a", "node id 'a' is declared twice"));
}
