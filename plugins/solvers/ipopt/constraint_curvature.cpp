#include "constraint_curvature.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hanav::plugins::ipopt_solver {

namespace {

void sort_unique(std::vector<int>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

void ConstraintCurvature::build(int num_variables, int num_constraints, std::span<const int> rows,
                                std::span<const int> cols) {
  n_ = num_variables;
  m_ = num_constraints;
  rows_.assign(rows.begin(), rows.end());
  cols_.assign(cols.begin(), cols.end());
  pattern_.clear();
  colour_columns_.clear();
  colour_recoveries_.clear();

  // Variables of each constraint, then each variable's neighbours: the variables it shares a
  // constraint with (itself included). H[i, k] can be nonzero only for neighbours i, k.
  std::vector<std::vector<int>> row_vars(static_cast<std::size_t>(m_));
  for (std::size_t t = 0; t < rows_.size(); ++t) row_vars[static_cast<std::size_t>(rows_[t])].push_back(cols_[t]);
  for (auto& vars : row_vars) sort_unique(vars);
  std::vector<std::vector<int>> neighbours(static_cast<std::size_t>(n_));
  for (const auto& vars : row_vars)
    for (const int k : vars)
      neighbours[static_cast<std::size_t>(k)].insert(neighbours[static_cast<std::size_t>(k)].end(), vars.begin(),
                                                     vars.end());
  for (auto& nb : neighbours) sort_unique(nb);

  for (int k = 0; k < n_; ++k)
    for (const int i : neighbours[static_cast<std::size_t>(k)])
      if (i >= k) pattern_.emplace_back(i, k);

  // Greedy distance-2 colouring: k may not share a colour with any neighbour of a neighbour.
  std::vector<int> colour(static_cast<std::size_t>(n_), -1);
  std::vector<int> forbidden_stamp;  // forbidden_stamp[c] == k: colour c is taken near k
  for (int k = 0; k < n_; ++k) {
    const auto& nb = neighbours[static_cast<std::size_t>(k)];
    if (nb.empty()) continue;
    for (const int i : nb)
      for (const int j : neighbours[static_cast<std::size_t>(i)]) {
        const int c = colour[static_cast<std::size_t>(j)];
        if (c >= 0) forbidden_stamp[static_cast<std::size_t>(c)] = k;
      }
    int c = 0;
    while (c < static_cast<int>(forbidden_stamp.size()) && forbidden_stamp[static_cast<std::size_t>(c)] == k) ++c;
    if (c == static_cast<int>(forbidden_stamp.size())) {
      forbidden_stamp.push_back(-1);
      colour_columns_.emplace_back();
      colour_recoveries_.emplace_back();
    }
    colour[static_cast<std::size_t>(k)] = c;
    colour_columns_[static_cast<std::size_t>(c)].push_back(k);
    // Column k of H: every neighbour row i. Entry (max, min); off-diagonal halves weigh 1/2.
    for (const int i : nb) colour_recoveries_[static_cast<std::size_t>(c)].push_back({i, k, -1, i == k ? 1.0 : 0.5});
  }

  perturbed_.assign(static_cast<std::size_t>(n_), 0.0);
  step_.assign(static_cast<std::size_t>(n_), 0.0);
  jacobian_.assign(rows_.size(), 0.0);
  g0_.assign(static_cast<std::size_t>(n_), 0.0);
  g1_.assign(static_cast<std::size_t>(n_), 0.0);
}

void ConstraintCurvature::bind(const GaussNewtonHessian& hessian) {
  for (auto& recoveries : colour_recoveries_)
    for (Recovery& r : recoveries) r.entry = hessian.entry_of(std::max(r.row, r.column), std::min(r.row, r.column));
}

void ConstraintCurvature::gradient(std::span<const double> jacobian, std::span<const double> lambda,
                                   std::vector<double>& g) const {
  std::fill(g.begin(), g.end(), 0.0);
  for (std::size_t t = 0; t < rows_.size(); ++t)
    g[static_cast<std::size_t>(cols_[t])] += jacobian[t] * lambda[static_cast<std::size_t>(rows_[t])];
}

bool ConstraintCurvature::add(ProblemView& view, std::span<const double> x, std::span<const double> lambda,
                              std::span<double> out) {
  if (colour_columns_.empty()) return true;
  if (std::all_of(lambda.begin(), lambda.end(), [](double l) { return l == 0.0; })) return true;
  if (!view.constraint_jacobian_values(jacobian_)) return false;
  gradient(jacobian_, lambda, g0_);

  // Forward-difference step sqrt(machine epsilon) relative to |x_k| (Nocedal & Wright, §8.1).
  const double relative_step = std::sqrt(std::numeric_limits<double>::epsilon());
  std::copy(x.begin(), x.end(), perturbed_.begin());
  bool moved = false;
  for (std::size_t c = 0; c < colour_columns_.size(); ++c) {
    for (const int k : colour_columns_[c]) {
      const auto kk = static_cast<std::size_t>(k);
      step_[kk] = relative_step * std::max(1.0, std::abs(x[kk]));
      perturbed_[kk] = x[kk] + step_[kk];
      step_[kk] = perturbed_[kk] - x[kk];  // the step actually taken, after rounding
    }
    view.set_values(perturbed_);
    moved = true;
    const bool ok = view.constraint_jacobian_values(jacobian_);
    for (const int k : colour_columns_[c]) perturbed_[static_cast<std::size_t>(k)] = x[static_cast<std::size_t>(k)];
    if (!ok) continue;
    gradient(jacobian_, lambda, g1_);
    for (const Recovery& r : colour_recoveries_[c]) {
      if (r.entry < 0) continue;
      const auto row = static_cast<std::size_t>(r.row);
      out[static_cast<std::size_t>(r.entry)] +=
          r.weight * (g1_[row] - g0_[row]) / step_[static_cast<std::size_t>(r.column)];
    }
  }
  if (moved) view.set_values(x);
  return true;
}

}  // namespace hanav::plugins::ipopt_solver
