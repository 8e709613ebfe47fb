// `ceres`: the band problem solved by Ceres Solver 2.1's trust-region minimiser.
//
// What it is for: A/B comparisons of our own `lm` against a mature, general sparse least-squares
// solver on exactly the same ProblemView (ARCHITECTURE.md §7). The ceres::Problem (one parameter
// block per variable group, one cost function per residual block, a wrapping manifold on groups
// with an angle; ceres_model.hpp) is built once per `structure_version()` and reused while the
// structure stays, so a warm solve only copies values in and out.
//
// Costs: Ceres reports 0.5 * sum r^2; this solver reports sum r^2 like every hanav solver.
// Iterations: `max_iterations` counts accepted steps, as in `lm`; up to `max_retries` rejected
// trial steps in a row are tried before the solve stops (AcceptedStepLimit below).
// Trust region: with `warm_trust_region` a solve starts from the radius the previous solve ended
// with (the band planner solves nearly the same problem again and again, cycle after cycle and
// outer iteration after outer iteration); Ceres otherwise starts every solve at 1e4, a nearly
// undamped Gauss-Newton step on the column-scaled band problem, and spends most of the band
// planner's 5 inner iterations shrinking the radius again (issue #15, docs/results/solvers.md).
// Status: CONVERGENCE -> converged; NO_CONVERGENCE -> max_iterations, or deadline when the time
// budget (`max_solver_time_in_seconds` = time left until the deadline) ran out first; residuals
// that cannot be evaluated at the start (checked before Ceres runs) or FAILURE (an evaluation
// failed later) -> numerical_failure, with the problem's values left as they were; a view that
// breaks the ProblemView contract -> invalid_problem (reason in `last_invalid_reason()`). Values
// are written back with `set_values` otherwise.
//
// Pitfalls: Ceres allocates inside Solve (preprocessing, linear solver), so unlike `lm` a solve is
// not allocation-free. `num_threads` is 1 because ProblemView::evaluate_block is not thread-safe.
// Ceres 2.1 writes a glog ERROR line when an evaluation fails after the first iteration (e.g. a
// Jacobian that turns NaN at an accepted step); that is Ceres' own logging, not ours to silence.
#pragma once

#include <ceres/iteration_callback.h>
#include <ceres/solver.h>

#include <string>
#include <vector>

#include "ceres_model.hpp"
#include "hanav/params.hpp"
#include "hanav/solver.hpp"

namespace hanav::plugins::ceres_solver {

// Counts Ceres iterations the way every hanav solver does (solver.hpp: max_iterations counts
// accepted steps): Ceres counts a rejected trial step as an iteration too, so with the band
// planner's 5 inner iterations a solve that starts with too large a trust region (every solve
// starts at `initial_trust_region_radius`) stopped after 5 rejected steps and left the band as it
// was, cycle after cycle (issue #15). Stops Ceres after `limit` accepted steps, or after `retries`
// rejected steps in a row (no acceptable step: converged, as `lm` says).
class AcceptedStepLimit final : public ::ceres::IterationCallback {
 public:
  void reset(int limit, int retries) {
    limit_ = limit;
    retries_ = retries;
    accepted_ = 0;
    rejected_in_a_row_ = 0;
    retries_exhausted_ = false;
  }
  ::ceres::CallbackReturnType operator()(const ::ceres::IterationSummary& summary) override;
  [[nodiscard]] int accepted() const { return accepted_; }
  [[nodiscard]] bool reached_limit() const { return accepted_ >= limit_; }
  [[nodiscard]] bool retries_exhausted() const { return retries_exhausted_; }

 private:
  int limit_ = 0;
  int retries_ = 1;
  int accepted_ = 0;
  int rejected_in_a_row_ = 0;
  bool retries_exhausted_ = false;
};

class CeresSolver final : public Solver {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] SolverCapabilities capabilities() const override { return {true, false, false}; }
  SolveResult solve(ProblemView& problem, const SolveOptions& options) override;

  // How often the ceres::Problem was (re)built: once per structure version (for tests).
  [[nodiscard]] int builds() const { return builds_; }
  // Why the last invalid_problem result was given (the hot path may not log it).
  [[nodiscard]] const std::string& last_invalid_reason() const { return last_invalid_reason_; }

 private:
  double cost_at_current_values(ProblemView& problem);

  bool configured_ = false;
  ::ceres::Solver::Options options_;
  AcceptedStepLimit step_limit_;
  int max_retries_ = 10;
  bool warm_trust_region_ = true;
  double initial_radius_ = 1e4;   // Ceres' initial_trust_region_radius, from the parameters
  double next_radius_ = 1e4;      // where the next solve starts (the last solve's final radius)
  CeresModel model_;
  int builds_ = 0;
  std::string last_invalid_reason_;
  std::vector<double> residuals_;  // for the starting cost (sum r^2 over the view's residuals)
};

}  // namespace hanav::plugins::ceres_solver
