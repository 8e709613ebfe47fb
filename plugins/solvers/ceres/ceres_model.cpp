#include "ceres_model.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

#include "hanav/types.hpp"

namespace hanav::plugins::ceres_solver {

namespace {

void identity(int size, double* matrix) {
  std::fill(matrix, matrix + static_cast<std::ptrdiff_t>(size) * size, 0.0);
  for (int i = 0; i < size; ++i) matrix[i * size + i] = 1.0;
}

bool all_finite(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// WrappedAngleManifold

bool WrappedAngleManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  for (int i = 0; i < size_; ++i) x_plus_delta[i] = x[i] + delta[i];
  x_plus_delta[angle_index_] = normalize_angle(x_plus_delta[angle_index_]);
  return true;
}

bool WrappedAngleManifold::PlusJacobian(const double* /*x*/, double* jacobian) const {
  identity(size_, jacobian);
  return true;
}

bool WrappedAngleManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  for (int i = 0; i < size_; ++i) y_minus_x[i] = y[i] - x[i];
  y_minus_x[angle_index_] = normalize_angle(y_minus_x[angle_index_]);
  return true;
}

bool WrappedAngleManifold::MinusJacobian(const double* /*x*/, double* jacobian) const {
  identity(size_, jacobian);
  return true;
}

// ---------------------------------------------------------------------------------------------
// BlockCostFunction

BlockCostFunction::BlockCostFunction(ProblemView* const* view, int block, int residual_count,
                                     std::vector<int> position_sizes, std::vector<int> parameter_of_position,
                                     const std::vector<int>& parameter_sizes)
    : view_(view),
      block_(block),
      position_sizes_(std::move(position_sizes)),
      parameter_of_position_(std::move(parameter_of_position)) {
  set_num_residuals(residual_count);
  for (int size : parameter_sizes) mutable_parameter_block_sizes()->push_back(size);
  position_columns_.resize(position_sizes_.size());
  for (std::size_t k = 0; k < position_sizes_.size(); ++k) {
    position_columns_[k] = total_columns_;
    total_columns_ += position_sizes_[k];
  }
  group_values_.assign(position_sizes_.size(), nullptr);
  block_jacobian_.assign(static_cast<std::size_t>(residual_count) * static_cast<std::size_t>(total_columns_), 0.0);
}

bool BlockCostFunction::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  for (std::size_t k = 0; k < parameter_of_position_.size(); ++k) {
    const int p = parameter_of_position_[k];
    group_values_[k] = p >= 0 ? parameters[p] : nullptr;
  }
  double* full = jacobians != nullptr ? block_jacobian_.data() : nullptr;
  if (!(*view_)->evaluate_block(block_, group_values_, residuals, full)) return false;
  const int rows = num_residuals();
  if (!all_finite(residuals, rows)) return false;
  if (jacobians == nullptr) return true;
  if (!all_finite(full, rows * total_columns_)) return false;

  // Scatter the view's block Jacobian (rows x all positions) into Ceres' per-parameter Jacobians
  // (rows x parameter size each), summing the columns of a group the block lists more than once.
  const auto& sizes = parameter_block_sizes();
  for (std::size_t p = 0; p < sizes.size(); ++p)
    if (jacobians[p] != nullptr) std::fill_n(jacobians[p], rows * sizes[p], 0.0);
  for (std::size_t k = 0; k < parameter_of_position_.size(); ++k) {
    const int p = parameter_of_position_[k];
    if (p < 0 || jacobians[p] == nullptr) continue;
    const int width = sizes[static_cast<std::size_t>(p)];
    for (int r = 0; r < rows; ++r) {
      const double* from = full + static_cast<std::ptrdiff_t>(r) * total_columns_ + position_columns_[k];
      double* to = jacobians[p] + static_cast<std::ptrdiff_t>(r) * width;
      for (int c = 0; c < width; ++c) to[c] += from[c];
    }
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// CeresModel

CeresModel::CeresModel() = default;
CeresModel::~CeresModel() = default;

bool CeresModel::built_for(const ProblemView& view) const {
  return built_ && view_ == &view && version_ == view.structure_version() && num_variables_ == view.num_variables() &&
         num_residuals_ == view.num_residuals() && num_blocks_ == view.num_blocks();
}

bool CeresModel::build(ProblemView& view, std::string& why) {
  built_ = false;
  problem_.reset();
  cost_functions_.clear();
  manifolds_.clear();
  constant_blocks_.clear();

  const int n = view.num_variables();
  const int m = view.num_residuals();
  if (n < 0 || m < 0 || static_cast<int>(view.values().size()) != n) {
    why = "the problem's dimensions do not match its values";
    return false;
  }
  const std::span<const VariableGroup> groups = view.groups();
  std::vector<int> owner(static_cast<std::size_t>(n), -1);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const VariableGroup& group = groups[g];
    if (group.offset < 0 || group.size < 0 || group.offset + group.size > n || group.angle_index < -1 ||
        group.angle_index >= group.size) {
      why = "variable group " + std::to_string(g) + " lies outside the variables or has a bad angle index";
      return false;
    }
    for (int i = group.offset; i < group.offset + group.size; ++i) {
      if (owner[static_cast<std::size_t>(i)] >= 0) {
        why = "variable " + std::to_string(i) + " belongs to two groups";
        return false;
      }
      owner[static_cast<std::size_t>(i)] = static_cast<int>(g);
    }
  }
  if (const auto free = std::find(owner.begin(), owner.end(), -1); free != owner.end()) {
    why = "variable " + std::to_string(free - owner.begin()) + " belongs to no group";
    return false;
  }

  values_.assign(view.values().begin(), view.values().end());
  ::ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ::ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.manifold_ownership = ::ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_ = std::make_unique<::ceres::Problem>(problem_options);

  // One parameter block per non-empty group; groups with an angle share one manifold per shape.
  for (const VariableGroup& group : groups) {
    if (group.size == 0) continue;
    double* block = values_.data() + group.offset;
    if (group.angle_index < 0) {
      problem_->AddParameterBlock(block, group.size);
      continue;
    }
    auto same_shape = [&](const std::unique_ptr<WrappedAngleManifold>& mf) {
      return mf->AmbientSize() == group.size && mf->angle_index() == group.angle_index;
    };
    auto it = std::find_if(manifolds_.begin(), manifolds_.end(), same_shape);
    if (it == manifolds_.end()) {
      manifolds_.push_back(std::make_unique<WrappedAngleManifold>(group.size, group.angle_index));
      it = std::prev(manifolds_.end());
    }
    problem_->AddParameterBlock(block, group.size, it->get());
  }

  const int num_blocks = view.num_blocks();
  int max_constant_rows = 0;
  std::size_t max_constant_groups = 0;
  std::vector<int> unique_groups;
  std::vector<double*> parameters;
  for (int b = 0; b < num_blocks; ++b) {
    const ResidualBlock block = view.block(b);
    if (block.residual_offset < 0 || block.residual_count < 0 || block.residual_offset + block.residual_count > m) {
      why = "residual block " + std::to_string(b) + " lies outside the residuals";
      return false;
    }
    std::vector<int> position_sizes;
    std::vector<int> parameter_of_position;
    std::vector<int> parameter_sizes;
    unique_groups.clear();
    parameters.clear();
    for (const int g : block.groups) {
      if (g < 0 || g >= static_cast<int>(groups.size())) {
        why = "residual block " + std::to_string(b) + " names group " + std::to_string(g) + ", which does not exist";
        return false;
      }
      const VariableGroup& group = groups[static_cast<std::size_t>(g)];
      position_sizes.push_back(group.size);
      if (group.size == 0) {
        parameter_of_position.push_back(-1);
        continue;
      }
      const auto seen = std::find(unique_groups.begin(), unique_groups.end(), g);
      if (seen != unique_groups.end()) {
        parameter_of_position.push_back(static_cast<int>(seen - unique_groups.begin()));
        continue;
      }
      parameter_of_position.push_back(static_cast<int>(unique_groups.size()));
      unique_groups.push_back(g);
      parameter_sizes.push_back(group.size);
      parameters.push_back(values_.data() + group.offset);
    }
    if (block.residual_count == 0) continue;
    if (parameters.empty()) {
      constant_blocks_.push_back(b);
      max_constant_rows = std::max(max_constant_rows, block.residual_count);
      max_constant_groups = std::max(max_constant_groups, block.groups.size());
      continue;
    }
    cost_functions_.push_back(std::make_unique<BlockCostFunction>(
        &view_, b, block.residual_count, std::move(position_sizes), std::move(parameter_of_position), parameter_sizes));
    problem_->AddResidualBlock(cost_functions_.back().get(), nullptr, parameters);
  }
  constant_residuals_.assign(static_cast<std::size_t>(max_constant_rows), 0.0);
  constant_group_values_.assign(max_constant_groups, nullptr);

  view_ = &view;
  version_ = view.structure_version();
  num_variables_ = n;
  num_residuals_ = m;
  num_blocks_ = num_blocks;
  built_ = true;
  return true;
}

void CeresModel::load(ProblemView& view) {
  view_ = &view;
  const std::span<const double> v = view.values();
  std::copy(v.begin(), v.end(), values_.begin());
}

double CeresModel::constant_cost() {
  double cost = 0.0;
  for (const int b : constant_blocks_) {
    const ResidualBlock block = view_->block(b);
    // Every group of a constant block is empty: the pointers are never read.
    const std::span<const double* const> group_values(constant_group_values_.data(), block.groups.size());
    if (!view_->evaluate_block(b, group_values, constant_residuals_.data(), nullptr)) return std::nan("");
    for (int r = 0; r < block.residual_count; ++r) {
      const double v = constant_residuals_[static_cast<std::size_t>(r)];
      cost += v * v;
    }
  }
  return cost;
}

}  // namespace hanav::plugins::ceres_solver
