// The band problem as a ceres::Problem: what the `ceres` solver builds once per structure version.
//
// Mapping (ProblemView -> Ceres):
//   VariableGroup g            -> one parameter block over values_[g.offset, g.offset + g.size)
//                                 (the model owns this copy; Ceres moves it, `values()` reads it)
//   g.angle_index >= 0         -> a `WrappedAngleManifold` on that block: Plus wraps the angle to
//                                 (-pi, pi], Minus returns the wrapped difference, both Jacobians
//                                 are the identity (the tangent space of R^k x S^1 is R^(k+1))
//   ResidualBlock b            -> one `BlockCostFunction` calling ProblemView::evaluate_block
//
// Ceres refuses (CHECK-fails, i.e. aborts) on a residual block that lists one parameter block
// twice, on zero-sized parameter blocks and on overlapping blocks. `build` therefore validates the
// view first (groups inside the variables, disjoint, covering every variable; block groups and
// residual ranges in range), merges repeated groups of a block into one parameter (their Jacobian
// columns are summed), drops empty groups and residual-free blocks, and keeps blocks that touch no
// variable aside as a constant cost (Ceres has nothing to optimise in them).
#pragma once

#include <ceres/cost_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hanav/solver.hpp"

namespace hanav::plugins::ceres_solver {

// R^size with component `angle_index` on the circle, wrapped to (-pi, pi].
class WrappedAngleManifold final : public ::ceres::Manifold {
 public:
  WrappedAngleManifold(int size, int angle_index) : size_(size), angle_index_(angle_index) {}
  [[nodiscard]] int AmbientSize() const override { return size_; }
  [[nodiscard]] int TangentSize() const override { return size_; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
  [[nodiscard]] int angle_index() const { return angle_index_; }

 private:
  int size_;
  int angle_index_;
};

// One ProblemView residual block. `parameter_of_position[k]` is the Ceres parameter (index into
// the block's unique, non-empty groups) of the block's k-th group, or -1 for an empty group.
// Evaluation is single-threaded (num_threads 1), so the scratch buffers may be members.
class BlockCostFunction final : public ::ceres::CostFunction {
 public:
  BlockCostFunction(ProblemView* const* view, int block, int residual_count, std::vector<int> position_sizes,
                    std::vector<int> parameter_of_position, const std::vector<int>& parameter_sizes);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  ProblemView* const* view_;  // the model's current view (the same structure may come from a new object)
  int block_;
  std::vector<int> position_sizes_;
  std::vector<int> position_columns_;  // first column of each position in the view's block Jacobian
  std::vector<int> parameter_of_position_;
  int total_columns_ = 0;
  mutable std::vector<const double*> group_values_;
  mutable std::vector<double> block_jacobian_;  // residual_count x total_columns_, row-major
};

class CeresModel {
 public:
  CeresModel();
  ~CeresModel();
  CeresModel(const CeresModel&) = delete;
  CeresModel& operator=(const CeresModel&) = delete;

  // Validates `view` and builds the problem for its current structure. False with the reason in
  // `why` when the view breaks the ProblemView contract (the solver reports kInvalidProblem).
  bool build(ProblemView& view, std::string& why);
  // True when the cached problem was built from this view at its current structure version.
  [[nodiscard]] bool built_for(const ProblemView& view) const;

  // Copies the view's values into the parameter blocks; the view is the one evaluated from now on.
  void load(ProblemView& view);
  [[nodiscard]] std::span<const double> values() const { return values_; }
  ::ceres::Problem& problem() { return *problem_; }
  // Sum of squared residuals of the blocks that touch no variable (NaN when one fails).
  double constant_cost();

 private:
  ProblemView* view_ = nullptr;
  std::uint64_t version_ = 0;
  bool built_ = false;
  int num_variables_ = 0;
  int num_residuals_ = 0;
  int num_blocks_ = 0;

  std::vector<double> values_;
  std::vector<int> constant_blocks_;
  std::vector<double> constant_residuals_;
  std::vector<const double*> constant_group_values_;
  std::vector<std::unique_ptr<WrappedAngleManifold>> manifolds_;
  std::vector<std::unique_ptr<BlockCostFunction>> cost_functions_;
  std::unique_ptr<::ceres::Problem> problem_;  // declared last: destroyed before what it points to
};

}  // namespace hanav::plugins::ceres_solver
