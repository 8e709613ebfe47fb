// The Gauss-Newton Hessian H = 2 J^T J of f = sum r^2, in the lower-triangular triplet form Ipopt
// asks for (TNLP::eval_h), from a Jacobian J given as triplets.
//
// Structure once, values often: `build` (cold, allocates) lists, for every Jacobian row, the
// products of its entries that land in H's lower triangle and the H entry each one goes to;
// `values` (hot, no allocation) then is one pass over that list:
//   H_ij += factor * J[a] * J[b]   for the entries a, b of one row with columns i >= j.
// Triplets may repeat a (row, column); they are summed, as a triplet matrix means. Then for two
// distinct entries a != b of one row in the same column i, H_ii gets J[a] J[b] from both orders,
// hence factor 2; an entry with itself contributes once (factor 1).
//
// `extra` lower-triangle entries (i >= j) may be added to the structure with no product (for the
// constraint curvature, constraint_curvature.hpp); `values` leaves them 0 and `entry_of` finds them.
//
//   GaussNewtonHessian h;
//   h.build(num_variables, rows, cols);       // once per structure version
//   h.values(jacobian_values, 2.0 * obj_factor, out);  // every eval_h
#pragma once

#include <span>
#include <utility>
#include <vector>

namespace hanav::plugins::ipopt_solver {

class GaussNewtonHessian {
 public:
  // `rows[k]`, `cols[k]`: the k-th Jacobian triplet. Columns must lie in [0, num_variables).
  void build(int num_variables, std::span<const int> rows, std::span<const int> cols,
             std::span<const std::pair<int, int>> extra = {});

  [[nodiscard]] int nonzeros() const { return static_cast<int>(rows_.size()); }
  // H's lower-triangle structure: rows()[e] >= cols()[e].
  [[nodiscard]] std::span<const int> rows() const { return rows_; }
  [[nodiscard]] std::span<const int> cols() const { return cols_; }
  // out[e] = scale * (J^T J)[rows()[e], cols()[e]] for the Jacobian values `jacobian` (triplet order).
  void values(std::span<const double> jacobian, double scale, std::span<double> out) const;
  // The index of entry (i, j), i >= j, in rows()/cols(), or -1 when it is not in the structure.
  [[nodiscard]] int entry_of(int i, int j) const;

 private:
  struct Product {
    int a = 0;  // Jacobian triplet indices
    int b = 0;
    int entry = 0;  // index into rows_/cols_
    double factor = 1.0;
  };
  std::vector<Product> products_;
  std::vector<int> rows_, cols_;
  std::vector<long long> keys_;  // i * num_variables + j per entry, ascending
  long long num_variables_ = 0;
};

}  // namespace hanav::plugins::ipopt_solver
