// Unit tests of the `ipopt` solver: the Gauss-Newton Hessian against a dense J^T J (repeated
// triplets included); defaults solve the linear fit silently, even with an ./ipopt.opt asking for
// output; the L-BFGS Hessian option; an active constraint and bounds; a structure change. The
// conformance suite runs this plugin through the loader on all shared problems.
#include "ipopt_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "constraint_curvature.hpp"
#include "gauss_newton_hessian.hpp"
#include "solver_problems.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

using hanav::SolveOptions;
using hanav::SolveResult;
using hanav::SolveStatus;
using hanav::plugins::ipopt_solver::ConstraintCurvature;
using hanav::plugins::ipopt_solver::GaussNewtonHessian;
using hanav::plugins::ipopt_solver::IpoptSolver;
namespace ht = hanav::testing;

SolveOptions generous() {
  SolveOptions o;
  o.max_iterations = 200;
  return o;
}

struct Fixture {
  explicit Fixture(std::initializer_list<ht::ParamOverride> overrides = {}) {
    const hanav::Status s = solver.configure(ht::params_from_schema(IpoptSolver::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
  }
  ht::FakeHost host;
  IpoptSolver solver;
};

TEST(GaussNewtonHessian, MatchesDenseJtJIncludingRepeatedTriplets) {
  // 3 rows, 4 variables; (row 1, col 2) appears twice and sums; row 2 has a lone entry.
  const std::vector<int> rows = {0, 0, 0, 1, 1, 1, 2, 0};
  const std::vector<int> cols = {0, 1, 3, 2, 2, 0, 3, 2};
  const std::vector<double> values = {1.5, -2.0, 0.5, 3.0, -1.0, 4.0, 2.5, 0.75};
  GaussNewtonHessian h;
  h.build(4, rows, cols);
  std::vector<double> out(static_cast<std::size_t>(h.nonzeros()));
  h.values(values, 2.0, out);

  double dense_j[3][4] = {};
  for (std::size_t k = 0; k < rows.size(); ++k) dense_j[rows[k]][cols[k]] += values[k];
  double expected[4][4] = {};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int r = 0; r < 3; ++r) expected[i][j] += 2.0 * dense_j[r][i] * dense_j[r][j];

  double found[4][4] = {};
  for (int e = 0; e < h.nonzeros(); ++e) {
    const int i = h.rows()[static_cast<std::size_t>(e)];
    const int j = h.cols()[static_cast<std::size_t>(e)];
    ASSERT_GE(i, j) << "lower triangle only";
    EXPECT_EQ(found[i][j], 0.0) << "entry (" << i << ", " << j << ") listed twice";
    found[i][j] = out[static_cast<std::size_t>(e)];
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j <= i; ++j) EXPECT_NEAR(found[i][j], expected[i][j], 1e-12) << i << ", " << j;
}

TEST(IpoptSolver, DefaultsSolveTheLinearFitSilentlyDespiteAnOptionFile) {
  // Ipopt's Initialize() would read ./ipopt.opt; the solver must not.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hanav_ipopt_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ipopt.opt") << "print_level 12\nmax_iter 0\n";
  const std::filesystem::path previous = std::filesystem::current_path();
  std::filesystem::current_path(dir);

  ::testing::internal::CaptureStdout();
  Fixture f;
  ht::ReferenceProblem p = ht::make_linear_fit();
  const SolveResult r = f.solver.solve(*p.problem, generous());
  const std::string printed = ::testing::internal::GetCapturedStdout();
  std::filesystem::current_path(previous);
  std::filesystem::remove_all(dir);

  EXPECT_EQ(printed, "");
  EXPECT_EQ(r.status, SolveStatus::kConverged) << f.solver.last_return_status();
  EXPECT_GT(r.iterations, 0) << "max_iter 0 from ./ipopt.opt was applied";
  EXPECT_NEAR(r.final_cost, p.optimal_cost, 1e-8);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(p.problem->values()[i], p.solution[i], 1e-6);
}

TEST(IpoptSolver, LimitedMemoryHessianSolvesTheBand) {
  Fixture f({{"hessian", std::string("limited_memory")}});
  ht::ReferenceProblem p = ht::make_band_chain(10);
  const SolveResult r = f.solver.solve(*p.problem, generous());
  EXPECT_EQ(r.status, SolveStatus::kConverged) << f.solver.last_return_status();
  EXPECT_NEAR(r.final_cost, p.optimal_cost, 1e-6);
}

TEST(IpoptSolver, WithoutConstraintCurvatureTheDiscIsHarder) {
  // Documents why constraint_curvature exists: Gauss-Newton alone cycles on this active
  // nonlinear constraint (see constraint_curvature.hpp); with it, Ipopt converges.
  Fixture with;
  Fixture without({{"constraint_curvature", false}});
  ht::ReferenceProblem a = ht::make_constrained_circle();
  ht::ReferenceProblem b = ht::make_constrained_circle();
  const SolveResult r_with = with.solver.solve(*a.problem, generous());
  const SolveResult r_without = without.solver.solve(*b.problem, generous());
  EXPECT_EQ(r_with.status, SolveStatus::kConverged);
  EXPECT_LT(r_with.iterations, r_without.iterations);
}

TEST(ConstraintCurvature, RecoversTheLagrangianCurvatureOfTheDisc) {
  // g = x^2 + y^2 has nabla^2 g = 2 I: with lambda = 3 the curvature is 6 I, off-diagonal 0.
  ht::ReferenceProblem p = ht::make_constrained_circle();
  std::vector<int> rows(2), cols(2);
  p.problem->constraint_jacobian_structure(rows, cols);
  ConstraintCurvature c;
  c.build(2, 1, rows, cols);
  GaussNewtonHessian h;
  h.build(2, {}, {}, c.pattern());
  c.bind(h);
  ASSERT_EQ(h.nonzeros(), 3);
  EXPECT_EQ(c.colours(), 2);  // x and y share the constraint: they cannot be perturbed together
  const std::vector<double> x = {0.3, -0.8};
  p.problem->set_values(x);
  std::vector<double> out(3, 0.0);
  const std::vector<double> lambda = {3.0};
  ASSERT_TRUE(c.add(*p.problem, x, lambda, out));
  EXPECT_NEAR(out[static_cast<std::size_t>(h.entry_of(0, 0))], 6.0, 1e-6);
  EXPECT_NEAR(out[static_cast<std::size_t>(h.entry_of(1, 0))], 0.0, 1e-6);
  EXPECT_NEAR(out[static_cast<std::size_t>(h.entry_of(1, 1))], 6.0, 1e-6);
  EXPECT_EQ(p.problem->values()[0], 0.3) << "the view is back at x";
  EXPECT_EQ(p.problem->values()[1], -0.8);
}

TEST(IpoptSolver, HonoursAnActiveConstraint) {
  Fixture f;
  ht::ReferenceProblem p = ht::make_constrained_circle();
  const SolveResult r = f.solver.solve(*p.problem, generous());
  EXPECT_EQ(r.status, SolveStatus::kConverged) << f.solver.last_return_status();
  EXPECT_NEAR(r.final_cost, p.optimal_cost, 1e-6);
  EXPECT_LE(r.max_constraint_violation, 1e-7);
  EXPECT_GT(static_cast<ht::ConstrainedCircleProblem&>(*p.problem).constraint_evaluations, 0);
}

TEST(IpoptSolver, HonoursBounds) {
  Fixture f({{"mu_strategy", std::string("monotone")}});
  ht::ReferenceProblem p = ht::make_bounded_point();
  const SolveResult r = f.solver.solve(*p.problem, generous());
  EXPECT_EQ(r.status, SolveStatus::kConverged) << f.solver.last_return_status();
  EXPECT_NEAR(p.problem->values()[0], 1.0, 1e-6);
  EXPECT_NEAR(p.problem->values()[1], 0.0, 1e-6);
  EXPECT_GE(p.problem->values()[1], -1e-7);
}

// The bounded point with an upper bound on x that the test moves between solves (same structure:
// the solver re-optimises with Ipopt's existing algorithm objects and must see the new bound).
class MovingBoundProblem final : public ht::BlockProblem {
 public:
  MovingBoundProblem() {
    add_group(1);
    add_block(1, {0});
    finish({0.0});
  }
  [[nodiscard]] bool has_bounds() const override { return true; }
  void bounds(std::span<double> lower, std::span<double> upper) const override {
    lower[0] = -10.0;
    upper[0] = upper_bound;
  }
  double upper_bound = 1.0;

 protected:
  bool evaluate(int, const double* const* x, double* r, double* j) const override {
    r[0] = x[0][0] - 3.0;
    if (j != nullptr) j[0] = 1.0;
    return true;
  }
};

TEST(IpoptSolver, ReoptimisingSeesNewBoundsAndStartingValues) {
  Fixture f;
  MovingBoundProblem problem;
  ASSERT_EQ(f.solver.solve(problem, generous()).status, SolveStatus::kConverged);
  EXPECT_NEAR(problem.values()[0], 1.0, 1e-6);
  problem.upper_bound = 0.5;
  const std::vector<double> start = {-2.0};
  problem.set_values(start);
  const SolveResult r = f.solver.solve(problem, generous());
  EXPECT_EQ(r.status, SolveStatus::kConverged);
  EXPECT_NEAR(r.initial_cost, 25.0, 1e-12);
  EXPECT_NEAR(problem.values()[0], 0.5, 1e-6);
}

TEST(IpoptSolver, FollowsAStructureChange) {
  Fixture f;
  ht::ReferenceProblem p = ht::make_band_chain(10);
  EXPECT_EQ(f.solver.solve(*p.problem, generous()).status, SolveStatus::kConverged);
  static_cast<ht::BandChainProblem&>(*p.problem).resize(14);
  ht::fill_band_solution(p, 14);
  const SolveResult r = f.solver.solve(*p.problem, generous());
  EXPECT_EQ(r.status, SolveStatus::kConverged) << f.solver.last_return_status();
  EXPECT_NEAR(r.final_cost, p.optimal_cost, 1e-6);
}

TEST(IpoptSolver, NanAtTheStartIsANumericalFailureWithoutCallingIpopt) {
  Fixture f;
  std::unique_ptr<ht::BlockProblem> problem = ht::make_nan_start();
  const SolveResult r = f.solver.solve(*problem, generous());
  EXPECT_EQ(r.status, SolveStatus::kNumericalFailure);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(problem->values()[0], -1.0);
}

TEST(IpoptSolver, UnconfiguredSolverRefusesToSolve) {
  IpoptSolver solver;
  ht::ReferenceProblem p = ht::make_linear_fit();
  EXPECT_EQ(solver.solve(*p.problem, generous()).status, SolveStatus::kInvalidProblem);
}

}  // namespace
