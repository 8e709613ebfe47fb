// Solver conformance in closed loop (issue #15; HOUSE_STYLE.md rule 11): the open-loop suite solves
// cold problems, but the band planner runs warm, cycle after cycle, on a problem that moves. Here
// every solver plugin drives a simulated unicycle with the bench planner (make_bench_planner: the
// teb_baseline terms) and its band kept across cycles (warm start), 10 cycles per second, along the
// bench's L-turn between walls and its 10 m corridor with pillars to weave through.
// Every backend must keep making progress (no 3 s without 0.3 m along the path, the goal reached
// within the cycle budget) and its mean cost per cycle must stay within a factor of lm's. Before
// the fixes of issue #15, ceres stood still after a few metres (every cycle "ok", cost stuck) and
// ipopt crawled with metre-long Gauss-Newton steps backtracked to nothing.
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

struct LoopOutcome {
  bool every_cycle_ok = true;
  std::string first_failure;
  bool reached_goal = false;
  int cycles = 0;
  double longest_stall_s = 0.0;  // longest time without 0.3 m of progress along the path
  double mean_cost = 0.0;
};

constexpr double kDt = 0.1;   // s per cycle (10 Hz)
constexpr int kMaxCycles = 400;

// Remaining path length from the point nearest to `p`.
double remaining(const hanav::Path& path, const hanav::Pose2D& p) {
  std::size_t nearest = 0;
  double best = 1e300;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double d = std::hypot(path[i].x - p.x, path[i].y - p.y);
    if (d < best) best = d, nearest = i;
  }
  double length = 0.0;
  for (std::size_t i = nearest + 1; i < path.size(); ++i) length += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  return length;
}

LoopOutcome drive(const std::string& solver, const std::string& problem_name, const hanav::Params& solver_params = {}) {
  LoopOutcome out;
  hb::BenchOptions options;
  options.warm_start = true;
  options.solver_params = solver_params;
  hanav::framework::optim::BandPlanner planner;
  std::vector<std::unique_ptr<hanav::PluginHost>> hosts;
  const hanav::Status made = hb::make_bench_planner(loaded().registry, solver, options, planner, hosts);
  EXPECT_TRUE(made) << made.message();
  if (!made) return out;
  hb::BenchProblem problem;
  for (hb::BenchProblem& p : hb::make_bench_problems())
    if (p.name == problem_name) problem = std::move(p);
  EXPECT_EQ(problem.name, problem_name);
  hanav::WorldSnapshot world = problem.world;
  double best_remaining = remaining(problem.path, world.robot.pose), last_progress = 0.0, cost_sum = 0.0;
  for (int k = 0; k < kMaxCycles; ++k) {
    world.time = k * kDt;
    hanav::framework::optim::PlanRequest request;
    request.robot = world.robot;
    request.goal = problem.path.back();
    request.global_path = &problem.path;
    request.costmap = &problem.costmap;
    request.world = &world;
    const hanav::framework::optim::PlanResult r = planner.plan(request);
    out.cycles = k + 1;
    if (!r.status) {
      if (out.every_cycle_ok) out.first_failure = "cycle " + std::to_string(k) + ": " + r.status.message();
      out.every_cycle_ok = false;
    }
    if (r.goal_reached) {
      out.reached_goal = true;
      break;
    }
    cost_sum += r.final_cost;
    // The base follows the command exactly (unicycle), the humans walk on.
    hanav::RobotState& robot = world.robot;
    robot.pose.theta = hanav::normalize_angle(robot.pose.theta + r.command.omega * kDt);
    robot.pose.x += std::cos(robot.pose.theta) * r.command.vx * kDt;
    robot.pose.y += std::sin(robot.pose.theta) * r.command.vx * kDt;
    robot.velocity = r.command;
    for (hanav::HumanTrack& h : world.humans) {
      h.pose.x += h.velocity.vx * kDt;
      h.pose.y += h.velocity.vy * kDt;
    }
    const double left = remaining(problem.path, robot.pose);
    if (best_remaining - left >= 0.3) best_remaining = left, last_progress = world.time;
    out.longest_stall_s = std::max(out.longest_stall_s, world.time - last_progress);
  }
  out.mean_cost = cost_sum / std::max(1, out.cycles);
  return out;
}

class SolverClosedLoop : public ::testing::TestWithParam<std::string> {};

TEST_P(SolverClosedLoop, EveryBackendDrivesTheRobotToTheGoalAtLmsCost) {
  ASSERT_FALSE(loaded().solvers.empty()) << "no solver plugin in " << HANAV_BUILD_PLUGIN_DIR;
  for (const std::string& problem : {std::string("l_turn/50/0"), std::string("corridor_pillars/50/0")}) {
    const LoopOutcome lm = drive("lm", problem);
    const LoopOutcome it = drive(GetParam(), problem);
    SCOPED_TRACE(GetParam() + " on " + problem);
    EXPECT_TRUE(it.every_cycle_ok) << it.first_failure;
    EXPECT_TRUE(it.reached_goal) << "after " << it.cycles << " cycles";
    EXPECT_LT(it.longest_stall_s, 3.0);
    // Within a factor 2 of lm's time to the goal and of its mean cost per cycle.
    EXPECT_LT(it.cycles, 2 * lm.cycles);
    EXPECT_LT(it.mean_cost, 2.0 * lm.mean_cost) << "lm " << lm.mean_cost;
    EXPECT_GT(it.mean_cost, 0.5 * lm.mean_cost) << "lm " << lm.mean_cost;
    std::printf("%-6s %-24s cycles %3d (lm %3d)  mean cost %.4g (lm %.4g)  longest stall %.1f s\n", GetParam().c_str(),
                problem.c_str(), it.cycles, lm.cycles, it.mean_cost, lm.mean_cost, it.longest_stall_s);
  }
}

// The test can fail: ceres set up as it was before issue #15 (Ceres' Marquardt damping, every solve
// from radius 1e4, a rejected step ending the solve) does not get the robot to the goal.
TEST(SolverClosedLoopControl, CeresAsBeforeIssue15StallsAndIsCaught) {
  if (std::find(loaded().solvers.begin(), loaded().solvers.end(), "ceres") == loaded().solvers.end()) GTEST_SKIP();
  hanav::Params old;
  old.set("damping", std::string("marquardt"));
  old.set("warm_trust_region", false);
  old.set("max_retries", std::int64_t{1});
  const LoopOutcome it = drive("ceres", "corridor_pillars/50/0", old);
  std::printf("ceres as before issue 15: reached the goal %s after %d cycles, longest stall %.1f s\n",
              it.reached_goal ? "yes" : "no", it.cycles, it.longest_stall_s);
  EXPECT_TRUE(!it.reached_goal || it.longest_stall_s >= 3.0)
      << "cycles " << it.cycles << ", longest stall " << it.longest_stall_s << " s";
}

INSTANTIATE_TEST_SUITE_P(AllSolverPlugins, SolverClosedLoop, ::testing::ValuesIn(loaded().solvers),
                         [](const ::testing::TestParamInfo<std::string>& param) { return param.param; });

}  // namespace
