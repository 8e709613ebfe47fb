// Solver conformance on joint problems (issue #8): the robot band and 1 or 3 human bands bound
// together with every human-band and social term but ttc_plus (the bench's joint planner), from the
// same start, solved to convergence by every solver plugin. Each must reach the same minimum as lm within 1 %:
// the joint layout (variables by time slice, robot-and-human and human-pair windows, free start dt
// of every band) is the same ProblemView for all of them.
//
// The problems are chosen to have one clear minimum: humans walking beside the robot's way in the
// same direction (close enough that the social terms are active, far enough that no one has to
// decide on which side to pass), in open space. ttc_plus is left out: CoHAN's near-miss branch
// makes its cost jump where f = (C.V)^2 - |V|^2 (|C|^2 - R^2) changes sign (a factor cos(angle)
// between the branches, plugins/terms/ttc_plus/README.md), and ipopt's line search stalls at that
// jump (3.6 % above lm's minimum with it on robot + 3 humans; within 0.1 % without). CoHAN's
// published configuration has it off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "framework/bench/bench_problems.hpp"
#include "framework/bench/bench_runner.hpp"
#include "framework/plugin_host/plugin_registry.hpp"

namespace hf = hanav::framework;
namespace hb = hanav::framework::bench;

namespace {

struct Loaded {
  Loaded() {
    registry.load_search_path(hf::PluginSearchPath{{HANAV_BUILD_PLUGIN_DIR}});
    for (const hf::RegisteredPlugin* p : registry.list())
      if (p->descriptor.kind == hanav::PluginKind::kSolver) solvers.push_back(p->descriptor.name);
  }
  hf::PluginRegistry registry;
  std::vector<std::string> solvers;
};

Loaded& loaded() {
  static Loaded l;
  return l;
}

// The bench's joint problems with one clear minimum: the robot drives 6 m along +x while humans
// walk beside it in its direction, 1.0-2.0 m to the side (bench_problems.hpp, "beside/30/hb<k>").
hb::BenchProblem walking_beside(int humans) {
  const std::string name = "beside/30/hb" + std::to_string(humans);
  for (hb::BenchProblem& p : hb::make_bench_problems())
    if (p.name == name) return std::move(p);
  ADD_FAILURE() << "no bench problem " << name;
  return {};
}

hf::optim::PlanResult converge(const std::string& solver, const hb::BenchProblem& problem) {
  hf::optim::BandPlanner planner;
  std::vector<std::unique_ptr<hanav::PluginHost>> hosts;
  hb::BenchOptions options;
  options.without_terms = {"ttc_plus"};
  const hanav::Status made = hb::make_bench_planner(loaded().registry, solver, options, planner, hosts, /*human_bands=*/true);
  EXPECT_TRUE(made) << made.message();
  hf::optim::PlanRequest request;
  request.robot = problem.world.robot;
  request.goal = problem.path.back();
  request.global_path = &problem.path;
  request.costmap = &problem.costmap;
  request.world = &problem.world;
  request.predictions = problem.predictions;
  request.mode = hanav::PlanningMode::kDualBand;
  hanav::SolveOptions solve;
  solve.max_iterations = 300;
  solve.function_tolerance = 1e-12;
  return planner.solve_fixed(request, solve);
}

class JointProblem : public ::testing::TestWithParam<int> {};

TEST_P(JointProblem, EverySolverReachesLmsMinimum) {
  const hb::BenchProblem problem = walking_beside(GetParam());
  const hf::optim::PlanResult reference = converge("lm", problem);
  ASSERT_TRUE(reference.status) << reference.status.message();
  ASSERT_EQ(reference.human_trajectories.size(), static_cast<std::size_t>(GetParam())) << "every human has a band";
  ASSERT_GT(reference.final_cost, 0.0);
  for (const std::string& solver : loaded().solvers) {
    const hf::optim::PlanResult r = converge(solver, problem);
    ASSERT_TRUE(r.status) << solver << ": " << r.status.message();
    EXPECT_NEAR(r.final_cost, reference.final_cost, 0.01 * reference.final_cost)
        << solver << " on " << problem.name << " (lm " << reference.final_cost << ")";
    RecordProperty(solver + "_cost", std::to_string(r.final_cost));
  }
}

INSTANTIATE_TEST_SUITE_P(RobotPlusHumans, JointProblem, ::testing::Values(1, 3));

}  // namespace
