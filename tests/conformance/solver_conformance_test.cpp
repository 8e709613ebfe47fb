// Solver conformance: every solver plugin in the build tree's plugin folder, loaded through the real
// registry, solves the same small problems with known optima (solver_problems.hpp):
//   (a) linear least squares, (b) a nonlinear curve fit from a poor start, (c) angles whose optima
//   sit near +-pi, (d) a 30-knot band-like chain (and the same solver after the structure changes),
//   (e) an active inequality constraint and (f) an active bound - only for solvers whose
//   capabilities() say so; the others are never handed those problems.
// Every solve must land within tolerance of the optimum, write the values back (angles in
// (-pi, pi]), report sum r^2 (not Ceres' 0.5 sum r^2) before and after, converge or stop at the
// iteration limit after > 0 iterations; NaN residuals give numerical_failure; a deadline in the
// past or a tight one is honoured.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "framework/plugin_host/plugin_registry.hpp"
#include "hanav/solver.hpp"
#include "solver_problems.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace hf = hanav::framework;
namespace ht = hanav::testing;
using hanav::SolveOptions;
using hanav::SolveResult;
using hanav::SolveStatus;

namespace {

// Every plugin library of the build tree's plugin folder, loaded once, on first use (gtest asks for
// the parameter list after main() starts).
struct LoadedSolvers {
  LoadedSolvers() {
    for (const hanav::Status& problem : registry.load_search_path(hf::PluginSearchPath{{HANAV_BUILD_PLUGIN_DIR}}))
      load_errors.push_back(problem.message());
    for (const hf::RegisteredPlugin* p : registry.list())
      if (p->descriptor.kind == hanav::PluginKind::kSolver) names.push_back(p->descriptor.name);
  }
  hf::PluginRegistry registry;
  std::vector<std::string> load_errors;
  std::vector<std::string> names;
};

LoadedSolvers& loaded() {
  static LoadedSolvers solvers;
  return solvers;
}

std::vector<std::string> solver_names() { return loaded().names; }

std::vector<std::string> expected_solvers() {
  std::vector<std::string> names;
  std::stringstream list(HANAV_EXPECTED_SOLVERS);
  for (std::string name; std::getline(list, name, ',');)
    if (!name.empty()) names.push_back(name);
  return names;
}

SolveOptions generous() {
  SolveOptions o;
  o.max_iterations = 200;
  o.function_tolerance = 1e-12;
  return o;
}

double cost_tolerance(double optimum) { return 1e-6 * std::max(1.0, optimum); }

TEST(SolverConformanceSetup, EveryBuiltSolverPluginIsLoaded) {
  // Libraries of other kinds that fail to load are their own suites' business: shown, not failed.
  for (const std::string& e : loaded().load_errors)
    std::cerr << "note: plugin folder " << HANAV_BUILD_PLUGIN_DIR << ": " << e << "\n";
  const std::vector<std::string>& found = loaded().names;
  for (const std::string& name : expected_solvers())
    EXPECT_NE(std::find(found.begin(), found.end(), name), found.end())
        << "solver '" << name << "' was built but did not load from " << HANAV_BUILD_PLUGIN_DIR;
  EXPECT_FALSE(found.empty());
}

class SolverConformance : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const hf::RegisteredPlugin* plugin = loaded().registry.find(hanav::PluginKind::kSolver, GetParam());
    ASSERT_NE(plugin, nullptr);
    const hanav::Status created = loaded().registry.create<hanav::Solver>(GetParam(), solver_);
    ASSERT_TRUE(created) << created.message();
    const hanav::Status configured = solver_->configure(ht::params_from_schema(plugin->descriptor.schema), host_);
    ASSERT_TRUE(configured) << configured.message();
  }

  // Solves `p` and checks everything a successful solve promises.
  SolveResult solve_and_check(ht::ReferenceProblem& p, const SolveOptions& options = generous()) {
    const double start_cost = p.problem->cost();
    const SolveResult r = solver_->solve(*p.problem, options);
    SCOPED_TRACE(p.name + " with " + GetParam());
    EXPECT_TRUE(r.status == SolveStatus::kConverged || r.status == SolveStatus::kMaxIterations)
        << "status " << to_string(r.status);
    EXPECT_GT(r.iterations, 0);
    EXPECT_NEAR(r.initial_cost, start_cost, 1e-9 * std::max(1.0, start_cost)) << "initial cost is not sum r^2";
    EXPECT_NEAR(r.final_cost, p.optimal_cost, cost_tolerance(p.optimal_cost));
    const double written_cost = p.problem->cost();
    EXPECT_NEAR(r.final_cost, written_cost, 1e-9 * std::max(1.0, written_cost))
        << "final cost is not sum r^2 at the values written back";
    EXPECT_GE(r.solve_time_ms, 0.0);
    const auto x = p.problem->values();
    EXPECT_EQ(x.size(), p.solution.size());
    for (std::size_t i = 0; i < std::min(x.size(), p.solution.size()); ++i) {
      if (p.is_angle[i]) {
        EXPECT_GT(x[i], -std::numbers::pi) << "angle " << i << " not wrapped";
        EXPECT_LE(x[i], std::numbers::pi) << "angle " << i << " not wrapped";
        EXPECT_LT(ht::angle_distance(x[i], p.solution[i]), p.value_tolerance) << "variable " << i << " = " << x[i];
      } else {
        EXPECT_NEAR(x[i], p.solution[i], p.value_tolerance) << "variable " << i;
      }
    }
    return r;
  }

  hanav::testing::FakeHost host_{"conformance.solver"};
  hf::PluginPtr<hanav::Solver> solver_;
};

TEST_P(SolverConformance, LinearLeastSquares) {
  ht::ReferenceProblem p = ht::make_linear_fit();
  solve_and_check(p);
}

TEST_P(SolverConformance, NonlinearCurveFitFromAPoorStart) {
  ht::ReferenceProblem p = ht::make_exponential_fit();
  solve_and_check(p);
}

TEST_P(SolverConformance, AnglesNearPiCrossTheCutAndStayWrapped) {
  ht::ReferenceProblem p = ht::make_angles_near_pi();
  solve_and_check(p);
}

TEST_P(SolverConformance, BandLikeChain) {
  ht::ReferenceProblem p = ht::make_band_chain(30);
  solve_and_check(p);
}

TEST_P(SolverConformance, SameSolverFollowsStructureChangesAndNewProblems) {
  ht::ReferenceProblem p = ht::make_band_chain(30);
  solve_and_check(p);
  auto& chain = static_cast<ht::BandChainProblem&>(*p.problem);
  chain.resize(20);  // new structure version, same object
  ht::fill_band_solution(p, 20);
  solve_and_check(p);
  ht::ReferenceProblem other = ht::make_band_chain(25);  // another object
  solve_and_check(other);
  ht::ReferenceProblem fit = ht::make_linear_fit();
  solve_and_check(fit);
}

TEST_P(SolverConformance, WarmStartAtTheOptimumStaysThere) {
  ht::ReferenceProblem p = ht::make_band_chain(30);
  solve_and_check(p);
  const std::vector<double> optimum(p.problem->values().begin(), p.problem->values().end());
  const SolveResult r = solver_->solve(*p.problem, generous());
  EXPECT_NE(r.status, SolveStatus::kNumericalFailure);
  EXPECT_NEAR(r.final_cost, p.optimal_cost, cost_tolerance(p.optimal_cost));
  for (std::size_t i = 0; i < optimum.size(); ++i)
    EXPECT_LT(ht::angle_distance(p.problem->values()[i], optimum[i]), p.value_tolerance) << "variable " << i;
}

TEST_P(SolverConformance, StopsAtTheIterationLimit) {
  ht::ReferenceProblem p = ht::make_band_chain(30);
  SolveOptions o;
  o.max_iterations = 2;
  o.function_tolerance = 0.0;
  const SolveResult r = solver_->solve(*p.problem, o);
  EXPECT_TRUE(r.status == SolveStatus::kMaxIterations || r.status == SolveStatus::kConverged) << to_string(r.status);
  EXPECT_GT(r.iterations, 0);
  EXPECT_LE(r.iterations, 2);
  EXPECT_LE(r.final_cost, r.initial_cost);
}

TEST_P(SolverConformance, ActiveInequalityConstraintWhenCapable) {
  if (!solver_->capabilities().constraints) GTEST_SKIP() << GetParam() << " does not handle constraints";
  ht::ReferenceProblem p = ht::make_constrained_circle();
  const SolveResult r = solve_and_check(p);
  EXPECT_LE(r.max_constraint_violation, 1e-6);
  const auto x = p.problem->values();
  EXPECT_LE(x[0] * x[0] + x[1] * x[1], 1.0 + 1e-6);
}

TEST_P(SolverConformance, ActiveBoundWhenCapable) {
  if (!solver_->capabilities().bounds) GTEST_SKIP() << GetParam() << " does not handle bounds";
  ht::ReferenceProblem p = ht::make_bounded_point();
  solve_and_check(p);
}

TEST_P(SolverConformance, NanResidualsAreANumericalFailure) {
  std::unique_ptr<ht::BlockProblem> problem = ht::make_nan_start();
  const SolveResult r = solver_->solve(*problem, generous());
  EXPECT_EQ(r.status, SolveStatus::kNumericalFailure) << to_string(r.status);
  EXPECT_EQ(problem->values()[0], -1.0) << "a failed solve should leave the values as they were";
}

TEST_P(SolverConformance, DeadlineInThePastReturnsAtOnce) {
  ht::ReferenceProblem p = ht::make_band_chain(30);
  const std::vector<double> start(p.problem->values().begin(), p.problem->values().end());
  SolveOptions o = generous();
  o.deadline = std::chrono::steady_clock::now() - std::chrono::milliseconds(1);
  const SolveResult r = solver_->solve(*p.problem, o);
  EXPECT_EQ(r.status, SolveStatus::kDeadline) << to_string(r.status);
  EXPECT_EQ(r.iterations, 0);
  for (std::size_t i = 0; i < start.size(); ++i)
    EXPECT_EQ(p.problem->values()[i], start[i]) << "no time for a step, so no step: variable " << i;
}

TEST_P(SolverConformance, TightDeadlineStopsASlowSolve) {
  // Every evaluation takes 5 ms; the budget is 20 ms; without the deadline the solve would run
  // 1000 iterations (function tolerance 0).
  ht::ReferenceProblem p = ht::make_band_chain(30);
  ht::SlowProblem slow(*p.problem, std::chrono::milliseconds(5));
  const double start_cost = p.problem->cost();
  SolveOptions o;
  o.max_iterations = 1000;
  o.function_tolerance = 0.0;
  o.deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(20);
  const SolveResult r = solver_->solve(slow, o);
  EXPECT_TRUE(r.status == SolveStatus::kDeadline || r.status == SolveStatus::kConverged) << to_string(r.status);
  EXPECT_LT(slow.evaluations, 40) << "the solve went on long after its deadline";
  const double end_cost = p.problem->cost();
  EXPECT_TRUE(std::isfinite(end_cost));
  EXPECT_LE(end_cost, start_cost * (1.0 + 1e-12));
}

INSTANTIATE_TEST_SUITE_P(AllSolverPlugins, SolverConformance, ::testing::ValuesIn(solver_names()),
                         [](const ::testing::TestParamInfo<std::string>& param) { return param.param; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(SolverConformance);

}  // namespace
