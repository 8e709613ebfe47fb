// `lm`: our own sparse Levenberg-Marquardt for the band problem.
//
// Every term reads a few consecutive knots, and variables are ordered along the band, so the
// normal matrix J^T J is banded; it is accumulated straight into band storage and factorised by
// band Cholesky in O(n * bandwidth^2). The damping follows Madsen, Nielsen & Tingleff, "Methods for
// non-linear least squares problems" (2004), §3.2 (gain ratio, mu update by max(1/3, 1-(2rho-1)^3)),
// with up to `max_retries` damping increases per iteration as g2o's Levenberg algorithm does.
//
// Cost per iteration: one trial residual evaluation and one factorisation per attempt, one Jacobian
// per accepted step — except after the last iteration's, which nothing would use. J^T J + mu I is
// factorised straight from J^T J (no copy per attempt); the common bandwidths run unrolled kernels
// (banded_cholesky.hpp). The Jacobian is asked for before the residuals, so that a problem may hand
// over the residuals it computed with it (BandProblem does). Other damping rules were tried on the
// bench problems — faster damping growth after a rejected step (MINPACK-style quadratic
// interpolation of the cost along the step), a backtracking line search instead of a new
// factorisation — and gave fewer rejected steps but worse final costs; Nielsen's rule stays.
#pragma once

#include <cstdint>
#include <vector>

#include "banded_cholesky.hpp"
#include "hanav/solver.hpp"

namespace hanav::plugins::lm {

class LmSolver final : public Solver {
 public:
  static ParamSchema schema();
  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] SolverCapabilities capabilities() const override { return {true, false, false}; }
  SolveResult solve(ProblemView& problem, const SolveOptions& options) override;

  [[nodiscard]] int last_bandwidth() const { return bandwidth_; }

 private:
  void prepare_structure(const ProblemView& problem);
  // J values, A = J^T J, g = J^T r; the residuals at the current values are evaluated unless
  // `residuals_known` (they are in residuals_ already).
  bool linearize(ProblemView& problem, bool residuals_known = false);
  double cost_of(std::span<const double> r) const;
  void accumulate_row(const int* col, const double* val, int count, double residual);

  double tau_ = 1e-5;            // initial damping relative to max diag(J^T J)
  int max_retries_ = 10;
  double gradient_tolerance_ = 1e-10;
  double step_tolerance_ = 1e-12;

  std::uint64_t version_ = ~std::uint64_t{0};
  int n_ = 0;
  int m_ = 0;
  int bandwidth_ = 0;
  bool plain_order_ = false;  // the triplets come row by row, columns ascending, none repeated
  std::vector<int> rows_, cols_, order_, row_begin_;
  std::vector<double> jac_, residuals_, trial_residuals_, gradient_, step_;
  BandedMatrix normal_, damped_;
  std::vector<int> envelope_;  // first column of each row of J^T J
};

}  // namespace hanav::plugins::lm
