#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "banded_cholesky.hpp"
#include "testing/fake_host.hpp"
#include "lm_solver.hpp"
#include "testing/params_from_schema.hpp"

using hanav::plugins::lm::BandedMatrix;
using hanav::plugins::lm::LmSolver;

namespace {

// Least-squares problems written directly against ProblemView: each residual is a small lambda.
class SmallProblem final : public hanav::ProblemView {
 public:
  using Residual = double (*)(const double* x);
  SmallProblem(std::vector<double> x0, std::vector<Residual> residuals, std::vector<std::vector<int>> deps)
      : x_(std::move(x0)), f_(std::move(residuals)), deps_(std::move(deps)) {
    for (std::size_t r = 0; r < deps_.size(); ++r)
      for (int c : deps_[r]) {
        rows_.push_back(static_cast<int>(r));
        cols_.push_back(c);
      }
    groups_.push_back({0, static_cast<int>(x_.size()), -1});
  }
  int num_variables() const override { return static_cast<int>(x_.size()); }
  int num_residuals() const override { return static_cast<int>(f_.size()); }
  std::uint64_t structure_version() const override { return 1; }
  std::span<const double> values() const override { return x_; }
  void set_values(std::span<const double> v) override { x_.assign(v.begin(), v.end()); }
  void apply_update(std::span<const double> d) override {
    for (std::size_t i = 0; i < x_.size(); ++i) x_[i] += d[i];
  }
  void save() override { saved_ = x_; }
  void restore() override { x_ = saved_; }
  bool residuals(std::span<double> out) override {
    for (std::size_t r = 0; r < f_.size(); ++r) out[r] = f_[r](x_.data());
    for (double v : out) if (!std::isfinite(v)) return false;
    return true;
  }
  int jacobian_nonzeros() const override { return static_cast<int>(rows_.size()); }
  void jacobian_structure(std::span<int> rows, std::span<int> cols) const override {
    std::copy(rows_.begin(), rows_.end(), rows.begin());
    std::copy(cols_.begin(), cols_.end(), cols.begin());
  }
  bool jacobian_values(std::span<double> values) override {
    for (std::size_t e = 0; e < rows_.size(); ++e) {
      std::vector<double> x = x_;
      const double h = 1e-7;
      x[static_cast<std::size_t>(cols_[e])] += h;
      const double fp = f_[static_cast<std::size_t>(rows_[e])](x.data());
      x[static_cast<std::size_t>(cols_[e])] -= 2 * h;
      const double fm = f_[static_cast<std::size_t>(rows_[e])](x.data());
      values[e] = (fp - fm) / (2 * h);
    }
    return true;
  }
  std::span<const hanav::VariableGroup> groups() const override { return groups_; }
  int num_blocks() const override { return 0; }
  hanav::ResidualBlock block(int) const override { return {}; }
  bool evaluate_block(int, std::span<const double* const>, double*, double*) override { return false; }

 private:
  std::vector<double> x_, saved_;
  std::vector<Residual> f_;
  std::vector<std::vector<int>> deps_;
  std::vector<int> rows_, cols_;
  std::vector<hanav::VariableGroup> groups_;
};


}  // namespace

TEST(BandedCholesky, SolvesARandomSpdBandSystemLikeADenseSolve) {
  const int n = 30, kd = 5;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // A = B B^T + n I with B lower band: SPD with bandwidth kd.
  std::vector<std::vector<double>> b(n, std::vector<double>(n, 0.0)), a(n, std::vector<double>(n, 0.0));
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - kd / 2); j <= i; ++j) b[i][j] = u(rng);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) a[i][j] += b[i][k] * b[j][k];
      if (i == j) a[i][j] += n;
    }
  BandedMatrix m;
  m.resize(n, kd);
  for (int j = 0; j < n; ++j)
    for (int i = j; i <= std::min(n - 1, j + kd); ++i) m.at(i, j) = a[i][j];
  std::vector<double> x_true(n), rhs(n, 0.0);
  for (double& v : x_true) v = u(rng);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) rhs[i] += a[i][j] * x_true[j];
  ASSERT_TRUE(m.factorize());
  m.solve(rhs);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(rhs[i], x_true[i], 1e-10);
}

TEST(BandedCholesky, RefusesAnIndefiniteMatrix) {
  BandedMatrix m;
  m.resize(2, 1);
  m.at(0, 0) = 1.0;
  m.at(1, 0) = 2.0;
  m.at(1, 1) = 1.0;  // [[1,2],[2,1]] has a negative eigenvalue
  EXPECT_FALSE(m.factorize());
}

TEST(LmSolver, SolvesRosenbrockFromTheClassicStart) {
  SmallProblem p({-1.2, 1.0},
                 {[](const double* x) { return 10.0 * (x[1] - x[0] * x[0]); }, [](const double* x) { return 1.0 - x[0]; }},
                 {{0, 1}, {0}});
  LmSolver solver;
  hanav::testing::FakeHost host;
  ASSERT_TRUE(solver.configure(hanav::testing::params_from_schema(LmSolver::schema()), host));
  hanav::SolveOptions options;
  options.max_iterations = 200;
  const hanav::SolveResult r = solver.solve(p, options);
  EXPECT_EQ(r.status, hanav::SolveStatus::kConverged);
  EXPECT_NEAR(p.values()[0], 1.0, 1e-6);
  EXPECT_NEAR(p.values()[1], 1.0, 1e-6);
  EXPECT_LT(r.final_cost, 1e-12);
  EXPECT_DOUBLE_EQ(r.initial_cost, 4.4 * 4.4 + 2.2 * 2.2);
  EXPECT_GT(r.iterations, 1);
  EXPECT_EQ(solver.last_bandwidth(), 1);
}

TEST(LmSolver, ReportsNanResidualsAsNumericalFailure) {
  SmallProblem p({1.0}, {[](const double* x) { return std::sqrt(-x[0]); }}, {{0}});
  LmSolver solver;
  hanav::testing::FakeHost host;
  ASSERT_TRUE(solver.configure(hanav::testing::params_from_schema(LmSolver::schema()), host));
  EXPECT_EQ(solver.solve(p, {}).status, hanav::SolveStatus::kNumericalFailure);
}

TEST(LmSolver, StopsAtTheDeadline) {
  SmallProblem p({-1.2, 1.0},
                 {[](const double* x) { return 10.0 * (x[1] - x[0] * x[0]); }, [](const double* x) { return 1.0 - x[0]; }},
                 {{0, 1}, {0}});
  LmSolver solver;
  hanav::testing::FakeHost host;
  ASSERT_TRUE(solver.configure(hanav::testing::params_from_schema(LmSolver::schema()), host));
  hanav::SolveOptions options;
  options.max_iterations = 1000;
  options.deadline = std::chrono::steady_clock::now();
  EXPECT_EQ(solver.solve(p, options).status, hanav::SolveStatus::kDeadline);
}
