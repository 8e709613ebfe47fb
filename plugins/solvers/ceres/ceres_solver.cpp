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

  options_.max_num_iterations = std::max(0, options.max_iterations);
  options_.function_tolerance =
      std::isfinite(options.function_tolerance) ? std::max(0.0, options.function_tolerance) : 0.0;
  options_.max_solver_time_in_seconds = kNoTimeLimitS;
  if (options.deadline != Clock::time_point::max()) {
    const double left_s = std::chrono::duration<double>(options.deadline - Clock::now()).count();
    options_.max_solver_time_in_seconds = std::clamp(left_s, 0.0, kNoTimeLimitS);
  }
  if (std::string why; !options_.IsValid(&why)) return finish(SolveStatus::kInvalidProblem);

  ::ceres::Solver::Summary summary;
  ::ceres::Solve(options_, &model_.problem(), &summary);
  // Summary::iterations holds iteration 0 (the starting point) too; this is the count Ceres
  // compares with max_num_iterations.
  const int done = std::max(0, static_cast<int>(summary.iterations.size()) - 1);
  result.iterations = done;
  // Ceres' cost is 0.5 * sum r^2 (ceres/solver.h, Summary::final_cost).
  result.final_cost = summary.final_cost >= 0.0 ? 2.0 * summary.final_cost + constant : kNaN;

  SolveStatus status = SolveStatus::kNumericalFailure;
  switch (summary.termination_type) {
    case ::ceres::CONVERGENCE:
    case ::ceres::USER_SUCCESS:
      status = SolveStatus::kConverged;
      break;
    case ::ceres::NO_CONVERGENCE:  // the iteration or the time budget ran out
      status = done >= options_.max_num_iterations ? SolveStatus::kMaxIterations : SolveStatus::kDeadline;
      break;
    case ::ceres::FAILURE:
    case ::ceres::USER_FAILURE:
      status = SolveStatus::kNumericalFailure;
      break;
  }
  if (status == SolveStatus::kNumericalFailure || !std::isfinite(result.final_cost)) {
    result.final_cost = result.initial_cost;
    return finish(SolveStatus::kNumericalFailure);
  }
  problem.set_values(model_.values());
  return finish(status);
}

}  // namespace hanav::plugins::ceres_solver
