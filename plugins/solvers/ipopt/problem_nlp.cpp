#include "problem_nlp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace hanav::plugins::ipopt_solver {

namespace {

// Ipopt treats a bound beyond +-1e19 as absent (options nlp_lower/upper_bound_inf).
constexpr double kIpoptInfinity = 1e19;

double ipopt_bound(double v) { return std::clamp(v, -kIpoptInfinity, kIpoptInfinity); }

bool in_range(std::span<const int> indices, int size) {
  return std::all_of(indices.begin(), indices.end(), [size](int i) { return i >= 0 && i < size; });
}

}  // namespace

bool ProblemNlp::prepare(ProblemView& view, bool exact_hessian, bool constraint_curvature) {
  const bool same = structured_ && view_ == &view && version_ == view.structure_version() &&
                    n_ == view.num_variables() && m_ == view.num_residuals() &&
                    constraints_ == view.num_constraints() && exact_hessian_ == exact_hessian &&
                    constraint_curvature_ == constraint_curvature;
  view_ = &view;
  structure_changed_ = !same;
  if (same) return true;
  structured_ = false;
  exact_hessian_ = exact_hessian;
  constraint_curvature_ = constraint_curvature;
  n_ = view.num_variables();
  m_ = view.num_residuals();
  constraints_ = std::max(0, view.num_constraints());
  version_ = view.structure_version();

  const auto nnz = static_cast<std::size_t>(std::max(0, view.jacobian_nonzeros()));
  jac_rows_.resize(nnz);
  jac_cols_.resize(nnz);
  jac_values_.resize(nnz);
  residuals_.resize(static_cast<std::size_t>(std::max(0, m_)));
  view.jacobian_structure(jac_rows_, jac_cols_);
  if (!in_range(jac_rows_, m_) || !in_range(jac_cols_, n_)) return false;

  const auto con_nnz = static_cast<std::size_t>(std::max(0, view.constraint_jacobian_nonzeros()));
  con_rows_.resize(con_nnz);
  con_cols_.resize(con_nnz);
  if (constraints_ > 0) {
    view.constraint_jacobian_structure(con_rows_, con_cols_);
    if (!in_range(con_rows_, constraints_) || !in_range(con_cols_, n_)) return false;
  }
  g_lower_.resize(static_cast<std::size_t>(constraints_));
  g_upper_.resize(static_cast<std::size_t>(constraints_));
  final_x_.resize(static_cast<std::size_t>(n_));

  if (exact_hessian_) {
    // The diagonal is always in the structure (for the damping), even for a variable no residual reads.
    std::vector<std::pair<int, int>> extra;
    if (constraint_curvature_ && constraints_ > 0) {
      curvature_.build(n_, constraints_, con_rows_, con_cols_);
      extra.assign(curvature_.pattern().begin(), curvature_.pattern().end());
    } else {
      curvature_.build(n_, 0, {}, {});
    }
    for (int i = 0; i < n_; ++i) extra.emplace_back(i, i);
    hessian_.build(n_, jac_rows_, jac_cols_, extra);
    if (constraint_curvature_ && constraints_ > 0) curvature_.bind(hessian_);
    diagonal_.resize(static_cast<std::size_t>(n_));
    gradient_.assign(static_cast<std::size_t>(n_), 0.0);
    for (int i = 0; i < n_; ++i) diagonal_[static_cast<std::size_t>(i)] = hessian_.entry_of(i, i);
  }
  structured_ = true;
  return true;
}

void ProblemNlp::start(std::chrono::steady_clock::time_point deadline) {
  deadline_ = deadline;
  deadline_hit_ = false;
  iterations_ = 0;
  finalized_ = false;
  final_objective_ = std::numeric_limits<double>::quiet_NaN();
  max_violation_ = 0.0;
  residuals_valid_ = false;
  jacobian_valid_ = false;
}

double ProblemNlp::cost_at_view_values() {
  residuals_valid_ = false;
  jacobian_valid_ = false;
  if (!ensure_residuals()) return std::numeric_limits<double>::quiet_NaN();
  double cost = 0.0;
  for (const double r : residuals_) cost += r * r;
  return cost;
}

void ProblemNlp::take(const Number* x, bool new_x) {
  if (!new_x) return;
  view_->set_values(std::span<const double>(x, static_cast<std::size_t>(n_)));
  residuals_valid_ = false;
  jacobian_valid_ = false;
}

bool ProblemNlp::ensure_residuals() {
  if (residuals_valid_) return true;
  if (!view_->residuals(residuals_)) return false;
  residuals_valid_ = std::all_of(residuals_.begin(), residuals_.end(), [](double r) { return std::isfinite(r); });
  return residuals_valid_;
}

bool ProblemNlp::ensure_jacobian() {
  if (jacobian_valid_) return true;
  if (!view_->jacobian_values(jac_values_)) return false;
  jacobian_valid_ = std::all_of(jac_values_.begin(), jac_values_.end(), [](double v) { return std::isfinite(v); });
  return jacobian_valid_;
}

bool ProblemNlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = n_;
  m = constraints_;
  nnz_jac_g = constraints_ > 0 ? static_cast<Index>(con_rows_.size()) : 0;
  nnz_h_lag = exact_hessian_ ? hessian_.nonzeros() : 0;
  index_style = C_STYLE;
  return true;
}

bool ProblemNlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) {
  std::fill(x_l, x_l + n, -kIpoptInfinity);
  std::fill(x_u, x_u + n, kIpoptInfinity);
  if (view_->has_bounds()) {
    view_->bounds(std::span<double>(x_l, static_cast<std::size_t>(n)),
                  std::span<double>(x_u, static_cast<std::size_t>(n)));
    std::transform(x_l, x_l + n, x_l, ipopt_bound);
    std::transform(x_u, x_u + n, x_u, ipopt_bound);
  }
  if (m > 0) {
    view_->constraint_bounds(g_lower_, g_upper_);
    std::transform(g_lower_.begin(), g_lower_.end(), g_l, ipopt_bound);
    std::transform(g_upper_.begin(), g_upper_.end(), g_u, ipopt_bound);
  }
  return true;
}

bool ProblemNlp::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* /*z_L*/, Number* /*z_U*/,
                                    Index /*m*/, bool init_lambda, Number* /*lambda*/) {
  if (init_z || init_lambda) return false;  // no multipliers to warm-start from
  if (init_x) {
    const std::span<const double> v = view_->values();
    std::copy_n(v.begin(), n, x);
  }
  return true;
}

bool ProblemNlp::eval_f(Index /*n*/, const Number* x, bool new_x, Number& obj_value) {
  take(x, new_x);
  if (!ensure_residuals()) return false;
  double f = 0.0;
  for (const double r : residuals_) f += r * r;
  obj_value = f;
  return true;
}

bool ProblemNlp::eval_grad_f(Index /*n*/, const Number* x, bool new_x, Number* grad_f) {
  take(x, new_x);
  if (!ensure_residuals() || !ensure_jacobian()) return false;
  gradient(grad_f);
  return true;
}

void ProblemNlp::gradient(Number* out) const {
  std::fill(out, out + n_, 0.0);
  for (std::size_t k = 0; k < jac_values_.size(); ++k)
    out[jac_cols_[k]] += 2.0 * jac_values_[k] * residuals_[static_cast<std::size_t>(jac_rows_[k])];
}

bool ProblemNlp::eval_g(Index /*n*/, const Number* x, bool new_x, Index m, Number* g) {
  take(x, new_x);
  if (m == 0) return true;
  const std::span<double> out(g, static_cast<std::size_t>(m));
  if (!view_->constraints(out)) return false;
  return std::all_of(out.begin(), out.end(), [](double v) { return std::isfinite(v); });
}

bool ProblemNlp::eval_jac_g(Index /*n*/, const Number* x, bool new_x, Index /*m*/, Index nele_jac, Index* iRow,
                            Index* jCol, Number* values) {
  if (values == nullptr) {
    std::copy(con_rows_.begin(), con_rows_.end(), iRow);
    std::copy(con_cols_.begin(), con_cols_.end(), jCol);
    return true;
  }
  take(x, new_x);
  if (nele_jac == 0) return true;
  const std::span<double> out(values, static_cast<std::size_t>(nele_jac));
  if (!view_->constraint_jacobian_values(out)) return false;
  return std::all_of(out.begin(), out.end(), [](double v) { return std::isfinite(v); });
}

bool ProblemNlp::eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m, const Number* lambda,
                        bool /*new_lambda*/, Index nele_hess, Index* iRow, Index* jCol, Number* values) {
  if (!exact_hessian_) return false;
  if (values == nullptr) {
    std::copy(hessian_.rows().begin(), hessian_.rows().end(), iRow);
    std::copy(hessian_.cols().begin(), hessian_.cols().end(), jCol);
    return true;
  }
  take(x, new_x);
  if (!ensure_jacobian()) return false;
  // f = sum r^2: Gauss-Newton Hessian 2 J^T J, then the constraints' curvature (see the header).
  const std::span<double> out(values, static_cast<std::size_t>(nele_hess));
  hessian_.values(jac_values_, 2.0 * obj_factor, out);
  if (damping_ > 0.0 && ensure_residuals()) {
    // Levenberg (1944): H + mu I keeps the step short where J^T J is nearly singular (inactive
    // hinge penalties leave whole directions with almost no curvature; the undamped Gauss-Newton
    // step is then metres long and Ipopt's line search backtracks it to nothing, issue #15). The
    // gradient factor makes mu vanish at a stationary point, after Fan & Yuan (2005), who let the
    // Levenberg-Marquardt parameter follow the size of the residual.
    double max_diagonal = 0.0;
    for (const int e : diagonal_) max_diagonal = std::max(max_diagonal, out[static_cast<std::size_t>(e)]);
    gradient(gradient_.data());
    double gradient_norm = 0.0;
    for (const double g : gradient_) gradient_norm = std::max(gradient_norm, std::abs(g));
    const double mu = damping_ * max_diagonal * std::min(1.0, gradient_norm);
    for (const int e : diagonal_) out[static_cast<std::size_t>(e)] += mu;
  }
  if (m == 0 || lambda == nullptr) return true;
  return curvature_.add(*view_, std::span<const double>(x, static_cast<std::size_t>(n)),
                        std::span<const double>(lambda, static_cast<std::size_t>(m)), out);
}

void ProblemNlp::finalize_solution(Ipopt::SolverReturn /*status*/, Index n, const Number* x, const Number* /*z_L*/,
                                   const Number* /*z_U*/, Index m, const Number* g, const Number* /*lambda*/,
                                   Number obj_value, const Ipopt::IpoptData* /*ip_data*/,
                                   Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) {
  finalized_ = true;
  std::copy_n(x, n, final_x_.begin());
  final_objective_ = obj_value;
  max_violation_ = 0.0;
  for (Index i = 0; i < m; ++i) {
    const auto k = static_cast<std::size_t>(i);
    max_violation_ = std::max({max_violation_, g_lower_[k] - g[i], g[i] - g_upper_[k]});
  }
}

bool ProblemNlp::intermediate_callback(Ipopt::AlgorithmMode /*mode*/, Index iter, Number /*obj_value*/,
                                       Number /*inf_pr*/, Number /*inf_du*/, Number /*mu*/, Number /*d_norm*/,
                                       Number /*regularization_size*/, Number /*alpha_du*/, Number /*alpha_pr*/,
                                       Index /*ls_trials*/, const Ipopt::IpoptData* /*ip_data*/,
                                       Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) {
  iterations_ = iter;
  // max_cpu_time counts CPU time only; the deadline is wall-clock time.
  if (std::chrono::steady_clock::now() >= deadline_) {
    deadline_hit_ = true;
    return false;
  }
  return true;
}

}  // namespace hanav::plugins::ipopt_solver
