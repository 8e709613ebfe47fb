// The constraints' part of the Lagrangian Hessian, sum_i lambda_i nabla^2 g_i(x), by forward
// differences of the constraint gradient G(x) = J_g(x)^T lambda.
//
// Why: ProblemView has first derivatives only. Leaving this part out (pure Gauss-Newton) is exact
// for linear constraints, but at an active nonlinear constraint Ipopt's Newton steps then ignore
// the curvature that holds the iterate on the constraint, and the iteration cycles (seen on the
// unit-disc problem of the conformance suite: no convergence in 200 iterations).
//
// Method (Curtis, Powell & Reid, "On the estimation of sparse Jacobian matrices", 1974; for
// Hessians Coleman & Moré, SIAM J. Numer. Anal. 20(1), 1983): variables are coloured so that no
// two of one colour share a row of the curvature's pattern (distance-2 colouring of the graph
// "appear in a common constraint"). Perturbing every variable of one colour at once,
//   G(x + sum_{k in C} h_k e_k) - G(x) ~ sum_{k in C} h_k H[:, k],
// recovers each H[i, k], k in C, from row i alone. One constraint Jacobian evaluation per colour;
// a band's limits couple 2-3 knots, so ~10-20 colours whatever the band length. The result is
// symmetrised, (H[i, k] + H[k, i]) / 2, and added to the lower triangle.
//
//   ConstraintCurvature c;
//   c.build(n, m, con_rows, con_cols);                 // cold, once per structure version
//   hessian.build(n, jac_rows, jac_cols, c.pattern()); // the Hessian structure holds its entries
//   c.bind(hessian);
//   c.add(view, x, lambda, out);                       // in eval_h, after the Gauss-Newton part
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "gauss_newton_hessian.hpp"
#include "hanav/solver.hpp"

namespace hanav::plugins::ipopt_solver {

class ConstraintCurvature {
 public:
  void build(int num_variables, int num_constraints, std::span<const int> rows, std::span<const int> cols);
  // The lower-triangle entries (i >= j) the curvature may fill.
  [[nodiscard]] std::span<const std::pair<int, int>> pattern() const { return pattern_; }
  // Resolves where each recovered value goes in `hessian` (built with `pattern()` as extra entries).
  void bind(const GaussNewtonHessian& hessian);
  [[nodiscard]] int colours() const { return static_cast<int>(colour_columns_.size()); }

  // Adds sum_i lambda_i nabla^2 g_i(x) to `out` (entries of the bound Hessian). `view` must hold
  // `x`; it holds `x` again on return. False when the constraint Jacobian fails at x; a colour
  // whose perturbed point fails is skipped (its curvature counts as zero).
  bool add(ProblemView& view, std::span<const double> x, std::span<const double> lambda, std::span<double> out);

 private:
  void gradient(std::span<const double> jacobian, std::span<const double> lambda, std::vector<double>& g) const;

  struct Recovery {
    int row = 0;          // H[row, column] is read from row `row` of the differenced gradient
    int column = 0;       // the perturbed variable
    int entry = -1;       // where it goes in the Hessian's values
    double weight = 1.0;  // 1 on the diagonal, 1/2 for each half of a symmetrised pair
  };

  int n_ = 0;
  int m_ = 0;
  std::vector<int> rows_, cols_;
  std::vector<std::pair<int, int>> pattern_;
  std::vector<std::vector<int>> colour_columns_;
  std::vector<std::vector<Recovery>> colour_recoveries_;
  std::vector<double> perturbed_, step_, jacobian_, g0_, g1_;
};

}  // namespace hanav::plugins::ipopt_solver
