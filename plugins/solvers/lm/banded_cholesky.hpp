// Cholesky factorisation and solve of a symmetric positive definite band matrix (lower band
// storage). Golub & Van Loan, Matrix Computations, 4th ed., Algorithm 4.3.5 (band Cholesky):
// O(n * bandwidth^2) time, O(n * bandwidth) memory, rows stored contiguously. Used by the `lm` solver, whose normal
// equations are banded because every term reads a few consecutive knots.
//
// Speed: the inner products are a few terms long (at most `bandwidth`), so loop overhead, not
// arithmetic, dominated. The bandwidths a band problem has (4 variables per knot, windows of 1-4
// knots: 3, 7, 11, 15) get their own instantiation with the bandwidth as a compile-time constant and
// fully unrolled inner loops for the rows away from the matrix ends. Every variant subtracts the
// same products in the same order, so all give bit-for-bit the same factor.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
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
  // Row i such that row(i)[j] is element (i, j), for i - bandwidth <= j <= i.
  double* row(int i) { return data_.data() + static_cast<std::ptrdiff_t>(i) * (kd_ + 1) + kd_ - i; }

  // In-place L L^T factorisation; false when the matrix is not positive definite.
  bool factorize() { return factorize(*this, 0.0); }
  // This matrix becomes L with L L^T = source + shift * I (`source`: same size and bandwidth, may be
  // this matrix). The LM solver factorises J^T J + mu I this way without copying J^T J first.
  bool factorize(const BandedMatrix& source, double shift) {
    if (source.n_ != n_ || source.kd_ != kd_) return false;
    switch (kd_) {
      case 3:
        return factorize_impl<3>(source.data_.data(), shift);
      case 7:
        return factorize_impl<7>(source.data_.data(), shift);
      case 11:
        return factorize_impl<11>(source.data_.data(), shift);
      case 15:
        return factorize_impl<15>(source.data_.data(), shift);
      default:
        return factorize_impl<0>(source.data_.data(), shift);
    }
  }

  // Solves L L^T x = b in place.
  void solve(std::vector<double>& b) const {
    switch (kd_) {
      case 3:
        solve_impl<3>(b.data());
        break;
      case 7:
        solve_impl<7>(b.data());
        break;
      case 11:
        solve_impl<11>(b.data());
        break;
      case 15:
        solve_impl<15>(b.data());
        break;
      default:
        solve_impl<0>(b.data());
        break;
    }
  }

 private:
  [[nodiscard]] std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(i) * (kd_ + 1) + static_cast<std::size_t>(j - i + kd_);
  }

  // kFixed > 0: the bandwidth, known at compile time; 0: kd_ at run time. Row r of the storage,
  // s_r = data + r * (kd + 1), holds s_r[m] = element (r, r - kd + m), m = 0..kd.
  template <int kFixed>
  bool factorize_impl(const double* source, double shift) {
    const int kd = kFixed > 0 ? kFixed : kd_;
    const std::ptrdiff_t w = kd + 1;
    double* a = data_.data();
    for (int j = 0; j < n_; ++j) {
      double* row_j = a + j * w;
      const int last = std::min(n_ - 1, j + kd);
      const bool inside = kFixed > 0 && j >= kd && last == j + kd;  // full-length products only
      // L(j, j) = sqrt(A(j, j) - sum_k L(j, k)^2), k = max(0, j - kd) .. j - 1.
      double d = source[j * w + kd] + shift;
      if (inside) {
#pragma GCC unroll 16
        for (int m = 0; m < kFixed; ++m) d -= row_j[m] * row_j[m];
      } else {
        for (int m = std::max(0, kd - j); m < kd; ++m) d -= row_j[m] * row_j[m];
      }
      if (!(d > 0.0) || !std::isfinite(d)) return false;
      const double l = std::sqrt(d);
      row_j[kd] = l;
      // L(i, j) = (A(i, j) - sum_k L(i, k) L(j, k)) / L(j, j) for the rows i = j + t below.
      if (inside) {
#pragma GCC unroll 16
        for (int t = 1; t <= kFixed; ++t) {
          double* row_i = a + (j + t) * w;
          double s = source[(j + t) * w + kd - t];
#pragma GCC unroll 16
          for (int m = 0; m < kFixed - t; ++m) s -= row_i[m] * row_j[m + t];
          row_i[kd - t] = s / l;
        }
      } else {
        for (int t = 1; t <= last - j; ++t) {
          double* row_i = a + (j + t) * w;
          double s = source[(j + t) * w + kd - t];
          for (int m = std::max(0, kd - j - t); m < kd - t; ++m) s -= row_i[m] * row_j[m + t];
          row_i[kd - t] = s / l;
        }
      }
    }
    return true;
  }

  template <int kFixed>
  void solve_impl(double* b) const {
    const int kd = kFixed > 0 ? kFixed : kd_;
    const std::ptrdiff_t w = kd + 1;
    const double* a = data_.data();
    // L y = b: y_i = (b_i - sum_k L(i, k) y_k) / L(i, i), k = max(0, i - kd) .. i - 1.
    for (int i = 0; i < n_; ++i) {
      const double* row_i = a + i * w;
      double s = b[i];
      if (kFixed > 0 && i >= kd) {
#pragma GCC unroll 16
        for (int m = 0; m < kFixed; ++m) s -= row_i[m] * b[i - kd + m];
      } else {
        for (int m = std::max(0, kd - i); m < kd; ++m) s -= row_i[m] * b[i - kd + m];
      }
      b[i] = s / row_i[kd];
    }
    // L^T x = y: x_i = (y_i - sum_k L(k, i) x_k) / L(i, i), k = i + 1 .. min(n - 1, i + kd). Column
    // i of L runs down the storage with stride kd: L(i + t, i) = diagonal_i[t * kd].
    for (int i = n_ - 1; i >= 0; --i) {
      const double* diagonal_i = a + i * w + kd;
      const double* x = b + i;
      double s = x[0];
      const int last = std::min(n_ - 1, i + kd);
      if (kFixed > 0 && last == i + kd) {
#pragma GCC unroll 16
        for (int t = 1; t <= kFixed; ++t) s -= diagonal_i[t * kFixed] * x[t];
      } else {
        for (int t = 1; t <= last - i; ++t) s -= diagonal_i[t * kd] * x[t];
      }
      b[i] = s / diagonal_i[0];
    }
  }

  int n_ = 0;
  int kd_ = 0;
  std::vector<double> data_;
};

}  // namespace hanav::plugins::lm
