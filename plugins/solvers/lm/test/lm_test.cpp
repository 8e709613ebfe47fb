#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "banded_cholesky.hpp"
#include "hanav/sdk/random.hpp"
#include "lm_solver.hpp"
#include "testing/fake_host.hpp"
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
    ++jacobian_evaluations;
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

  int jacobian_evaluations = 0;

 private:
  std::vector<double> x_, saved_;
  std::vector<Residual> f_;
  std::vector<std::vector<int>> deps_;
  std::vector<int> rows_, cols_;
  std::vector<hanav::VariableGroup> groups_;
};

// The same problem with its Jacobian triplets listed twice each, in reverse order, each copy holding
// half of the value (halves are exact in binary, so the sums equal the original entries).
class DuplicatedTriplets final : public hanav::ProblemView {
 public:
  explicit DuplicatedTriplets(SmallProblem& inner) : inner_(inner) {
    rows_.resize(static_cast<std::size_t>(inner.jacobian_nonzeros()));
    cols_.resize(rows_.size());
    inner.jacobian_structure(rows_, cols_);
    values_.resize(rows_.size());
  }
  int num_variables() const override { return inner_.num_variables(); }
  int num_residuals() const override { return inner_.num_residuals(); }
  std::uint64_t structure_version() const override { return 1; }
  std::span<const double> values() const override { return inner_.values(); }
  void set_values(std::span<const double> v) override { inner_.set_values(v); }
  void apply_update(std::span<const double> d) override { inner_.apply_update(d); }
  void save() override { inner_.save(); }
  void restore() override { inner_.restore(); }
  bool residuals(std::span<double> out) override { return inner_.residuals(out); }
  int jacobian_nonzeros() const override { return static_cast<int>(2 * rows_.size()); }
  void jacobian_structure(std::span<int> rows, std::span<int> cols) const override {
    const std::size_t n = rows_.size();
    for (std::size_t e = 0; e < 2 * n; ++e) {
      rows[e] = rows_[n - 1 - e % n];
      cols[e] = cols_[n - 1 - e % n];
    }
  }
  bool jacobian_values(std::span<double> out) override {
    if (!inner_.jacobian_values(values_)) return false;
    const std::size_t n = rows_.size();
    for (std::size_t e = 0; e < 2 * n; ++e) out[e] = 0.5 * values_[n - 1 - e % n];
    return true;
  }
  std::span<const hanav::VariableGroup> groups() const override { return inner_.groups(); }
  int num_blocks() const override { return 0; }
  hanav::ResidualBlock block(int) const override { return {}; }
  bool evaluate_block(int, std::span<const double* const>, double*, double*) override { return false; }

 private:
  SmallProblem& inner_;
  std::vector<int> rows_, cols_;
  std::vector<double> values_;
};

SmallProblem rosenbrock() {
  return SmallProblem(
      {-1.2, 1.0},
      {[](const double* x) { return 10.0 * (x[1] - x[0] * x[0]); }, [](const double* x) { return 1.0 - x[0]; }},
      {{0, 1}, {0}});
}

// A random SPD band matrix A = B B^T + n I (B lower band with bandwidth/2 subdiagonals), dense too.
struct BandSystem {
  BandedMatrix band;
  std::vector<std::vector<double>> dense;
};
BandSystem random_band_system(int n, int kd, std::uint64_t seed) {
  hanav::sdk::Random rng(seed);
  std::vector<std::vector<double>> b(n, std::vector<double>(n, 0.0));
  BandSystem s;
  s.dense.assign(n, std::vector<double>(n, 0.0));
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - kd / 2); j <= i; ++j) b[i][j] = rng.uniform(-1.0, 1.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) s.dense[i][j] += b[i][k] * b[j][k];
      if (i == j) s.dense[i][j] += n;
    }
  s.band.resize(n, kd);
  for (int j = 0; j < n; ++j)
    for (int i = j; i <= std::min(n - 1, j + kd); ++i) s.band.at(i, j) = s.dense[i][j];
  return s;
}

}  // namespace

// The bandwidths of band problems (3, 7, 11, 15) run unrolled code; others the general loop.
TEST(BandedCholesky, EveryBandwidthSolvesLikeADenseSolve) {
  hanav::sdk::Random rng(5);
  for (const int kd : {1, 3, 5, 7, 11, 15, 16}) {
    for (const int n : {kd / 2 + 1, kd + 1, 2 * kd + 3, 60}) {
      BandSystem s = random_band_system(n, kd, 100 + static_cast<std::uint64_t>(kd * 61 + n));
      std::vector<double> x_true(static_cast<std::size_t>(n)), rhs(static_cast<std::size_t>(n), 0.0);
      for (double& v : x_true) v = rng.uniform(-1.0, 1.0);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) rhs[i] += s.dense[i][j] * x_true[j];
      ASSERT_TRUE(s.band.factorize()) << "kd " << kd << " n " << n;
      s.band.solve(rhs);
      for (int i = 0; i < n; ++i) EXPECT_NEAR(rhs[i], x_true[i], 1e-10) << "kd " << kd << " n " << n << " i " << i;
    }
  }
}

// factorize(source, shift) is the in-place factorisation of source + shift I, bit for bit, and
// leaves the source alone (the LM solver factorises J^T J + mu I this way for every mu it tries).
TEST(BandedCholesky, FactorizingAShiftedSourceEqualsShiftingFirst) {
  for (const int kd : {5, 11}) {
    const BandSystem s = random_band_system(40, kd, 7);
    BandedMatrix shifted = s.band;
    for (int i = 0; i < 40; ++i) shifted.at(i, i) += 0.75;
    ASSERT_TRUE(shifted.factorize());
    BandedMatrix factor;
    factor.resize(40, kd);
    ASSERT_TRUE(factor.factorize(s.band, 0.75));
    for (int i = 0; i < 40; ++i)
      for (int j = std::max(0, i - kd); j <= i; ++j) {
        EXPECT_EQ(factor.at(i, j), shifted.at(i, j)) << "kd " << kd << " (" << i << ", " << j << ")";
        EXPECT_EQ(s.band.at(i, j), s.dense[i][j]);
      }
    BandedMatrix wrong_size;
    wrong_size.resize(39, kd);
    EXPECT_FALSE(wrong_size.factorize(s.band, 0.75));
  }
}

// An envelope (rows that reach back less far than the bandwidth, as the robot-only slices of a
// joint problem) gives the factor of the full band, bit for bit, skipping the zeros.
TEST(BandedCholesky, TheEnvelopeSkipsZerosAndKeepsTheFactor) {
  const int n = 60, kd = 27;
  BandSystem s = random_band_system(n, kd, 11);
  // Rows 30.. reach back only 11 columns: clear what lies left of that.
  std::vector<int> first(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    first[static_cast<std::size_t>(i)] = i < 30 ? std::max(0, i - kd) : i - 11;
    for (int j = std::max(0, i - kd); j < first[static_cast<std::size_t>(i)]; ++j) s.band.at(i, j) = 0.0;
  }
  BandedMatrix full = s.band;
  ASSERT_TRUE(full.factorize());
  BandedMatrix source = s.band;
  BandedMatrix factor;
  factor.resize(n, kd);
  factor.set_envelope(first);
  ASSERT_TRUE(factor.factorize(source, 0.0));
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - kd); j <= i; ++j) EXPECT_EQ(factor.at(i, j), full.at(i, j)) << "(" << i << ", " << j << ")";
}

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

// After the last iteration's accepted step nothing needs the Jacobian: it is not evaluated.
TEST(LmSolver, EvaluatesTheJacobianOncePerIterationAtMost) {
  for (const int iterations : {1, 2, 3, 5}) {
    SmallProblem p = rosenbrock();
    LmSolver solver;
    hanav::testing::FakeHost host;
    ASSERT_TRUE(solver.configure(hanav::testing::params_from_schema(LmSolver::schema()), host));
    hanav::SolveOptions options;
    options.max_iterations = iterations;
    const hanav::SolveResult r = solver.solve(p, options);
    ASSERT_EQ(r.iterations, iterations);
    EXPECT_LT(r.final_cost, r.initial_cost);
    EXPECT_LE(p.jacobian_evaluations, iterations) << iterations << " iterations";
  }
}

// Triplets out of order and listed twice are summed: the solve is the same, bit for bit.
TEST(LmSolver, SumsRepeatedTripletsAndSortsUnorderedOnes) {
  hanav::testing::FakeHost host;
  hanav::SolveOptions options;
  options.max_iterations = 50;
  SmallProblem plain = rosenbrock();
  LmSolver a;
  ASSERT_TRUE(a.configure(hanav::testing::params_from_schema(LmSolver::schema()), host));
  const hanav::SolveResult ra = a.solve(plain, options);
  SmallProblem inner = rosenbrock();
  DuplicatedTriplets duplicated(inner);
  LmSolver b;
  ASSERT_TRUE(b.configure(hanav::testing::params_from_schema(LmSolver::schema()), host));
  const hanav::SolveResult rb = b.solve(duplicated, options);
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_EQ(ra.final_cost, rb.final_cost);
  EXPECT_EQ(plain.values()[0], duplicated.values()[0]);
  EXPECT_EQ(plain.values()[1], duplicated.values()[1]);
  EXPECT_NEAR(duplicated.values()[0], 1.0, 1e-6);
}
