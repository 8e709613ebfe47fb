#include "ceres_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace hanav::plugins::ceres_solver {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kNoTimeLimitS = 1e9;  // Ceres' own default for max_solver_time_in_seconds

// Our names for the linear solvers worth offering for band problems (Ceres' own names, lower case).
const std::vector<std::pair<std::string, ::ceres::LinearSolverType>>& linear_solvers() {
  static const std::vector<std::pair<std::string, ::ceres::LinearSolverType>> offered = {
      {"sparse_normal_cholesky", ::ceres::SPARSE_NORMAL_CHOLESKY},
      {"dense_normal_cholesky", ::ceres::DENSE_NORMAL_CHOLESKY},
      {"dense_qr", ::ceres::DENSE_QR},
      {"dense_schur", ::ceres::DENSE_SCHUR},
      {"sparse_schur", ::ceres::SPARSE_SCHUR},
  };
  return offered;
}

bool sparse_available() {
  return ::ceres::IsSparseLinearAlgebraLibraryTypeAvailable(::ceres::SUITE_SPARSE) ||
         ::ceres::IsSparseLinearAlgebraLibraryTypeAvailable(::ceres::EIGEN_SPARSE) ||
         ::ceres::IsSparseLinearAlgebraLibraryTypeAvailable(::ceres::CX_SPARSE);
}

double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

}  // namespace

::ceres::CallbackReturnType AcceptedStepLimit::operator()(const ::ceres::IterationSummary& summary) {
  if (summary.iteration == 0) return limit_ > 0 ? ::ceres::SOLVER_CONTINUE : ::ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  if (summary.step_is_successful) {
    ++accepted_;
    rejected_in_a_row_ = 0;
  } else if (++rejected_in_a_row_ >= retries_) {
    retries_exhausted_ = true;
    return ::ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }
  return accepted_ >= limit_ ? ::ceres::SOLVER_TERMINATE_SUCCESSFULLY : ::ceres::SOLVER_CONTINUE;
}

ParamSchema CeresSolver::schema() {
  std::vector<std::string> names;
  for (const auto& [name, type] : linear_solvers()) names.push_back(name);
  return ParamSchema{
      ParamSpec::string("linear_solver", sparse_available() ? "sparse_normal_cholesky" : "dense_qr")
          .one_of(std::move(names))
          .doc("Ceres linear solver for the trust-region step (default: sparse when Ceres has a sparse library)"),
      ParamSpec::string("trust_region_strategy", "levenberg_marquardt")
          .one_of({"levenberg_marquardt", "dogleg"})
          .doc("Ceres trust-region strategy"),
      ParamSpec::real("gradient_tolerance", 1e-10)
          .range(0.0, 1.0)
          .doc("converged when the max-norm of the projected gradient step falls below this"),
      ParamSpec::boolean("warm_trust_region", true)
          .doc("start each solve from the trust-region radius the previous solve ended with"),
      ParamSpec::real("initial_trust_region_radius", 1e4)
          .range(1e-12, 1e16)
          .doc("Ceres initial_trust_region_radius (the first solve's, or every solve's without warm_trust_region)"),
      ParamSpec::string("damping", "levenberg")
          .one_of({"levenberg", "marquardt"})
          .doc("levenberg: (J^T J + I/radius) as lm; marquardt: Ceres' default, column-scaled J and diag(J^T J)/radius"),
      ParamSpec::integer("max_retries", 10)
          .range(1, 100)
          .doc("rejected trial steps in a row before a solve stops (max_iterations counts accepted steps)"),
      ParamSpec::real("parameter_tolerance", 1e-8).range(0.0, 1.0).doc("converged when |dx| <= (|x| + tol) * tol"),
  };
}

Status CeresSolver::configure(const Params& params, PluginHost& /*host*/) {
  configured_ = false;
  const std::string& linear = params.string("linear_solver");
  const auto& solvers = linear_solvers();
  const auto found = std::find_if(solvers.begin(), solvers.end(), [&](const auto& s) { return s.first == linear; });
  if (found == solvers.end())
    return Status::invalid("linear_solver '" + linear + "' is not one of the offered solvers");

  options_ = ::ceres::Solver::Options{};
  options_.linear_solver_type = found->second;
  options_.trust_region_strategy_type =
      params.string("trust_region_strategy") == "dogleg" ? ::ceres::DOGLEG : ::ceres::LEVENBERG_MARQUARDT;
  options_.gradient_tolerance = params.real("gradient_tolerance");
  options_.parameter_tolerance = params.real("parameter_tolerance");
  options_.num_threads = 1;  // evaluate_block is not thread-safe
  max_retries_ = static_cast<int>(params.integer("max_retries"));
  if (params.string("damping") == "levenberg") {
    // D = I in Ceres' (J^T J + D^T D / radius): no column scaling, the damping diagonal pinned to 1.
    // Column scaling leaves the band's weak directions (inactive hinge penalties) almost undamped:
    // steps there are long, the band folds or its time steps explode (issue #15).
    options_.jacobi_scaling = false;
    options_.min_lm_diagonal = 1.0;
    options_.max_lm_diagonal = 1.0;
  }
  warm_trust_region_ = params.boolean("warm_trust_region");
  initial_radius_ = next_radius_ = params.real("initial_trust_region_radius");
  options_.callbacks = {&step_limit_};
  options_.minimizer_progress_to_stdout = false;
  options_.logging_type = ::ceres::SILENT;

  std::string why;
  if (!options_.IsValid(&why))
    return Status::invalid("Ceres refuses linear_solver '" + linear + "' in this build: " + why);
  configured_ = true;
  return Status::ok();
}

double CeresSolver::cost_at_current_values(ProblemView& problem) {
  residuals_.resize(static_cast<std::size_t>(std::max(0, problem.num_residuals())));
  if (!problem.residuals(residuals_)) return std::numeric_limits<double>::quiet_NaN();
  double cost = 0.0;
  for (const double r : residuals_) cost += r * r;
  return cost;
}

SolveResult CeresSolver::solve(ProblemView& problem, const SolveOptions& options) {
  const Clock::time_point start = Clock::now();
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  SolveResult result;
  const auto finish = [&](SolveStatus status) {
    result.status = status;
    result.solve_time_ms = elapsed_ms(start);
    return result;
  };
  if (!configured_) return finish(SolveStatus::kInvalidProblem);
  if (start >= options.deadline) {
    result.initial_cost = result.final_cost = cost_at_current_values(problem);
    return finish(SolveStatus::kDeadline);
  }

  if (!model_.built_for(problem)) {
    if (!model_.build(problem, last_invalid_reason_)) return finish(SolveStatus::kInvalidProblem);
    ++builds_;
  }
  // Checked here, not left to Ceres: Ceres reports a failed first evaluation through glog
  // (LOG(ERROR) "Terminating: Residual and Jacobian evaluation failed"), and solve may not log.
  result.initial_cost = result.final_cost = cost_at_current_values(problem);
  if (!std::isfinite(result.initial_cost)) return finish(SolveStatus::kNumericalFailure);
  model_.load(problem);
  const double constant = model_.constant_cost();
  if (!std::isfinite(constant)) return finish(SolveStatus::kNumericalFailure);

  // Ceres' own cap counts rejected steps too; the callback stops at the accepted-step limit first.
  const int limit = std::max(0, options.max_iterations);
  step_limit_.reset(limit, max_retries_);
  options_.max_num_iterations = limit * (max_retries_ + 1);
  options_.function_tolerance =
      std::isfinite(options.function_tolerance) ? std::max(0.0, options.function_tolerance) : 0.0;
  options_.max_solver_time_in_seconds = kNoTimeLimitS;
  if (options.deadline != Clock::time_point::max()) {
    const double left_s = std::chrono::duration<double>(options.deadline - Clock::now()).count();
    options_.max_solver_time_in_seconds = std::clamp(left_s, 0.0, kNoTimeLimitS);
  }
  options_.initial_trust_region_radius = warm_trust_region_ ? next_radius_ : initial_radius_;
  if (std::string why; !options_.IsValid(&why)) return finish(SolveStatus::kInvalidProblem);

  ::ceres::Solver::Summary summary;
  ::ceres::Solve(options_, &model_.problem(), &summary);
  const int done = step_limit_.accepted();  // accepted steps, not Ceres' trial count
  result.iterations = done;
  // Ceres' cost is 0.5 * sum r^2 (ceres/solver.h, Summary::final_cost).
  result.final_cost = summary.final_cost >= 0.0 ? 2.0 * summary.final_cost + constant : kNaN;

  SolveStatus status = SolveStatus::kNumericalFailure;
  switch (summary.termination_type) {
    case ::ceres::CONVERGENCE:
      status = SolveStatus::kConverged;
      break;
    case ::ceres::USER_SUCCESS:  // the callback: the accepted-step limit, or no acceptable step
      status = step_limit_.reached_limit() && !step_limit_.retries_exhausted() ? SolveStatus::kMaxIterations
                                                                              : SolveStatus::kConverged;
      break;
    case ::ceres::NO_CONVERGENCE:  // Ceres' own iteration cap or the time budget ran out
      status = Clock::now() >= options.deadline ? SolveStatus::kDeadline : SolveStatus::kMaxIterations;
      break;
    case ::ceres::FAILURE:
    case ::ceres::USER_FAILURE:
      status = SolveStatus::kNumericalFailure;
      break;
  }
  // The next solve starts where this one ended, inside Ceres' own bounds of the radius.
  const double radius = summary.iterations.empty() ? initial_radius_ : summary.iterations.back().trust_region_radius;
  next_radius_ = std::isfinite(radius) && radius > 0.0 ? std::clamp(radius, 1e-12, options_.max_trust_region_radius)
                                                       : initial_radius_;
  if (status == SolveStatus::kNumericalFailure || !std::isfinite(result.final_cost)) {
    next_radius_ = initial_radius_;
    result.final_cost = result.initial_cost;
    return finish(SolveStatus::kNumericalFailure);
  }
  problem.set_values(model_.values());
  return finish(status);
}

}  // namespace hanav::plugins::ceres_solver
