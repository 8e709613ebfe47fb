// A hanav::ProblemView as an Ipopt::TNLP:
//
//   min_x  f(x) = sum_i r_i(x)^2        gradient  2 J^T r       (J, r from the view)
//   s.t.   g_lower <= g(x) <= g_upper   (the view's constraints, if any)
//          x_lower <= x <= x_upper      (the view's bounds, if it has them)
//
// Hessian of the Lagrangian (`gauss_newton`): obj_factor * 2 J^T J + sum_i lambda_i nabla^2 g_i.
// The ProblemView has no second derivatives: the residuals' own curvature is left out (the
// Gauss-Newton approximation, exact for linear residuals), and the constraints' curvature is
// estimated by coloured forward differences of the constraint Jacobian (constraint_curvature.hpp)
// unless `constraint_curvature` is off. With `limited_memory` Ipopt builds an L-BFGS model of the
// whole Lagrangian instead.
//
// Evaluation: Ipopt passes x with every call and says whether it changed (`new_x`); the adapter
// then writes x into the view (`set_values`) and evaluates r and J lazily, at most once per x.
// Angles are plain variables to Ipopt; the solver wraps them at the end. Structures (Jacobian
// triplets, the Hessian's sparsity) are rebuilt only when the view's structure version changes.
#pragma once

#include <IpTNLP.hpp>
#include <chrono>
#include <cstdint>
#include <vector>

#include "constraint_curvature.hpp"
#include "gauss_newton_hessian.hpp"
#include "hanav/solver.hpp"

namespace hanav::plugins::ipopt_solver {

class ProblemNlp final : public Ipopt::TNLP {
 public:
  using Index = Ipopt::Index;
  using Number = Ipopt::Number;

  // Cold when the structure changed (allocates), else cheap. False when the view's Jacobian
  // structure names rows or columns outside its dimensions.
  bool prepare(ProblemView& view, bool exact_hessian, bool constraint_curvature);
  // Levenberg damping of the Gauss-Newton Hessian: mu = `damping` * max diag(2 J^T J) *
  // min(1, |grad f|_inf) is added to every diagonal entry (0: none); it fades out near a
  // stationary point, so the fast local convergence stays. Takes effect from the next eval_h.
  void set_damping(double damping) { damping_ = damping; }
  // True when the last `prepare` rebuilt the structures (a new view or structure version).
  [[nodiscard]] bool structure_changed() const { return structure_changed_; }
  // Per solve: the wall-clock deadline checked after every iteration.
  void start(std::chrono::steady_clock::time_point deadline);

  // What the last OptimizeTNLP left (valid when `finalized()`).
  [[nodiscard]] bool finalized() const { return finalized_; }
  [[nodiscard]] const std::vector<double>& final_values() const { return final_x_; }
  [[nodiscard]] double final_objective() const { return final_objective_; }
  [[nodiscard]] double max_constraint_violation() const { return max_violation_; }
  [[nodiscard]] int iterations() const { return iterations_; }
  [[nodiscard]] bool stopped_at_deadline() const { return deadline_hit_; }
  // Sum r^2 at the view's current values, or NaN.
  double cost_at_view_values();

  // Ipopt::TNLP
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override;
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                          bool init_lambda, Number* lambda) override;
  bool eval_f(Index n, const Number* x, bool new_x, Number& obj_value) override;
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) override;
  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override;
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele_jac, Index* iRow, Index* jCol,
                  Number* values) override;
  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m, const Number* lambda, bool new_lambda,
              Index nele_hess, Index* iRow, Index* jCol, Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L, const Number* z_U,
                         Index m, const Number* g, const Number* lambda, Number obj_value,
                         const Ipopt::IpoptData* ip_data, Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value, Number inf_pr, Number inf_du,
                             Number mu, Number d_norm, Number regularization_size, Number alpha_du, Number alpha_pr,
                             Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  void take(const Number* x, bool new_x);
  bool ensure_residuals();
  bool ensure_jacobian();
  // grad f = 2 J^T r into `out` (n values), from the current residuals and Jacobian.
  void gradient(Number* out) const;

  ProblemView* view_ = nullptr;
  std::uint64_t version_ = 0;
  bool structured_ = false;
  bool structure_changed_ = true;
  bool exact_hessian_ = true;
  bool constraint_curvature_ = true;
  int n_ = 0;
  int m_ = 0;
  int constraints_ = 0;

  std::vector<int> jac_rows_, jac_cols_, con_rows_, con_cols_;
  std::vector<double> jac_values_, residuals_;
  GaussNewtonHessian hessian_;
  ConstraintCurvature curvature_;
  std::vector<int> diagonal_;  // entry of (i, i) in hessian_ for every variable i
  std::vector<double> gradient_;  // scratch for the damping
  double damping_ = 0.0;
  bool residuals_valid_ = false;
  bool jacobian_valid_ = false;

  std::vector<double> g_lower_, g_upper_;
  std::chrono::steady_clock::time_point deadline_{};
  bool deadline_hit_ = false;
  int iterations_ = 0;
  bool finalized_ = false;
  std::vector<double> final_x_;
  double final_objective_ = 0.0;
  double max_violation_ = 0.0;
};

}  // namespace hanav::plugins::ipopt_solver
