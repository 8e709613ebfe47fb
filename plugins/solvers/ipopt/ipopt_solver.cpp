#include "ipopt_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "hanav/types.hpp"

namespace hanav::plugins::ipopt_solver {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kNoTimeLimitS = 1e6;  // Ipopt's default max_cpu_time

double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

SolveStatus to_solve_status(Ipopt::ApplicationReturnStatus status, bool deadline_hit) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Search_Direction_Becomes_Too_Small:
    case Ipopt::Feasible_Point_Found:
      return SolveStatus::kConverged;
    case Ipopt::Maximum_Iterations_Exceeded:
      return SolveStatus::kMaxIterations;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolveStatus::kDeadline;
    case Ipopt::User_Requested_Stop:
      return deadline_hit ? SolveStatus::kDeadline : SolveStatus::kNumericalFailure;
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
    case Ipopt::Invalid_Problem_Definition:
    case Ipopt::Invalid_Option:
      return SolveStatus::kInvalidProblem;
    case Ipopt::Infeasible_Problem_Detected:
      return SolveStatus::kInfeasible;
    default:
      return SolveStatus::kNumericalFailure;  // infeasible, diverging, restoration, NaN, errors
  }
}

}  // namespace

ParamSchema IpoptSolver::schema() {
  return ParamSchema{
      ParamSpec::real("tolerance", 1e-6)
          .range(1e-14, 1.0)
          .doc("Ipopt 'tol': converged when the scaled KKT error falls below this"),
      ParamSpec::integer("print_level", 0).range(0, 12).doc("Ipopt console output level (0: silent)"),
      ParamSpec::string("mu_strategy", "adaptive")
          .one_of({"adaptive", "monotone"})
          .doc("Ipopt barrier parameter update"),
      ParamSpec::string("hessian", "gauss_newton")
          .one_of({"gauss_newton", "limited_memory"})
          .doc("Lagrangian Hessian: 2 J^T J (+ constraint curvature) passed as exact, or Ipopt's L-BFGS"),
      ParamSpec::real("hessian_damping", 1e-3)
          .range(0.0, 1e6)
          .doc("with gauss_newton: add this times max diag(2 J^T J) to the Hessian's diagonal (Levenberg damping)"),
      ParamSpec::boolean("constraint_curvature", true)
          .doc("with gauss_newton: add the constraints' curvature by finite differences of their Jacobian"),
  };
}

IpoptSolver::IpoptSolver() = default;
IpoptSolver::~IpoptSolver() = default;

Status IpoptSolver::configure(const Params& params, PluginHost& /*host*/) {
  configured_ = false;
  reoptimizable_ = false;
  exact_hessian_ = params.string("hessian") == "gauss_newton";
  constraint_curvature_ = params.boolean("constraint_curvature");
  app_ = IpoptApplicationFactory();
  const Ipopt::SmartPtr<Ipopt::OptionsList> options = app_->Options();
  bool ok = true;
  ok &= options->SetIntegerValue("print_level", static_cast<Ipopt::Index>(params.integer("print_level")));
  ok &= options->SetStringValue("sb", "yes");  // no banner
  ok &= options->SetStringValue("print_user_options", "no");
  ok &= options->SetNumericValue("tol", params.real("tolerance"));
  ok &= options->SetStringValue("mu_strategy", params.string("mu_strategy"));
  ok &= options->SetStringValue("hessian_approximation", exact_hessian_ ? "exact" : "limited-memory");
  if (!ok) return Status::invalid("Ipopt refused an option (print_level, tolerance, mu_strategy or hessian)");
  // An empty option stream: Initialize() would read ./ipopt.opt, which must not change a pipeline.
  std::istringstream no_option_file;
  if (app_->Initialize(no_option_file) != Ipopt::Solve_Succeeded) return Status::internal("Ipopt failed to initialise");
  nlp_ = new ProblemNlp();
  nlp_->set_damping(exact_hessian_ ? params.real("hessian_damping") : 0.0);
  configured_ = true;
  return Status::ok();
}

SolveResult IpoptSolver::solve(ProblemView& problem, const SolveOptions& options) {
  const Clock::time_point start = Clock::now();
  SolveResult result;
  const auto finish = [&](SolveStatus status) {
    result.status = status;
    result.solve_time_ms = elapsed_ms(start);
    return result;
  };
  if (!configured_) return finish(SolveStatus::kInvalidProblem);
  if (!nlp_->prepare(problem, exact_hessian_, constraint_curvature_)) return finish(SolveStatus::kInvalidProblem);
  result.initial_cost = result.final_cost = nlp_->cost_at_view_values();
  if (!std::isfinite(result.initial_cost)) return finish(SolveStatus::kNumericalFailure);
  if (Clock::now() >= options.deadline) return finish(SolveStatus::kDeadline);
  if (problem.num_variables() == 0) return finish(SolveStatus::kConverged);

  const std::span<const double> x0 = problem.values();
  start_values_.assign(x0.begin(), x0.end());
  const Ipopt::SmartPtr<Ipopt::OptionsList> ipopt_options = app_->Options();
  ipopt_options->SetIntegerValue("max_iter", std::max(0, options.max_iterations));
  double cpu_s = kNoTimeLimitS;
  if (options.deadline != Clock::time_point::max())
    cpu_s = std::clamp(std::chrono::duration<double>(options.deadline - Clock::now()).count(), 1e-6, kNoTimeLimitS);
  ipopt_options->SetNumericValue("max_cpu_time", cpu_s);

  nlp_->start(options.deadline);
  try {
    const Ipopt::SmartPtr<Ipopt::TNLP> tnlp(Ipopt::GetRawPtr(nlp_));
    last_return_status_ =
        reoptimizable_ && !nlp_->structure_changed() ? app_->ReOptimizeTNLP(tnlp) : app_->OptimizeTNLP(tnlp);
  } catch (...) {  // Ipopt catches its own; nothing may cross the plugin boundary anyway
    last_return_status_ = Ipopt::NonIpopt_Exception_Thrown;
  }
  const SolveStatus status = to_solve_status(last_return_status_, nlp_->stopped_at_deadline());
  reoptimizable_ = status != SolveStatus::kInvalidProblem && last_return_status_ > Ipopt::Unrecoverable_Exception;
  result.iterations = nlp_->iterations();
  result.max_constraint_violation = nlp_->max_constraint_violation();

  const bool usable = status != SolveStatus::kNumericalFailure && status != SolveStatus::kInvalidProblem &&
                      status != SolveStatus::kInfeasible && nlp_->finalized() && std::isfinite(nlp_->final_objective());
  if (!usable) {
    problem.set_values(start_values_);
    result.final_cost = result.initial_cost;
    return finish(status == SolveStatus::kInvalidProblem || status == SolveStatus::kInfeasible
                      ? status
                      : SolveStatus::kNumericalFailure);
  }
  // Ipopt moved angles as plain numbers: wrap them back onto (-pi, pi].
  result_values_.assign(nlp_->final_values().begin(), nlp_->final_values().end());
  for (const VariableGroup& g : problem.groups()) {
    const int angle = g.offset + g.angle_index;
    if (g.angle_index >= 0 && angle < static_cast<int>(result_values_.size())) {
      double& a = result_values_[static_cast<std::size_t>(angle)];
      a = normalize_angle(a);
    }
  }
  problem.set_values(result_values_);
  // Evaluated again rather than Ipopt's objective: with honor_original_bounds Ipopt moves the
  // final x back inside the bounds after computing its objective.
  const double written_cost = nlp_->cost_at_view_values();
  result.final_cost = std::isfinite(written_cost) ? written_cost : nlp_->final_objective();
  return finish(status);
}

}  // namespace hanav::plugins::ipopt_solver
