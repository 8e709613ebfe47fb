// Unit tests of the `ceres` solver: defaults solve the linear fit; the ceres::Problem is cached per
// structure version; repeated and empty groups and variable-free blocks (which Ceres itself would
// abort on) are handled; a view that breaks the contract is invalid_problem, not an abort; every
// offered linear solver works. The shared problems are in tests/conformance/solver_problems.hpp;
// the conformance suite runs this plugin through the loader on all of them.
#include "ceres_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "solver_problems.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

using hanav::SolveOptions;
using hanav::SolveResult;
using hanav::SolveStatus;
using hanav::plugins::ceres_solver::CeresSolver;
namespace ht = hanav::testing;

SolveOptions generous() {
  SolveOptions o;
  o.max_iterations = 100;
  o.function_tolerance = 1e-12;
  return o;
}

struct Fixture {
  explicit Fixture(std::initializer_list<ht::ParamOverride> overrides = {}) {
    const hanav::Status s = solver.configure(ht::params_from_schema(CeresSolver::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
  }
  ht::FakeHost host;
  CeresSolver solver;
};

TEST(CeresSolver, DefaultsSolveTheLinearFit) {
  Fixture f;
  ht::ReferenceProblem p = ht::make_linear_fit();
  const SolveResult r = f.solver.solve(*p.problem, generous());
  EXPECT_EQ(r.status, SolveStatus::kConverged);
  EXPECT_GT(r.iterations, 0);
  EXPECT_NEAR(r.final_cost, p.optimal_cost, 1e-10);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(p.problem->values()[i], p.solution[i], 1e-6);
  EXPECT_TRUE(f.host.logs.empty());
}

TEST(CeresSolver, ReportsSumOfSquaresNotCeresHalfCost) {
  Fixture f;
  ht::ReferenceProblem p = ht::make_exponential_fit();
  const double start = p.problem->cost();
  const SolveResult r = f.solver.solve(*p.problem, generous());
  EXPECT_NEAR(r.initial_cost, start, 1e-12 * start);
}

TEST(CeresSolver, BuildsTheProblemOncePerStructureVersion) {
  Fixture f;
  ht::ReferenceProblem p = ht::make_band_chain(10);
  f.solver.solve(*p.problem, generous());
  f.solver.solve(*p.problem, generous());
  EXPECT_EQ(f.solver.builds(), 1);
  static_cast<ht::BandChainProblem&>(*p.problem).resize(12);
  const SolveResult r = f.solver.solve(*p.problem, generous());
  EXPECT_EQ(f.solver.builds(), 2);
  ht::fill_band_solution(p, 12);
  EXPECT_NEAR(r.final_cost, p.optimal_cost, 1e-8);
  ht::ReferenceProblem other = ht::make_band_chain(12);  // same version number, another object
  f.solver.solve(*other.problem, generous());
  EXPECT_EQ(f.solver.builds(), 3);
}

// Blocks Ceres would refuse as they are: group 0 listed twice in one block, an empty group, and a
// block that reads no variable at all. r0 = x + x - 4 (so x = 2), r1 = y - 1, r2 = 3 (constant).
class AwkwardBlocksProblem final : public ht::BlockProblem {
 public:
  AwkwardBlocksProblem() {
    add_group(1);  // x
    add_group(0);  // empty
    add_group(1);  // y
    add_block(1, {0, 1, 0});
    add_block(1, {2, 1});
    add_block(1, {1});
    finish({0.0, 0.0});
  }

 protected:
  bool evaluate(int index, const double* const* x, double* r, double* j) const override {
    switch (index) {
      case 0:
        r[0] = x[0][0] + x[2][0] - 4.0;
        if (j != nullptr) j[0] = j[1] = 1.0;
        return true;
      case 1:
        r[0] = x[0][0] - 1.0;
        if (j != nullptr) j[0] = 1.0;
        return true;
      default:
        r[0] = 3.0;
        return true;
    }
  }
};

TEST(CeresSolver, MergesRepeatedGroupsAndKeepsConstantBlocks) {
  Fixture f;
  AwkwardBlocksProblem problem;
  const SolveResult r = f.solver.solve(problem, generous());
  EXPECT_EQ(r.status, SolveStatus::kConverged) << f.solver.last_invalid_reason();
  EXPECT_NEAR(problem.values()[0], 2.0, 1e-6);
  EXPECT_NEAR(problem.values()[1], 1.0, 1e-6);
  EXPECT_NEAR(r.initial_cost, 16.0 + 1.0 + 9.0, 1e-12);
  EXPECT_NEAR(r.final_cost, 9.0, 1e-12);
}

// The linear fit with a group that overlaps another: the contract says groups partition the variables.
class OverlappingGroupsProblem final : public ht::BlockProblem {
 public:
  OverlappingGroupsProblem() {
    add_group(2);
    add_block(1, {0});
    finish({0.0, 0.0});
    bad_ = {{0, 2, -1}, {1, 1, -1}};
  }
  [[nodiscard]] std::span<const hanav::VariableGroup> groups() const override { return bad_; }

 protected:
  bool evaluate(int, const double* const* x, double* r, double* j) const override {
    r[0] = x[0][0];
    if (j != nullptr) j[0] = 1.0;
    return true;
  }

 private:
  std::vector<hanav::VariableGroup> bad_;
};

TEST(CeresSolver, ContractViolationIsInvalidProblemNotAnAbort) {
  Fixture f;
  OverlappingGroupsProblem problem;
  const SolveResult r = f.solver.solve(problem, generous());
  EXPECT_EQ(r.status, SolveStatus::kInvalidProblem);
  EXPECT_NE(f.solver.last_invalid_reason().find("two groups"), std::string::npos) << f.solver.last_invalid_reason();
}

TEST(CeresSolver, EveryOfferedLinearSolverSolvesTheBand) {
  for (const char* linear :
       {"sparse_normal_cholesky", "dense_normal_cholesky", "dense_qr", "dense_schur", "sparse_schur"}) {
    SCOPED_TRACE(linear);
    Fixture f({{"linear_solver", std::string(linear)}});
    ht::ReferenceProblem p = ht::make_band_chain(30);
    const SolveResult r = f.solver.solve(*p.problem, generous());
    EXPECT_EQ(r.status, SolveStatus::kConverged);
    EXPECT_NEAR(r.final_cost, p.optimal_cost, 1e-8);
  }
}

TEST(CeresSolver, DoglegSolvesTheCurveFit) {
  Fixture f({{"trust_region_strategy", std::string("dogleg")}});
  ht::ReferenceProblem p = ht::make_exponential_fit();
  const SolveResult r = f.solver.solve(*p.problem, generous());
  EXPECT_EQ(r.status, SolveStatus::kConverged);
  EXPECT_NEAR(p.problem->values()[1], -0.7, 1e-6);
}

TEST(CeresSolver, UnconfiguredSolverRefusesToSolve) {
  CeresSolver solver;
  ht::ReferenceProblem p = ht::make_linear_fit();
  EXPECT_EQ(solver.solve(*p.problem, generous()).status, SolveStatus::kInvalidProblem);
}

}  // namespace
