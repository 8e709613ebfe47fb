// Cholesky factorisation and solve of a symmetric positive definite band matrix (lower band
// storage). Golub & Van Loan, Matrix Computations, 4th ed., Algorithm 4.3.5 (band Cholesky):
// O(n * bandwidth^2) time, O(n * bandwidth) memory, rows stored contiguously. Used by the `lm` solver, whose normal
// equations are banded because every term reads a few consecutive knots.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace hanav::plugins::lm {

class BandedMatrix {
 public:
  void resize(int n, int bandwidth) {
    n_ = n;
    kd_ = bandwidth;
    data_.assign(static_cast<std::size_t>(n) * (bandwidth + 1), 0.0);
  }
  void zero() { std::fill(data_.begin(), data_.end(), 0.0); }
  [[nodiscard]] int size() const { return n_; }
  [[nodiscard]] int bandwidth() const { return kd_; }
  // Element (i, j) with i - bandwidth <= j <= i. Rows are stored contiguously (row i holds columns
  // i - bandwidth .. i), so the dot products of the factorisation run over contiguous memory.
  double& at(int i, int j) { return data_[index(i, j)]; }
  [[nodiscard]] double at(int i, int j) const { return data_[index(i, j)]; }

  // In-place L L^T factorisation; false when the matrix is not positive definite.
  bool factorize() {
    const int w = kd_ + 1;
    double* a = data_.data();
    for (int j = 0; j < n_; ++j) {
      const int first = std::max(0, j - kd_);
      const double* row_j = a + static_cast<std::size_t>(j) * w + kd_ - j;  // row_j[k] = L(j, k)
      double d = row_j[j];
      for (int k = first; k < j; ++k) d -= row_j[k] * row_j[k];
      if (!(d > 0.0) || !std::isfinite(d)) return false;
      const double l = std::sqrt(d);
      a[static_cast<std::size_t>(j) * w + kd_] = l;
      const int last = std::min(n_ - 1, j + kd_);
      for (int i = j + 1; i <= last; ++i) {
        double* row_i = a + static_cast<std::size_t>(i) * w + kd_ - i;
        double s = row_i[j];
        for (int k = std::max(first, i - kd_); k < j; ++k) s -= row_i[k] * row_j[k];
        row_i[j] = s / l;
      }
    }
    return true;
  }

  // Solves L L^T x = b in place.
  void solve(std::vector<double>& b) const {
    for (int i = 0; i < n_; ++i) {
      double s = b[static_cast<std::size_t>(i)];
      for (int k = std::max(0, i - kd_); k < i; ++k) s -= at(i, k) * b[static_cast<std::size_t>(k)];
      b[static_cast<std::size_t>(i)] = s / at(i, i);
    }
    for (int i = n_ - 1; i >= 0; --i) {
      double s = b[static_cast<std::size_t>(i)];
      for (int k = i + 1; k <= std::min(n_ - 1, i + kd_); ++k) s -= at(k, i) * b[static_cast<std::size_t>(k)];
      b[static_cast<std::size_t>(i)] = s / at(i, i);
    }
  }

 private:
  [[nodiscard]] std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(i) * (kd_ + 1) + static_cast<std::size_t>(j - i + kd_);
  }
  int n_ = 0;
  int kd_ = 0;
  std::vector<double> data_;
};

}  // namespace hanav::plugins::lm
