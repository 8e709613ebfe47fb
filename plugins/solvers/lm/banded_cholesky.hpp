// Cholesky factorisation and solve of a symmetric positive definite band matrix (lower band
// storage). Golub & Van Loan, Matrix Computations, 4th ed., Algorithm 4.3.5 (band Cholesky):
// O(n * bandwidth^2) time, O(n * bandwidth) memory. Used by the `lm` solver, whose normal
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
  // Element (i, j) with j <= i <= j + bandwidth.
  double& at(int i, int j) { return data_[static_cast<std::size_t>(j) * (kd_ + 1) + (i - j)]; }
  [[nodiscard]] double at(int i, int j) const { return data_[static_cast<std::size_t>(j) * (kd_ + 1) + (i - j)]; }

  // In-place L L^T factorisation; false when the matrix is not positive definite.
  bool factorize() {
    for (int j = 0; j < n_; ++j) {
      const int first = std::max(0, j - kd_);
      double d = at(j, j);
      for (int k = first; k < j; ++k) d -= at(j, k) * at(j, k);
      if (!(d > 0.0) || !std::isfinite(d)) return false;
      const double l = std::sqrt(d);
      at(j, j) = l;
      const int last = std::min(n_ - 1, j + kd_);
      for (int i = j + 1; i <= last; ++i) {
        double s = at(i, j);
        for (int k = std::max(first, i - kd_); k < j; ++k) s -= at(i, k) * at(j, k);
        at(i, j) = s / l;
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
  int n_ = 0;
  int kd_ = 0;
  std::vector<double> data_;
};

}  // namespace hanav::plugins::lm
