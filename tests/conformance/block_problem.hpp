// Test helpers: a ProblemView assembled from residual blocks with analytic Jacobians
// (`BlockProblem`), and a wrapper that makes any ProblemView slow (`SlowProblem`, for deadlines).
//
//   class Line final : public hanav::testing::BlockProblem {      // r = a + b t_i - y_i
//    public:
//     Line() { add_group(2); for (int i = 0; i < 5; ++i) add_block(1, {0}); finish({0.0, 0.0}); }
//    protected:
//     bool evaluate(int i, const double* const* x, double* r, double* j) const override {
//       r[0] = x[0][0] + x[0][1] * i - 2.0 * i;
//       if (j != nullptr) { j[0] = 1.0; j[1] = i; }
//       return true;
//     }
//   };
//
// `BlockProblem` gives the whole ProblemView from those blocks, as the framework's band problem
// does from terms: flat values, the triplet Jacobian (block by block, row-major within a block),
// the block view, angle wrapping in apply_update, save/restore, and counters of the evaluations.
// NaN or infinite residuals and Jacobians make every evaluation return false. Only <hanav/...>
// headers are included, so plugin tests may use it.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <thread>
#include <vector>

#include "hanav/solver.hpp"
#include "hanav/types.hpp"

namespace hanav::testing {

// A ProblemView built from residual blocks. Subclasses declare groups and blocks in their
// constructor, call `finish`, and implement `evaluate` (residuals and the row-major Jacobian
// residual_count x sum of the block's group sizes, in the block's group order).
class BlockProblem : public ProblemView {
 public:
  [[nodiscard]] int num_variables() const override { return static_cast<int>(x_.size()); }
  [[nodiscard]] int num_residuals() const override { return num_residuals_; }
  [[nodiscard]] std::uint64_t structure_version() const override { return version_; }
  [[nodiscard]] std::span<const double> values() const override { return x_; }
  void set_values(std::span<const double> values) override { std::copy(values.begin(), values.end(), x_.begin()); }
  void apply_update(std::span<const double> delta) override {
    for (std::size_t i = 0; i < x_.size(); ++i) x_[i] += delta[i];
    for (const VariableGroup& g : groups_)
      if (g.angle_index >= 0) {
        double& a = x_[static_cast<std::size_t>(g.offset + g.angle_index)];
        a = normalize_angle(a);
      }
  }
  void save() override { saved_ = x_; }
  void restore() override { x_ = saved_; }

  bool residuals(std::span<double> out) override {
    ++residual_evaluations;
    for (std::size_t b = 0; b < blocks_.size(); ++b)
      if (!evaluate_at_values(b, out.data() + blocks_[b].residual_offset, nullptr)) return false;
    return true;
  }
  [[nodiscard]] int jacobian_nonzeros() const override { return static_cast<int>(jac_rows_.size()); }
  void jacobian_structure(std::span<int> rows, std::span<int> cols) const override {
    std::copy(jac_rows_.begin(), jac_rows_.end(), rows.begin());
    std::copy(jac_cols_.begin(), jac_cols_.end(), cols.begin());
  }
  bool jacobian_values(std::span<double> values) override {
    ++jacobian_evaluations;
    std::size_t next = 0;
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      const Block& block = blocks_[b];
      if (!evaluate_at_values(b, scratch_residuals_.data(), scratch_jacobian_.data())) return false;
      const std::size_t entries =
          static_cast<std::size_t>(block.residual_count) * static_cast<std::size_t>(block.columns);
      std::copy_n(scratch_jacobian_.begin(), entries, values.begin() + static_cast<std::ptrdiff_t>(next));
      next += entries;
    }
    return true;
  }

  [[nodiscard]] std::span<const VariableGroup> groups() const override { return groups_; }
  [[nodiscard]] int num_blocks() const override { return static_cast<int>(blocks_.size()); }
  [[nodiscard]] ResidualBlock block(int index) const override {
    const Block& b = blocks_[static_cast<std::size_t>(index)];
    return {b.residual_offset, b.residual_count, b.groups};
  }
  bool evaluate_block(int index, std::span<const double* const> group_values, double* residuals,
                      double* jacobian) override {
    ++block_evaluations;
    const Block& b = blocks_[static_cast<std::size_t>(index)];
    if (!evaluate(index, group_values.data(), residuals, jacobian)) return false;
    return finite(residuals, b.residual_count) &&
           (jacobian == nullptr || finite(jacobian, b.residual_count * b.columns));
  }

  // Sum of squared residuals at the current values (NaN when they cannot be evaluated).
  double cost() {
    std::vector<double> r(static_cast<std::size_t>(num_residuals_));
    if (!residuals(r)) return std::numeric_limits<double>::quiet_NaN();
    double c = 0.0;
    for (const double v : r) c += v * v;
    return c;
  }

  int residual_evaluations = 0;
  int jacobian_evaluations = 0;
  int block_evaluations = 0;

 protected:
  int add_group(int size, int angle_index = -1) {
    groups_.push_back({0, size, angle_index});
    return static_cast<int>(groups_.size()) - 1;
  }
  int add_block(int residual_count, std::vector<int> groups) {
    blocks_.push_back({0, residual_count, 0, std::move(groups)});
    return static_cast<int>(blocks_.size()) - 1;
  }
  // Lays the groups out in order, builds the Jacobian structure and bumps the structure version.
  void finish(std::vector<double> initial_values) {
    int offset = 0;
    for (VariableGroup& g : groups_) {
      g.offset = offset;
      offset += g.size;
    }
    x_ = std::move(initial_values);
    x_.resize(static_cast<std::size_t>(offset), 0.0);
    saved_ = x_;
    num_residuals_ = 0;
    jac_rows_.clear();
    jac_cols_.clear();
    std::size_t largest = 0;
    std::size_t most_groups = 0;
    for (Block& b : blocks_) {
      most_groups = std::max(most_groups, b.groups.size());
      b.residual_offset = num_residuals_;
      num_residuals_ += b.residual_count;
      b.columns = 0;
      for (const int g : b.groups) b.columns += groups_[static_cast<std::size_t>(g)].size;
      for (int r = 0; r < b.residual_count; ++r)
        for (const int g : b.groups)
          for (int c = 0; c < groups_[static_cast<std::size_t>(g)].size; ++c) {
            jac_rows_.push_back(b.residual_offset + r);
            jac_cols_.push_back(groups_[static_cast<std::size_t>(g)].offset + c);
          }
      largest = std::max(largest, static_cast<std::size_t>(b.residual_count) * static_cast<std::size_t>(b.columns));
    }
    scratch_residuals_.assign(static_cast<std::size_t>(num_residuals_) + 1, 0.0);
    scratch_jacobian_.assign(largest + 1, 0.0);
    scratch_pointers_.assign(most_groups + 1, nullptr);
    ++version_;
  }
  void clear_structure() {
    groups_.clear();
    blocks_.clear();
  }
  // Residuals (and, when `jacobian` is not null, the Jacobian) of block `index` at `x`.
  virtual bool evaluate(int index, const double* const* x, double* residuals, double* jacobian) const = 0;

 private:
  struct Block {
    int residual_offset = 0;
    int residual_count = 0;
    int columns = 0;
    std::vector<int> groups;
  };
  static bool finite(const double* v, int n) {
    return std::all_of(v, v + n, [](double d) { return std::isfinite(d); });
  }
  bool evaluate_at_values(std::size_t b, double* residuals, double* jacobian) {
    const Block& block = blocks_[b];
    for (std::size_t k = 0; k < block.groups.size(); ++k)
      scratch_pointers_[k] = x_.data() + groups_[static_cast<std::size_t>(block.groups[k])].offset;
    if (!evaluate(static_cast<int>(b), scratch_pointers_.data(), residuals, jacobian)) return false;
    return finite(residuals, block.residual_count) &&
           (jacobian == nullptr || finite(jacobian, block.residual_count * block.columns));
  }

  std::vector<VariableGroup> groups_;
  std::vector<Block> blocks_;
  std::vector<double> x_, saved_;
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<double> scratch_residuals_, scratch_jacobian_;
  std::vector<const double*> scratch_pointers_;
  int num_residuals_ = 0;
  std::uint64_t version_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Wraps a problem and sleeps `delay` in every full evaluation (residuals, Jacobian values,
// constraints, and block 0 of the block view), so a solver that ignores its deadline would take
// far longer than the deadline; counts the evaluations.
class SlowProblem final : public ProblemView {
 public:
  SlowProblem(ProblemView& inner, std::chrono::microseconds delay) : inner_(inner), delay_(delay) {}
  [[nodiscard]] int num_variables() const override { return inner_.num_variables(); }
  [[nodiscard]] int num_residuals() const override { return inner_.num_residuals(); }
  [[nodiscard]] std::uint64_t structure_version() const override { return inner_.structure_version(); }
  [[nodiscard]] std::span<const double> values() const override { return inner_.values(); }
  void set_values(std::span<const double> v) override { inner_.set_values(v); }
  void apply_update(std::span<const double> d) override { inner_.apply_update(d); }
  void save() override { inner_.save(); }
  void restore() override { inner_.restore(); }
  bool residuals(std::span<double> out) override {
    wait();
    return inner_.residuals(out);
  }
  [[nodiscard]] int jacobian_nonzeros() const override { return inner_.jacobian_nonzeros(); }
  void jacobian_structure(std::span<int> r, std::span<int> c) const override { inner_.jacobian_structure(r, c); }
  bool jacobian_values(std::span<double> v) override {
    wait();
    return inner_.jacobian_values(v);
  }
  [[nodiscard]] std::span<const VariableGroup> groups() const override { return inner_.groups(); }
  [[nodiscard]] int num_blocks() const override { return inner_.num_blocks(); }
  [[nodiscard]] ResidualBlock block(int index) const override { return inner_.block(index); }
  bool evaluate_block(int index, std::span<const double* const> g, double* r, double* j) override {
    if (index == 0) wait();
    return inner_.evaluate_block(index, g, r, j);
  }
  [[nodiscard]] bool has_bounds() const override { return inner_.has_bounds(); }
  void bounds(std::span<double> l, std::span<double> u) const override { inner_.bounds(l, u); }
  [[nodiscard]] int num_constraints() const override { return inner_.num_constraints(); }
  void constraint_bounds(std::span<double> l, std::span<double> u) const override { inner_.constraint_bounds(l, u); }
  bool constraints(std::span<double> out) override {
    wait();
    return inner_.constraints(out);
  }
  [[nodiscard]] int constraint_jacobian_nonzeros() const override { return inner_.constraint_jacobian_nonzeros(); }
  void constraint_jacobian_structure(std::span<int> r, std::span<int> c) const override {
    inner_.constraint_jacobian_structure(r, c);
  }
  bool constraint_jacobian_values(std::span<double> v) override { return inner_.constraint_jacobian_values(v); }

  int evaluations = 0;

 private:
  void wait() {
    ++evaluations;
    std::this_thread::sleep_for(delay_);
  }
  ProblemView& inner_;
  std::chrono::microseconds delay_;
};

}  // namespace hanav::testing
