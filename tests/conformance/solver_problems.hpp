// Small least-squares problems with known solutions, written against hanav::ProblemView, for the
// solver conformance suite (solver_conformance_test.cpp) and each solver plugin's own tests.
//
//   hanav::testing::ReferenceProblem p = hanav::testing::make_linear_fit();
//   const hanav::SolveResult r = solver.solve(*p.problem, options);
//   EXPECT_NEAR(r.final_cost, p.optimal_cost, 1e-9);
//
// The problems are `BlockProblem`s (block_problem.hpp). Only <hanav/...> headers are included, so
// plugin tests may use them.
//
// The problems (each factory documents its optimum):
//   make_linear_fit        (a) quadratic polynomial fit, groups of size 2 and 1, closed-form optimum
//   make_exponential_fit   (b) y = A exp(k t) from a poor start (wrong sign of k), zero residual
//   make_angles_near_pi    (c) two headings whose optima sit just inside +-pi, started across the cut
//   make_band_chain        (d) chain of (x, y, theta) knots with fixed ends, heading pi everywhere
//   make_constrained_circle(e) nearest point of the unit disc to (2, 2): one active constraint
//   make_bounded_point     (f) a bound active at the optimum
//   make_nan_start         residuals are NaN at the start
// and `SlowProblem` (block_problem.hpp) makes any of them slow, for deadline tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "block_problem.hpp"
#include "hanav/solver.hpp"
#include "hanav/types.hpp"

namespace hanav::testing {

// A problem, its known optimum, and what it needs from a solver.
struct ReferenceProblem {
  std::string name;
  std::unique_ptr<BlockProblem> problem;
  std::vector<double> solution;  // the optimal values
  std::vector<bool> is_angle;    // per variable: compare modulo 2 pi, require (-pi, pi]
  double optimal_cost = 0.0;
  double value_tolerance = 1e-6;
  bool needs_constraints = false;
  bool needs_bounds = false;
};

inline double angle_distance(double a, double b) { return std::abs(normalize_angle(a - b)); }

// ---------------------------------------------------------------------------------------------
// (a) Linear least squares: r_i = a + b t_i + c t_i^2 - y_i (i < 10) and a prior r = 0.1 c. Groups
// {a, b} and {c}; the fit blocks read both groups, the prior only {c}. The optimum solves the 3 x 3
// normal equations (computed here by Cramer's rule).
class LinearFitProblem final : public BlockProblem {
 public:
  static constexpr int kPoints = 10;
  static constexpr double kPrior = 0.1;
  LinearFitProblem() {
    add_group(2);
    add_group(1);
    for (int i = 0; i < kPoints; ++i) add_block(1, {0, 1});
    add_block(1, {1});
    finish({0.0, 0.0, 0.0});
  }
  static double t(int i) { return i / 3.0; }
  static double y(int i) { return 1.0 + 2.0 * t(i) - 0.5 * t(i) * t(i) + 0.05 * std::sin(3.0 * i + 1.0); }

 protected:
  bool evaluate(int index, const double* const* x, double* r, double* j) const override {
    if (index == kPoints) {
      r[0] = kPrior * x[0][0];
      if (j != nullptr) j[0] = kPrior;
      return true;
    }
    const double ti = t(index);
    r[0] = x[0][0] + x[0][1] * ti + x[1][0] * ti * ti - y(index);
    if (j != nullptr) {
      j[0] = 1.0;
      j[1] = ti;
      j[2] = ti * ti;
    }
    return true;
  }
};

inline ReferenceProblem make_linear_fit() {
  ReferenceProblem p;
  p.name = "linear_fit";
  auto problem = std::make_unique<LinearFitProblem>();
  // Normal equations A^T A s = A^T y over the rows [1, t, t^2] and the prior row [0, 0, 0.1].
  double n[3][3] = {};
  double rhs[3] = {};
  for (int i = 0; i < LinearFitProblem::kPoints; ++i) {
    const double t = LinearFitProblem::t(i);
    const double row[3] = {1.0, t, t * t};
    for (int a = 0; a < 3; ++a) {
      rhs[a] += row[a] * LinearFitProblem::y(i);
      for (int b = 0; b < 3; ++b) n[a][b] += row[a] * row[b];
    }
  }
  n[2][2] += LinearFitProblem::kPrior * LinearFitProblem::kPrior;
  const auto det = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(n);
  for (int k = 0; k < 3; ++k) {
    double m[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) m[a][b] = b == k ? rhs[a] : n[a][b];
    p.solution.push_back(det(m) / d);
  }
  const std::vector<double> start(problem->values().begin(), problem->values().end());
  problem->set_values(p.solution);
  p.optimal_cost = problem->cost();
  problem->set_values(start);
  p.is_angle.assign(3, false);
  p.value_tolerance = 1e-6;
  p.problem = std::move(problem);
  return p;
}

// ---------------------------------------------------------------------------------------------
// (b) Exponential fit y = A exp(k t) to exact data of A = 2, k = -0.7 at t = 0, 0.25, ..., 4,
// started at A = 0.5, k = 0.8 (growing instead of decaying: the first residuals are ~10x the data).
// Zero-residual optimum (2, -0.7).
class ExponentialFitProblem final : public BlockProblem {
 public:
  static constexpr int kPoints = 17;
  ExponentialFitProblem() {
    add_group(2);
    for (int i = 0; i < kPoints; ++i) add_block(1, {0});
    finish({0.5, 0.8});
  }
  static double t(int i) { return 0.25 * i; }

 protected:
  bool evaluate(int index, const double* const* x, double* r, double* j) const override {
    const double ti = t(index);
    const double e = std::exp(x[0][1] * ti);
    r[0] = x[0][0] * e - 2.0 * std::exp(-0.7 * ti);
    if (j != nullptr) {
      j[0] = e;
      j[1] = x[0][0] * ti * e;
    }
    return true;
  }
};

inline ReferenceProblem make_exponential_fit() {
  ReferenceProblem p;
  p.name = "exponential_fit";
  p.problem = std::make_unique<ExponentialFitProblem>();
  p.solution = {2.0, -0.7};
  p.is_angle.assign(2, false);
  p.optimal_cost = 0.0;
  p.value_tolerance = 1e-4;
  return p;
}

// ---------------------------------------------------------------------------------------------
// (c) Angles near +-pi. Group 0 = {x, y, theta} (angle index 2), group 1 = {phi} (angle index 0).
// Residuals x - 1, y + 2, normalize(theta - (pi - 0.05)), normalize(phi - (-pi + 0.02)), the
// angle-difference form the band terms use. theta starts at -pi + 0.1 and phi at pi - 0.1: each
// optimum is 0.15 / 0.12 away across the +-pi cut, so a solver must step through the cut and
// leave the angles in (-pi, pi].
class AnglesNearPiProblem final : public BlockProblem {
 public:
  static constexpr double kTheta = std::numbers::pi - 0.05;
  static constexpr double kPhi = -std::numbers::pi + 0.02;
  AnglesNearPiProblem() {
    add_group(3, 2);
    add_group(1, 0);
    add_block(2, {0});
    add_block(1, {0});
    add_block(1, {1});
    finish({0.0, 0.0, -std::numbers::pi + 0.1, std::numbers::pi - 0.1});
  }

 protected:
  bool evaluate(int index, const double* const* x, double* r, double* j) const override {
    switch (index) {
      case 0:
        r[0] = x[0][0] - 1.0;
        r[1] = x[0][1] + 2.0;
        if (j != nullptr) {
          const double jacobian[6] = {1, 0, 0, 0, 1, 0};
          std::copy_n(jacobian, 6, j);
        }
        return true;
      case 1:
        r[0] = normalize_angle(x[0][2] - kTheta);
        if (j != nullptr) {
          j[0] = 0.0;
          j[1] = 0.0;
          j[2] = 1.0;
        }
        return true;
      default:
        r[0] = normalize_angle(x[0][0] - kPhi);
        if (j != nullptr) j[0] = 1.0;
        return true;
    }
  }
};

inline ReferenceProblem make_angles_near_pi() {
  ReferenceProblem p;
  p.name = "angles_near_pi";
  p.problem = std::make_unique<AnglesNearPiProblem>();
  p.solution = {1.0, -2.0, AnglesNearPiProblem::kTheta, AnglesNearPiProblem::kPhi};
  p.is_angle = {false, false, true, true};
  p.optimal_cost = 0.0;
  p.value_tolerance = 1e-6;
  return p;
}

// ---------------------------------------------------------------------------------------------
// (d) A band-like chain: knots 1..N with variables (x, y, theta) (one group each, angle index 2)
// between the fixed start S = (0, 0) and goal G = (-6, 0). Residuals, as TEB's terms would write
// them:
//   segment k = 0..N between knots k and k+1:   w_s * (p_{k+1} - p_k)             (2 residuals)
//   heading of knot i = 1..N:                   w_h * normalize(theta_i - atan2(p_{i+1} - p_i))
// Optimum: the knots evenly spaced on S..G, every heading pi (the cut!), cost w_s^2 |G-S|^2 / (N+1).
// The start is the line plus deterministic ripples, headings scattered on both sides of +-pi.
class BandChainProblem final : public BlockProblem {
 public:
  static constexpr double kGoalX = -6.0;
  static constexpr double kSegmentWeight = 1.0;
  static constexpr double kHeadingWeight = 2.0;
  explicit BandChainProblem(int knots) { resize(knots); }

  // Rebuilds the chain with `knots` variable knots (a new structure version), from the rippled start.
  void resize(int knots) {
    knots_ = knots;
    clear_structure();
    for (int i = 0; i < knots; ++i) add_group(3, 2);
    for (int k = 0; k <= knots; ++k) {
      std::vector<int> g;
      if (k >= 1) g.push_back(k - 1);
      if (k < knots) g.push_back(k);
      add_block(2, g);
    }
    for (int i = 1; i <= knots; ++i) {
      std::vector<int> g{i - 1};
      if (i < knots) g.push_back(i);
      add_block(1, g);
    }
    std::vector<double> x;
    for (int i = 1; i <= knots; ++i) {
      const double s = static_cast<double>(i) / (knots + 1);
      x.push_back(s * kGoalX + 0.1 * std::cos(1.3 * i));
      x.push_back(0.3 * std::sin(0.7 * i));
      x.push_back(normalize_angle(std::numbers::pi + 0.4 * std::sin(2.1 * i)));
    }
    finish(std::move(x));
  }
  [[nodiscard]] int knots() const { return knots_; }

 protected:
  bool evaluate(int index, const double* const* x, double* r, double* j) const override {
    const int n = knots_;
    if (index <= n) {  // segment k = index from knot k to knot k+1
      const int k = index;
      const double* a = k >= 1 ? x[0] : nullptr;
      const double* b = k < n ? x[k >= 1 ? 1 : 0] : nullptr;
      const double ax = a != nullptr ? a[0] : 0.0, ay = a != nullptr ? a[1] : 0.0;
      const double bx = b != nullptr ? b[0] : kGoalX, by = b != nullptr ? b[1] : 0.0;
      r[0] = kSegmentWeight * (bx - ax);
      r[1] = kSegmentWeight * (by - ay);
      if (j != nullptr) {
        const int columns = (a != nullptr ? 3 : 0) + (b != nullptr ? 3 : 0);
        std::fill(j, j + 2 * columns, 0.0);
        int c = 0;
        if (a != nullptr) {
          j[0 * columns + 0] = -kSegmentWeight;
          j[1 * columns + 1] = -kSegmentWeight;
          c = 3;
        }
        if (b != nullptr) {
          j[0 * columns + c + 0] = kSegmentWeight;
          j[1 * columns + c + 1] = kSegmentWeight;
        }
      }
      return true;
    }
    const int i = index - n;  // heading of knot i (1-based): group i-1, next knot group i or the goal
    const double* p = x[0];
    const bool next_is_variable = i < n;
    const double nx = next_is_variable ? x[1][0] : kGoalX;
    const double ny = next_is_variable ? x[1][1] : 0.0;
    const double dx = nx - p[0], dy = ny - p[1];
    const double rho2 = dx * dx + dy * dy;
    if (rho2 <= 0.0) return false;
    r[0] = kHeadingWeight * normalize_angle(p[2] - std::atan2(dy, dx));
    if (j != nullptr) {
      // d atan2(dy, dx) = (dx ddy - dy ddx) / rho^2, with ddx = dnext_x - dp_x.
      const double w = kHeadingWeight;
      j[0] = -w * dy / rho2;
      j[1] = w * dx / rho2;
      j[2] = w;
      if (next_is_variable) {
        j[3] = w * dy / rho2;
        j[4] = -w * dx / rho2;
        j[5] = 0.0;
      }
    }
    return true;
  }

 private:
  int knots_ = 0;
};

inline void fill_band_solution(ReferenceProblem& p, int knots) {
  p.solution.clear();
  p.is_angle.clear();
  for (int i = 1; i <= knots; ++i) {
    p.solution.push_back(BandChainProblem::kGoalX * i / (knots + 1));
    p.solution.push_back(0.0);
    p.solution.push_back(std::numbers::pi);
    p.is_angle.insert(p.is_angle.end(), {false, false, true});
  }
  const double w = BandChainProblem::kSegmentWeight;
  p.optimal_cost = w * w * BandChainProblem::kGoalX * BandChainProblem::kGoalX / (knots + 1);
}

inline ReferenceProblem make_band_chain(int knots = 30) {
  ReferenceProblem p;
  p.name = "band_chain";
  p.problem = std::make_unique<BandChainProblem>(knots);
  fill_band_solution(p, knots);
  p.value_tolerance = 1e-5;
  return p;
}

// ---------------------------------------------------------------------------------------------
// (e) Nearest point of the unit disc to (2, 2): residuals (x - 2, y - 2), constraint
// g = x^2 + y^2 <= 1 (active). Optimum (1/sqrt2, 1/sqrt2), cost 2 (2 - 1/sqrt2)^2. Starts at the
// feasible (0, 0.5).
class ConstrainedCircleProblem final : public BlockProblem {
 public:
  ConstrainedCircleProblem() {
    add_group(2);
    add_block(2, {0});
    finish({0.0, 0.5});
  }
  [[nodiscard]] int num_constraints() const override { return 1; }
  void constraint_bounds(std::span<double> lower, std::span<double> upper) const override {
    lower[0] = -std::numeric_limits<double>::infinity();
    upper[0] = 1.0;
  }
  bool constraints(std::span<double> out) override {
    ++constraint_evaluations;
    const auto x = values();
    out[0] = x[0] * x[0] + x[1] * x[1];
    return true;
  }
  [[nodiscard]] int constraint_jacobian_nonzeros() const override { return 2; }
  void constraint_jacobian_structure(std::span<int> rows, std::span<int> cols) const override {
    rows[0] = rows[1] = 0;
    cols[0] = 0;
    cols[1] = 1;
  }
  bool constraint_jacobian_values(std::span<double> v) override {
    const auto x = values();
    v[0] = 2.0 * x[0];
    v[1] = 2.0 * x[1];
    return true;
  }
  int constraint_evaluations = 0;

 protected:
  bool evaluate(int, const double* const* x, double* r, double* j) const override {
    r[0] = x[0][0] - 2.0;
    r[1] = x[0][1] - 2.0;
    if (j != nullptr) {
      const double jacobian[4] = {1, 0, 0, 1};
      std::copy_n(jacobian, 4, j);
    }
    return true;
  }
};

inline ReferenceProblem make_constrained_circle() {
  ReferenceProblem p;
  p.name = "constrained_circle";
  p.problem = std::make_unique<ConstrainedCircleProblem>();
  const double c = 1.0 / std::numbers::sqrt2;
  p.solution = {c, c};
  p.is_angle.assign(2, false);
  p.optimal_cost = 2.0 * (2.0 - c) * (2.0 - c);
  p.value_tolerance = 1e-5;
  p.needs_constraints = true;
  return p;
}

// ---------------------------------------------------------------------------------------------
// (f) Bounds: residuals (x - 3, y + 1) with x in [-10, 1], y in [0, 5]. Optimum (1, 0), cost 5.
class BoundedPointProblem final : public BlockProblem {
 public:
  BoundedPointProblem() {
    add_group(2);
    add_block(2, {0});
    finish({0.0, 1.0});
  }
  [[nodiscard]] bool has_bounds() const override { return true; }
  void bounds(std::span<double> lower, std::span<double> upper) const override {
    lower[0] = -10.0;
    upper[0] = 1.0;
    lower[1] = 0.0;
    upper[1] = 5.0;
  }

 protected:
  bool evaluate(int, const double* const* x, double* r, double* j) const override {
    r[0] = x[0][0] - 3.0;
    r[1] = x[0][1] + 1.0;
    if (j != nullptr) {
      const double jacobian[4] = {1, 0, 0, 1};
      std::copy_n(jacobian, 4, j);
    }
    return true;
  }
};

inline ReferenceProblem make_bounded_point() {
  ReferenceProblem p;
  p.name = "bounded_point";
  p.problem = std::make_unique<BoundedPointProblem>();
  p.solution = {1.0, 0.0};
  p.is_angle.assign(2, false);
  p.optimal_cost = 5.0;
  p.value_tolerance = 1e-5;
  p.needs_bounds = true;
  return p;
}

// ---------------------------------------------------------------------------------------------
// Residual sqrt(x) - 1 started at x = -1: NaN at the start, so every evaluation fails.
class NanStartProblem final : public BlockProblem {
 public:
  NanStartProblem() {
    add_group(1);
    add_block(1, {0});
    finish({-1.0});
  }

 protected:
  bool evaluate(int, const double* const* x, double* r, double* j) const override {
    r[0] = std::sqrt(x[0][0]) - 1.0;
    if (j != nullptr) j[0] = 0.5 / std::sqrt(x[0][0]);
    return true;  // the NaN itself is caught by BlockProblem, as the framework's problem does
  }
};

inline std::unique_ptr<BlockProblem> make_nan_start() { return std::make_unique<NanStartProblem>(); }

}  // namespace hanav::testing
