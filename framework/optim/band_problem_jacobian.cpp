// BandProblem, the Jacobian scatter and the block view (band_problem.hpp): the term's per-window
// Jacobians written into the triplets of the structure, for residuals and for constraints, and the
// blocks of solvers that own their parameters (Ceres).
#include "framework/optim/band_problem.hpp"

#include <algorithm>
#include <limits>

namespace hanav::framework::optim {

void BandProblem::jacobian_structure(std::span<int> rows, std::span<int> cols) const {
  std::copy(jac_rows_.begin(), jac_rows_.end(), rows.begin());
  std::copy(jac_cols_.begin(), jac_cols_.end(), cols.begin());
}

bool BandProblem::jacobian_values_unshielded(std::span<double> values) {
  jacobian_residuals_id_ = 0;
  if (!fill_jacobian(0, residual_blocks_, values)) return false;
  jacobian_residuals_id_ = values_id_;  // residuals() may take them from here
  return true;
}

// Jacobian entries of blocks [first, last) in the triplet order of the structure.
bool BandProblem::fill_jacobian(int first, int last, std::span<double> values) {
  for (int i = first; i < last; ++i) {
    const Block& b = blocks_[static_cast<std::size_t>(i)];
    // Residual blocks keep their residuals for residuals(); constraint blocks drop them.
    double* r = b.constraint ? scratch_res_.data() : jacobian_residuals_.data() + b.row;
    if (b.in_place) {
      // Every knot variable free and in column order: the term's row-major block is the triplet order.
      if (!evaluate(b, x_.data(), {}, r, values.data() + b.jac_offset)) return false;
      continue;
    }
    double* full = scratch_jac_.data();
    if (!evaluate(b, x_.data(), {}, r, full)) return false;
    const std::vector<int>& source = b.constraint ? con_source_ : jac_source_;
    const int begin = b.jac_offset;
    const int end = begin + b.rows * b.free_variables;
    for (int e = begin; e < end; ++e) values[static_cast<std::size_t>(e)] = full[source[static_cast<std::size_t>(e)]];
  }
  return true;
}

int BandProblem::num_blocks() const { return residual_blocks_; }

ResidualBlock BandProblem::block(int index) const {
  const Block& b = blocks_[static_cast<std::size_t>(index)];
  return {b.row, b.rows, std::span<const int>(b.groups, static_cast<std::size_t>(b.group_count))};
}

bool BandProblem::evaluate_block_unshielded(int index, std::span<const double* const> group_values, double* residuals,
                                 double* jacobian) {
  const Block& b = blocks_[static_cast<std::size_t>(index)];
  double* full = jacobian != nullptr ? scratch_jac_.data() : nullptr;
  if (!evaluate(b, x_.data(), group_values, residuals, full)) return false;
  if (jacobian == nullptr) return true;
  int total = 0;
  for (int g = 0; g < b.group_count; ++g) total += groups_[static_cast<std::size_t>(b.groups[g])].size;
  const int columns = 4 * b.knots;
  for (int r = 0; r < b.rows; ++r) {
    int col = 0;
    for (int k = 0; k < b.knots; ++k)
      for (int c = 0; c < 4; ++c)
        if (b.var[4 * k + c] >= 0) jacobian[r * total + col++] = full[r * columns + 4 * k + c];
  }
  return true;
}

void BandProblem::constraint_bounds(std::span<double> lower, std::span<double> upper) const {
  // evaluate_constraints gives g(x) <= 0 (term.hpp).
  std::fill(lower.begin(), lower.end(), -std::numeric_limits<double>::infinity());
  std::fill(upper.begin(), upper.end(), 0.0);
}


void BandProblem::constraint_jacobian_structure(std::span<int> rows, std::span<int> cols) const {
  std::copy(con_rows_.begin(), con_rows_.end(), rows.begin());
  std::copy(con_cols_.begin(), con_cols_.end(), cols.begin());
}

bool BandProblem::constraint_jacobian_values_unshielded(std::span<double> values) {
  return fill_jacobian(residual_blocks_, static_cast<int>(blocks_.size()), values);
}


}  // namespace hanav::framework::optim
