// `hanav plan`: the demo until the simulator lands. Builds the pipeline's first costmap and global
// planner from real plugins, plans one path, prints its metrics and draws it.
#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "framework/app/commands.hpp"
#include "framework/config/pipeline.hpp"
#include "framework/core/log.hpp"
#include "framework/pipeline/pipeline.hpp"
#include "framework/plugin_host/guard.hpp"
#include "framework/render/map_svg.hpp"

namespace hanav::framework::app {

namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int run_plan(const GlobalOptions& options, const PlanOptions& plan) {
  PluginRegistry registry;
  if (!load_plugins(options, registry)) return 1;
  Diagnostics diagnostics;
  std::vector<Override> overrides;
  for (const auto& s : plan.sets) {
    Override o;
    if (parse_override(s, o, diagnostics)) overrides.push_back(o);
  }
  if (!diagnostics.empty()) {  // a malformed --set is an error, never ignored
    fmt::print(stderr, "{}", diagnostics.format());
    return 1;
  }
  auto spec = load_pipeline(plan.pipeline, overrides, registry, diagnostics);
  if (!spec) {
    fmt::print(stderr, "{}", diagnostics.format());
    return 1;
  }
  const auto t_build = std::chrono::steady_clock::now();
  std::unique_ptr<Pipeline> pipeline;
  if (Status s = Pipeline::build(*spec, registry, pipeline); !s) {
    log::error("{}: {}", plan.pipeline, s.message());
    return s.code() == StatusCode::kNotImplemented ? 2 : 1;
  }
  const double build_ms = ms_since(t_build);
  const std::string planner_id = pipeline->first_node(NodeKind::kGlobalPlanner);
  if (planner_id.empty()) {
    log::error("{}: the pipeline has no global_planner node to plan with", plan.pipeline);
    return 1;
  }
  const std::string costmap_id = spec->node(planner_id)->inputs.at("costmap");
  LayeredCostmap& costmap = *pipeline->costmap(costmap_id);
  GlobalPlanner& planner = *pipeline->global_planner(planner_id);

  WorldSnapshot world;
  world.robot.pose = {plan.start[0], plan.start[1], plan.start[2]};
  const Pose2D goal{plan.goal[0], plan.goal[1], plan.goal[2]};
  world.goal = goal;

  const auto t_costmap = std::chrono::steady_clock::now();
  if (Status s = costmap.update(world); !s) {
    log::error("costmap '{}': {}", costmap_id, s.message());
    return 1;
  }
  const double costmap_ms = ms_since(t_costmap);

  Path path;
  PlanStatistics stats;
  const auto t_plan = std::chrono::steady_clock::now();
  const Status planned = guarded(spec->node(planner_id)->plugin, [&] {
    return planner.plan(costmap.costmap(), world.robot.pose, goal, path, &stats);
  });
  const double plan_ms = ms_since(t_plan);

  CycleOutput cycle;
  cycle.robot = world.robot;
  cycle.status = planned;
  cycle.global_path = planned ? &path : nullptr;
  for (auto& [id, sink] : pipeline->sinks()) {
    Status s = guarded(id, [&] {
      Status c = sink->consume(cycle);
      return c ? sink->flush() : c;
    });
    if (!s) log::error("sink '{}': {}", id, s.message());
  }

  const GridGeometry& geo = costmap.costmap().geometry();
  nlohmann::json metrics{{"pipeline", spec->name},
                         {"status", to_string(planned.code())},
                         {"map_cells", {geo.size_x, geo.size_y}},
                         {"resolution_m", geo.resolution},
                         {"build_ms", build_ms},
                         {"costmap_ms", costmap_ms},
                         {"plan_ms", plan_ms},
                         {"path_length_m", planned ? stats.length_m : 0.0},
                         {"path_points", path.size()},
                         {"expanded_cells", stats.expanded_cells}};
  if (!plan.svg.empty()) {
    std::vector<render::SvgPath> paths;
    if (planned) paths.push_back({path, "#d62728", "astar path"});
    const std::string title = fmt::format("{}: {} ({:.1f} m, {} cells expanded)", spec->name,
                                          planned ? "path found" : planned.message(), stats.length_m, stats.expanded_cells);
    std::ofstream out(plan.svg);
    out << render::costmap_svg(costmap.costmap(), paths,
                               {{world.robot.pose, "#2ca02c", "start"}, {goal, "#1f77b4", "goal"}}, title);
    if (!out) {
      log::error("cannot write {}", plan.svg);
      return 1;
    }
    metrics["svg"] = plan.svg;
  }
  if (plan.json) {
    fmt::print("{}\n", metrics.dump(2));
  } else {
    fmt::print("pipeline        {}\nstatus          {}{}\nmap             {} x {} cells at {} m\n", spec->name,
               to_string(planned.code()), planned ? "" : " (" + planned.message() + ")", geo.size_x, geo.size_y,
               geo.resolution);
    fmt::print("build           {:.1f} ms\ncostmap update  {:.1f} ms\nplan            {:.2f} ms\n", build_ms,
               costmap_ms, plan_ms);
    fmt::print("path length     {:.2f} m ({} poses, {} cells expanded)\n", stats.length_m, path.size(),
               stats.expanded_cells);
    if (!plan.svg.empty()) fmt::print("picture         {}\n", plan.svg);
  }
  return planned ? 0 : 1;
}

}  // namespace hanav::framework::app
