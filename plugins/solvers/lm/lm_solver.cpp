#include "lm_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

namespace hanav::plugins::lm {

ParamSchema LmSolver::schema() {
  return {ParamSpec::real("initial_damping", 1e-5).range(1e-12, 1e6).doc("tau: initial mu = tau * max diag(J^T J)"),
          ParamSpec::integer("max_retries", 10).range(1, 100).doc("damping increases tried per iteration"),
          ParamSpec::real("gradient_tolerance", 1e-10).range(0.0, 1.0).doc("stop when max |J^T r| is below"),
          ParamSpec::real("step_tolerance", 1e-12).range(0.0, 1.0).doc("stop when the step is this small, relative")};
}

Status LmSolver::configure(const Params& params, PluginHost& /*host*/) {
  tau_ = params.real("initial_damping");
  max_retries_ = static_cast<int>(params.integer("max_retries"));
  gradient_tolerance_ = params.real("gradient_tolerance");
  step_tolerance_ = params.real("step_tolerance");
  return Status::ok();
}

void LmSolver::prepare_structure(const ProblemView& problem) {
  version_ = problem.structure_version();
  n_ = problem.num_variables();
  m_ = problem.num_residuals();
  const int nnz = problem.jacobian_nonzeros();
  rows_.resize(static_cast<std::size_t>(nnz));
  cols_.resize(static_cast<std::size_t>(nnz));
  problem.jacobian_structure(rows_, cols_);
  // Entries grouped by row and, within a row, by column (accumulate_row relies on it); stable, so
  // repeated (row, column) entries keep the problem's order. A band problem lists them so already.
  order_.resize(static_cast<std::size_t>(nnz));
  std::iota(order_.begin(), order_.end(), 0);
  const auto before = [&](int a, int b) {
    return rows_[a] < rows_[b] || (rows_[a] == rows_[b] && cols_[a] < cols_[b]);
  };
  // The common case gets a lean scan in linearize(): listed in order, no (row, column) twice.
  plain_order_ = true;
  for (int e = 1; e < nnz && plain_order_; ++e) plain_order_ = before(e - 1, e);
  if (!plain_order_ && !std::is_sorted(order_.begin(), order_.end(), before)) {
    std::stable_sort(order_.begin(), order_.end(), before);
  }
  row_begin_.assign(static_cast<std::size_t>(m_) + 1, 0);
  for (int e = 0; e < nnz; ++e) ++row_begin_[static_cast<std::size_t>(rows_[e]) + 1];
  for (int r = 0; r < m_; ++r) row_begin_[r + 1] += row_begin_[r];
  // Columns ascend within a row: its first and last entries span it.
  bandwidth_ = 0;
  for (int r = 0; r < m_; ++r) {
    if (row_begin_[r + 1] > row_begin_[r]) {
      bandwidth_ = std::max(bandwidth_, cols_[order_[row_begin_[r + 1] - 1]] - cols_[order_[row_begin_[r]]]);
    }
  }
  normal_.resize(n_, bandwidth_);
  damped_.resize(n_, bandwidth_);
  // The envelope of J^T J: row c reaches back to the first column of any residual row touching c.
  envelope_.assign(static_cast<std::size_t>(n_), std::numeric_limits<int>::max());
  for (int r = 0; r < m_; ++r) {
    if (row_begin_[r + 1] == row_begin_[r]) continue;
    const int first = cols_[order_[row_begin_[r]]];
    for (int p = row_begin_[r]; p < row_begin_[r + 1]; ++p) {
      int& e = envelope_[static_cast<std::size_t>(cols_[order_[p]])];
      e = std::min(e, first);
    }
  }
  for (int c = 0; c < n_; ++c) envelope_[static_cast<std::size_t>(c)] = std::min(envelope_[static_cast<std::size_t>(c)], c);
  damped_.set_envelope(envelope_);
  jac_.resize(static_cast<std::size_t>(nnz));
  residuals_.resize(static_cast<std::size_t>(m_));
  trial_residuals_.resize(static_cast<std::size_t>(m_));
  gradient_.resize(static_cast<std::size_t>(n_));
  step_.resize(static_cast<std::size_t>(n_));
}

double LmSolver::cost_of(std::span<const double> r) const {
  double c = 0.0;
  for (double v : r) c += v * v;
  return c;
}

// `col` strictly increasing: the lower triangle of the row's outer product is the pairs b <= a.
void LmSolver::accumulate_row(const int* col, const double* val, int count, double residual) {
  for (int a = 0; a < count; ++a) {
    const double va = val[a];
    gradient_[static_cast<std::size_t>(col[a])] += va * residual;
    double* row = normal_.row(col[a]);
    for (int b = 0; b <= a; ++b) row[col[b]] += va * val[b];
  }
}

bool LmSolver::linearize(ProblemView& problem, bool residuals_known) {
  // The Jacobian first: a problem may keep the residuals it computes with it (BandProblem does).
  if (!problem.jacobian_values(jac_)) return false;
  if (!residuals_known && !problem.residuals(residuals_)) return false;
  normal_.zero();
  std::fill(gradient_.begin(), gradient_.end(), 0.0);
  constexpr int kRowBuffer = 64;
  int nz_col[kRowBuffer];
  double nz_val[kRowBuffer];
  for (int r = 0; r < m_; ++r) {
    const double rv = residuals_[static_cast<std::size_t>(r)];
    if (row_begin_[r + 1] - row_begin_[r] > kRowBuffer) {
      // An unusually dense row: all pairs straight from the triplets.
      for (int p = row_begin_[r]; p < row_begin_[r + 1]; ++p) {
        const int ea = order_[p];
        gradient_[static_cast<std::size_t>(cols_[ea])] += jac_[ea] * rv;
        for (int q = row_begin_[r]; q < row_begin_[r + 1]; ++q) {
          const int eb = order_[q];
          if (cols_[eb] <= cols_[ea]) normal_.at(cols_[ea], cols_[eb]) += jac_[ea] * jac_[eb];
        }
      }
      continue;
    }
    // The row's non-zero entries only (inactive penalties have zero rows: most of a band's Jacobian),
    // in column order, repeated columns summed.
    int nz = 0;
    if (plain_order_) {
      for (int p = row_begin_[r]; p < row_begin_[r + 1]; ++p) {
        const double v = jac_[static_cast<std::size_t>(p)];
        if (v == 0.0) continue;
        nz_col[nz] = cols_[static_cast<std::size_t>(p)];
        nz_val[nz] = v;
        ++nz;
      }
      if (nz > 0) accumulate_row(nz_col, nz_val, nz, rv);
      continue;
    }
    for (int p = row_begin_[r]; p < row_begin_[r + 1]; ++p) {
      const int e = order_[p];
      if (jac_[e] == 0.0) continue;
      if (nz > 0 && nz_col[nz - 1] == cols_[e]) {
        nz_val[nz - 1] += jac_[e];
        continue;
      }
      nz_col[nz] = cols_[e];
      nz_val[nz] = jac_[e];
      ++nz;
    }
    if (nz > 0) accumulate_row(nz_col, nz_val, nz, rv);
  }
  for (double g : gradient_) if (!std::isfinite(g)) return false;
  return true;
}

SolveResult LmSolver::solve(ProblemView& problem, const SolveOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  SolveResult result;
  const auto finish = [&](SolveStatus status) {
    result.status = status;
    result.solve_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return result;
  };
  if (problem.num_variables() <= 0 || problem.num_residuals() <= 0) return finish(SolveStatus::kInvalidProblem);
  if (problem.structure_version() != version_ || problem.num_variables() != n_ || problem.num_residuals() != m_) {
    prepare_structure(problem);
  }
  if (!linearize(problem)) return finish(SolveStatus::kNumericalFailure);
  double cost = cost_of(residuals_);
  result.initial_cost = cost;
  result.final_cost = cost;
  double max_diag = 0.0;
  for (int i = 0; i < n_; ++i) max_diag = std::max(max_diag, normal_.at(i, i));
  double mu = tau_ * std::max(max_diag, 1e-12);
  double nu = 2.0;
  SolveStatus status = SolveStatus::kMaxIterations;
  bool linearized = true;  // J, J^T J and J^T r belong to the current values
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    if (std::chrono::steady_clock::now() >= options.deadline) {
      status = SolveStatus::kDeadline;
      break;
    }
    // After an accepted step, linearise only when another iteration follows (the residuals are known).
    if (!linearized) {
      if (!linearize(problem, true)) return finish(SolveStatus::kNumericalFailure);
      linearized = true;
    }
    double gmax = 0.0;
    for (double g : gradient_) gmax = std::max(gmax, std::abs(g));
    if (gmax <= gradient_tolerance_) {
      status = SolveStatus::kConverged;
      break;
    }
    bool accepted = false;
    bool converged = false;
    for (int attempt = 0; attempt < max_retries_ && !accepted; ++attempt) {
      // (J^T J + mu I) h = -J^T r
      for (int i = 0; i < n_; ++i) step_[static_cast<std::size_t>(i)] = -gradient_[static_cast<std::size_t>(i)];
      if (!damped_.factorize(normal_, mu)) {
        mu *= nu;
        nu *= 2.0;
        continue;
      }
      damped_.solve(step_);
      double step_norm = 0.0, x_norm = 0.0, predicted = 0.0;
      const auto x = problem.values();
      for (int i = 0; i < n_; ++i) {
        const double h = step_[static_cast<std::size_t>(i)];
        step_norm += h * h;
        x_norm += x[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(i)];
        predicted += h * (mu * h - gradient_[static_cast<std::size_t>(i)]);
      }
      if (std::sqrt(step_norm) <= step_tolerance_ * (std::sqrt(x_norm) + step_tolerance_)) {
        converged = true;
        break;
      }
      problem.save();
      problem.apply_update(step_);
      const bool ok = problem.residuals(trial_residuals_);
      const double trial = ok ? cost_of(trial_residuals_) : std::numeric_limits<double>::infinity();
      const double rho = predicted > 0.0 ? (cost - trial) / predicted : -1.0;
      if (ok && std::isfinite(trial) && rho > 0.0) {
        accepted = true;
        const double decrease = cost - trial;
        cost = trial;
        mu *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
        nu = 2.0;
        residuals_.swap(trial_residuals_);  // the trial point is the new current point
        linearized = false;
        if (decrease <= options.function_tolerance * std::max(cost, 1e-300)) converged = true;
      } else {
        problem.restore();
        mu *= nu;
        nu *= 2.0;
      }
    }
    result.iterations = iteration + 1;
    if (converged || !accepted) {
      status = SolveStatus::kConverged;
      break;
    }
  }
  result.final_cost = cost;
  if (!std::isfinite(cost)) return finish(SolveStatus::kNumericalFailure);
  return finish(status);
}

}  // namespace hanav::plugins::lm
