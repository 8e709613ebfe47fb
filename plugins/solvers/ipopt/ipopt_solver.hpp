// `ipopt`: the band problem as a nonlinear program solved by Ipopt 3.11 (interior point, filter
// line search; Wächter & Biegler, Math. Programming 106(1), 2006), with Debian's MUMPS.
//
// What it is for: the one backend that honours hard limits. Terms a pipeline marks
// `role: constraint` reach it as inequality constraints lower <= g(x) <= upper (ProblemView's
// constraint API), and variable bounds as bounds, instead of as penalties (ARCHITECTURE.md §7).
// The objective is f = sum r^2 (problem_nlp.hpp has the NLP and its Hessian).
//
// Status: Solve_Succeeded / Solved_To_Acceptable_Level / Search_Direction_Becomes_Too_Small (the
// step is below machine precision at a stationary point) -> converged; Maximum_Iterations_Exceeded
// -> max_iterations; Maximum_CpuTime_Exceeded or the wall-clock deadline (checked after every
// iteration) -> deadline; Invalid_Number_Detected, Restoration_Failed, Infeasible_Problem_Detected,
// Diverging_Iterates, errors -> numerical_failure; Invalid_Problem_Definition, Not_Enough_Degrees_
// Of_Freedom, Invalid_Option -> invalid_problem. On numerical failure or an invalid problem the
// view gets its starting values back; otherwise the last iterate, with every angle wrapped to
// (-pi, pi] (Ipopt moves angles as plain numbers), is written with `set_values`.
//
// Caching: the NLP's structures (Jacobian triplets, Hessian sparsity, colouring) are built once
// per structure version; while it stays, Ipopt re-optimises with the algorithm objects of the
// previous solve (ReOptimizeTNLP), re-reading options, bounds and the starting point.
//
// Pitfalls: SolveOptions::function_tolerance has no Ipopt counterpart (Ipopt stops on the scaled
// KKT error `tolerance`). Ipopt allocates in every solve. An interior-point method starts from a
// barrier parameter mu_init: with few iterations (the planner's warm 5) it may stop before mu is
// small, so expect max_iterations more often than with `lm` or `ceres`.
#pragma once

#include <IpIpoptApplication.hpp>
#include <string>
#include <vector>

#include "hanav/params.hpp"
#include "hanav/solver.hpp"
#include "problem_nlp.hpp"

namespace hanav::plugins::ipopt_solver {

class IpoptSolver final : public Solver {
 public:
  static ParamSchema schema();

  IpoptSolver();
  ~IpoptSolver() override;
  Status configure(const Params& params, PluginHost& host) override;
  // Not thread-safe: Debian's sequential MUMPS (libmumps-seq) keeps process-wide state; two solves
  // in two threads crash it (`PB allocation in DMUMPS_LOAD_INIT`, issue #15).
  [[nodiscard]] SolverCapabilities capabilities() const override { return {true, true, true, false}; }
  SolveResult solve(ProblemView& problem, const SolveOptions& options) override;

  // Ipopt's own return code of the last solve (for tests and diagnostics).
  [[nodiscard]] Ipopt::ApplicationReturnStatus last_return_status() const { return last_return_status_; }

 private:
  bool configured_ = false;
  bool exact_hessian_ = true;
  bool constraint_curvature_ = true;
  bool reoptimizable_ = false;  // Ipopt holds an algorithm built for the NLP's current structure
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  Ipopt::SmartPtr<ProblemNlp> nlp_;
  std::vector<double> start_values_;   // restored when the solve fails
  std::vector<double> result_values_;  // the last iterate with wrapped angles
  Ipopt::ApplicationReturnStatus last_return_status_ = Ipopt::Internal_Error;
};

}  // namespace hanav::plugins::ipopt_solver
