// Cholesky factorisation and solve of a symmetric positive definite band matrix (lower band
// storage). Golub & Van Loan, Matrix Computations, 4th ed., Algorithm 4.3.5 (band Cholesky):
// O(n * bandwidth^2) time, O(n * bandwidth) memory, rows stored contiguously. Used by the `lm` solver, whose normal
// equations are banded because every term reads a few consecutive knots.
//
// Speed: the factorisation runs in right-looking order (independent updates; see factorize_impl),
// and the solves' inner products are a few terms long (at most `bandwidth`), so loop overhead, not
// arithmetic, dominated. The bandwidths a band problem has (4 variables per knot, windows of 1-4
// knots: 3, 7, 11, 15) get their own instantiation with the bandwidth as a compile-time constant and
// fully unrolled inner loops for the rows away from the matrix ends (and so do the widths of joint
// robot-and-human problems; see Widths). Every variant subtracts the
// same products in the same order, so all give bit-for-bit the same factor.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

namespace hanav::plugins::lm {

class BandedMatrix {
 public:
  void resize(int n, int bandwidth) {
    n_ = n;
    kd_ = bandwidth;
    data_.assign(static_cast<std::size_t>(n) * (bandwidth + 1), 0.0);
    reach_.assign(static_cast<std::size_t>(n), bandwidth);
  }
  void zero() { std::fill(data_.begin(), data_.end(), 0.0); }
  // Optional envelope: row i has no non-zero left of column first_column[i] (then neither has its
  // factor). The factorisation skips what lies outside, with the same result bit for bit; joint
  // problems need it: their bandwidth is set by the slices that hold human knots, most of a long
  // robot band has none (issue #8). Empty: the full band. Call after resize().
  void set_envelope(std::span<const int> first_column) {
    reach_.assign(static_cast<std::size_t>(n_), kd_);
    if (first_column.size() != static_cast<std::size_t>(n_)) return;
    // Made non-decreasing from the right (only widens it), so the rows reaching back to column j
    // are the rows j + 1 .. j + reach_[j].
    std::vector<int> first(first_column.begin(), first_column.end());
    for (int i = n_ - 2; i >= 0; --i) first[static_cast<std::size_t>(i)] = std::min(first[static_cast<std::size_t>(i)], first[static_cast<std::size_t>(i) + 1]);
    int last = 0;
    for (int j = 0; j < n_; ++j) {
      while (last + 1 < n_ && first[static_cast<std::size_t>(last) + 1] <= j) ++last;
      reach_[static_cast<std::size_t>(j)] = std::clamp(last - j, 0, kd_);
    }
  }
  [[nodiscard]] int size() const { return n_; }
  [[nodiscard]] int bandwidth() const { return kd_; }
  // Element (i, j) with i - bandwidth <= j <= i. Rows are stored contiguously (row i holds columns
  // i - bandwidth .. i), so the dot products of the factorisation run over contiguous memory.
  double& at(int i, int j) { return data_[index(i, j)]; }
  [[nodiscard]] double at(int i, int j) const { return data_[index(i, j)]; }
  // Row i such that row(i)[j] is element (i, j), for i - bandwidth <= j <= i.
  double* row(int i) { return data_.data() + static_cast<std::ptrdiff_t>(i) * (kd_ + 1) + kd_ - i; }

  // In-place L L^T factorisation; false when the matrix is not positive definite (the matrix is then
  // partly overwritten).
  bool factorize() { return factorize(*this, 0.0); }
  // This matrix becomes L with L L^T = source + shift * I (`source`: same size and bandwidth, may be
  // this matrix; it is copied first otherwise). The LM solver factorises J^T J + mu I this way.
  bool factorize(const BandedMatrix& source, double shift) {
    if (source.n_ != n_ || source.kd_ != kd_) return false;
    bool ok = false;
    with_width([&](auto width) { ok = factorize_impl<decltype(width)::value>(source.data_.data(), shift); });
    return ok;
  }

  // Solves L L^T x = b in place.
  void solve(std::vector<double>& b) const {
    with_width([&](auto width) { solve_impl<decltype(width)::value>(b.data()); });
  }

 private:
  typedef double Pair __attribute__((vector_size(16)));  // GCC / Clang vector extension
  // The bandwidths band problems have, each with its own unrolled instantiation: windows of 1-4
  // knots over one band (3, 7, 11, 15), and joint problems ordered by time slice, with slices of
  // 4 (1 + k) variables for k human bands (issue #8): 2-knot robot-human windows span 8 k + 7
  // columns, 3-knot windows 8 k + 11 (k = 1..5). Any other width takes the run-time loop.
  using Widths = std::integer_sequence<int, 3, 7, 11, 15, 19, 23, 27, 31, 35, 39, 43, 47, 51>;
  template <class F>
  void with_width(F&& f) const {
    const auto pick = [&]<int... kWidths>(std::integer_sequence<int, kWidths...>) {
      return ((kd_ == kWidths ? (f(std::integral_constant<int, kWidths>{}), true) : false) || ...);
    };
    if (!pick(Widths{})) f(std::integral_constant<int, 0>{});
  }

  [[nodiscard]] std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(i) * (kd_ + 1) + static_cast<std::size_t>(j - i + kd_);
  }

  // kFixed > 0: the bandwidth, known at compile time; 0: kd_ at run time. Row r of the storage,
  // s_r = data + r * (kd + 1), holds s_r[m] = element (r, r - kd + m), m = 0..kd.
  //
  // Right-looking (outer-product) order: once column j is final, its kd entries below the diagonal
  // update the trailing triangle, A(j + t, j + u) -= L(j + t, j) L(j + u, j) for 1 <= u <= t. Every
  // element receives the same subtractions, of the same products, in the same (ascending column)
  // order as the left-looking dot products of Golub & Van Loan's Algorithm 4.3.5, so the factor is
  // bit for bit the same; but the updates of one step are independent of each other, where the dot
  // products were one dependent chain each (latency-bound: the joint robot-and-human problems of
  // issue #8 have bandwidths of 19-51 and spent half their time there).
  template <int kFixed>
  bool factorize_impl(const double* source, double shift) {
    const int kd = kFixed > 0 ? kFixed : kd_;
    const std::ptrdiff_t w = kd + 1;
    double* a = data_.data();
    if (a != source) std::copy(source, source + static_cast<std::ptrdiff_t>(n_) * w, a);
    if (shift != 0.0)
      for (int j = 0; j < n_; ++j) a[j * w + kd] += shift;
    column_.resize(static_cast<std::size_t>(kd) + 1);
    double* __restrict c = column_.data();  // c[t] = L(j + t, j)
    for (int j = 0; j < n_; ++j) {
      double* row_j = a + j * w;
      const double d = row_j[kd];
      if (!(d > 0.0) || !std::isfinite(d)) return false;
      const double l = std::sqrt(d);
      row_j[kd] = l;
      const int below = std::min(reach_[static_cast<std::size_t>(j)], n_ - 1 - j);
      for (int t = 1; t <= below; ++t) {
        double& entry = a[(j + t) * w + kd - t];
        entry /= l;
        c[t] = entry;
      }
      for (int t = 1; t <= below; ++t) {
        double* __restrict row = a + (j + t) * w + kd - t;  // row[u] = element (j + t, j + u)
        const double ct = c[t];
        // Two elements per instruction (SSE2, part of every x86-64): the same multiply and subtract
        // per element as the scalar loop, so the same bits.
        int u = 1;
        const Pair ct2 = {ct, ct};
        for (; u + 1 <= t; u += 2) {
          Pair r2, c2;
          std::memcpy(&r2, row + u, sizeof r2);
          std::memcpy(&c2, c + u, sizeof c2);
          r2 -= ct2 * c2;
          std::memcpy(row + u, &r2, sizeof r2);
        }
        for (; u <= t; ++u) row[u] -= ct * c[u];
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
  std::vector<double> column_;  // scratch: the column being applied (kd + 1 entries)
  std::vector<int> reach_;      // rows below the diagonal inside the envelope, per column
};

}  // namespace hanav::plugins::lm
