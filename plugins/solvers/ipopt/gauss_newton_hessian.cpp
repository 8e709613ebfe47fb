#include "gauss_newton_hessian.hpp"

#include <algorithm>
#include <numeric>

namespace hanav::plugins::ipopt_solver {

void GaussNewtonHessian::build(int num_variables, std::span<const int> rows, std::span<const int> cols,
                               std::span<const std::pair<int, int>> extra) {
  products_.clear();
  rows_.clear();
  cols_.clear();
  keys_.clear();
  num_variables_ = num_variables;
  const std::size_t nnz = rows.size();

  // Triplets grouped by Jacobian row (stable, so the order within a row is the triplet order).
  std::vector<int> order(nnz);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int l, int r) { return rows[static_cast<std::size_t>(l)] < rows[static_cast<std::size_t>(r)]; });

  // Every product of two entries of one row, keyed by its H entry (i, j), i >= j.
  struct Keyed {
    long long key = 0;
    Product product;
    bool structure_only = false;  // an `extra` entry: structure only
  };
  std::vector<Keyed> keyed;
  const auto key_of = [&](int i, int j) { return static_cast<long long>(i) * num_variables + j; };
  for (std::size_t begin = 0; begin < nnz;) {
    std::size_t end = begin;
    while (end < nnz && rows[static_cast<std::size_t>(order[end])] == rows[static_cast<std::size_t>(order[begin])])
      ++end;
    for (std::size_t p = begin; p < end; ++p) {
      for (std::size_t q = p; q < end; ++q) {
        const int a = order[p];
        const int b = order[q];
        const int ca = cols[static_cast<std::size_t>(a)];
        const int cb = cols[static_cast<std::size_t>(b)];
        const double factor = (p != q && ca == cb) ? 2.0 : 1.0;
        keyed.push_back({key_of(std::max(ca, cb), std::min(ca, cb)), {a, b, 0, factor}});
      }
    }
    begin = end;
  }
  for (const auto& [i, j] : extra) keyed.push_back({key_of(i, j), {}, true});

  std::sort(keyed.begin(), keyed.end(), [](const Keyed& l, const Keyed& r) { return l.key < r.key; });
  products_.reserve(keyed.size());
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    if (k == 0 || keyed[k].key != keyed[k - 1].key) {
      keys_.push_back(keyed[k].key);
      rows_.push_back(static_cast<int>(keyed[k].key / num_variables));
      cols_.push_back(static_cast<int>(keyed[k].key % num_variables));
    }
    if (keyed[k].structure_only) continue;
    Product product = keyed[k].product;
    product.entry = static_cast<int>(rows_.size()) - 1;
    products_.push_back(product);
  }
}

void GaussNewtonHessian::values(std::span<const double> jacobian, double scale, std::span<double> out) const {
  std::fill(out.begin(), out.end(), 0.0);
  for (const Product& p : products_)
    out[static_cast<std::size_t>(p.entry)] +=
        p.factor * jacobian[static_cast<std::size_t>(p.a)] * jacobian[static_cast<std::size_t>(p.b)];
  for (double& v : out) v *= scale;
}

int GaussNewtonHessian::entry_of(int i, int j) const {
  const long long key = static_cast<long long>(i) * num_variables_ + j;
  const auto it = std::lower_bound(keys_.begin(), keys_.end(), key);
  return it != keys_.end() && *it == key ? static_cast<int>(it - keys_.begin()) : -1;
}

}  // namespace hanav::plugins::ipopt_solver
