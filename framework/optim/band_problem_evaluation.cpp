// BandProblem, evaluation (band_problem.hpp): gathering a window's knots, calling the term, weights,
// numeric Jacobians, residuals, constraints and the cost, and value updates.
#include "framework/optim/band_problem.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <string>

#include "hanav/sdk/jacobian.hpp"

namespace hanav::framework::optim {

// The solver calls these; a term that throws must not unwind through the solver plugin. The
// exception becomes a failed evaluation (false, as for a NaN residual) and fault() names the term
// (issue #12: the exception guard covers every hot call). No cost unless something throws.
template <class F>
bool BandProblem::shielded(F&& evaluate) noexcept {
  try {
    return evaluate();
  } catch (const std::exception& e) {
    note_fault(e.what());
  } catch (...) {
    note_fault("a non-standard exception");
  }
  return false;
}

void BandProblem::note_fault(const char* what) noexcept {
  if (!fault_.empty()) return;  // the first one says it
  try {
    const std::string_view name = current_ != nullptr ? terms_[static_cast<std::size_t>(current_->term)].name : "?";
    fault_ = "term '" + std::string(name) + "' threw an exception: " + what;
  } catch (...) {
    fault_ = "a term threw an exception";
  }
}

bool BandProblem::residuals(std::span<double> out) {
  return shielded([&] { return residuals_unshielded(out); });
}
bool BandProblem::constraints(std::span<double> out) {
  return shielded([&] { return constraints_unshielded(out); });
}
bool BandProblem::jacobian_values(std::span<double> values) {
  return shielded([&] { return jacobian_values_unshielded(values); });
}
bool BandProblem::evaluate_block(int index, std::span<const double* const> group_values, double* residuals,
                                 double* jacobian) {
  return shielded([&] { return evaluate_block_unshielded(index, group_values, residuals, jacobian); });
}
bool BandProblem::constraint_jacobian_values(std::span<double> values) {
  return shielded([&] { return constraint_jacobian_values_unshielded(values); });
}

void BandProblem::gather(const Block& b, const double* x) {
  current_ = &b;  // the block a term exception would come from
  // Free components from the flat vector, fixed ones from the band; interior knots in one copy.
  for (int k = 0; k < b.knots; ++k) {
    if (b.free_from[k] >= 0) {
      const double* p = x + b.free_from[k];
      window_[k] = {p[0], p[1], p[2], p[3]};
      continue;
    }
    const Knot& s = *b.stored[k];
    const int* v = b.var + 4 * k;
    window_[k] = {v[0] >= 0 ? x[v[0]] : s.x, v[1] >= 0 ? x[v[1]] : s.y, v[2] >= 0 ? x[v[2]] : s.theta,
                  v[3] >= 0 ? x[v[3]] : s.dt};
  }
}

void BandProblem::gather(const Block& b, std::span<const double* const> group_values) {
  current_ = &b;
  // A group holds its knot's free components in order (dt only at the start, x y theta at a free goal).
  int group_position = 0;
  for (int k = 0; k < b.knots; ++k) {
    const Knot& stored = *b.stored[k];
    const int* vars = b.var + 4 * k;
    if (vars[0] < 0 && vars[1] < 0 && vars[2] < 0 && vars[3] < 0) {
      window_[k] = stored;
      continue;
    }
    double v[4] = {stored.x, stored.y, stored.theta, stored.dt};
    const double* g = group_values[static_cast<std::size_t>(group_position++)];
    int position = 0;
    for (int c = 0; c < 4; ++c)
      if (vars[c] >= 0) v[c] = g[position++];
    window_[k] = {v[0], v[1], v[2], v[3]};
  }
}

bool BandProblem::evaluate(const Block& b, const double* x, std::span<const double* const> group_values,
                           double* residuals, double* full) {
  if (group_values.empty()) {
    gather(b, x);  // hot path (residuals, Jacobian)
  } else {
    gather(b, group_values);
  }
  return evaluate_gathered(b, residuals, full);
}

bool BandProblem::evaluate_gathered(const Block& b, double* residuals, double* full) {
  std::span<double> r(residuals, static_cast<std::size_t>(b.rows));
  if (b.constraint) {
    // The signed hard-constraint form: analytic Jacobian, no weight.
    if (!b.plugin->evaluate_constraints(b.input, r, full)) return false;
    for (double v : r)
      if (!std::isfinite(v)) return false;
    return true;
  }
  if (full != nullptr && !b.analytic) {
    if (!numeric_jacobian(b, r, full)) return false;
  } else if (!b.plugin->evaluate(b.input, r, full)) {
    return false;
  }
  for (double v : r)
    if (!std::isfinite(v)) return false;
  // A NaN in the Jacobian shows in the solver's gradient; the residual check is the contract.
  const double scale = b.scale;
  if (scale != 1.0) {
    for (double& v : r) v *= scale;
    if (full != nullptr) {
      const int n = b.rows * 4 * b.knots;
      for (int i = 0; i < n; ++i) full[i] *= scale;
    }
  }
  return true;
}

// Residuals and central differences of a term without an analytic Jacobian (unweighted).
bool BandProblem::numeric_jacobian(const Block& b, std::span<double> r, double* full) {
  const TermInput& in = b.input;
  if (!b.plugin->evaluate(in, r, nullptr)) return false;
  Knot robot_scratch[kMaxWindowKnots];
  Knot human_scratch[kMaxWindowKnots];
  Knot human2_scratch[kMaxWindowKnots];
  std::copy(in.robot.begin(), in.robot.end(), robot_scratch);
  std::copy(in.human.begin(), in.human.end(), human_scratch);
  std::copy(in.human2.begin(), in.human2.end(), human2_scratch);
  return sdk::numeric_jacobian(*b.plugin, in, std::span<Knot>(robot_scratch, in.robot.size()),
                               std::span<Knot>(human_scratch, in.human.size()),
                               std::span<Knot>(human2_scratch, in.human2.size()),
                               std::span<double>(scratch_plus_.data(), r.size()),
                               std::span<double>(scratch_minus_.data(), r.size()), full);
}

void BandProblem::set_values(std::span<const double> values) {
  std::copy(values.begin(), values.end(), x_.begin());
  values_id_ = ++last_values_id_;
}

void BandProblem::apply_update(std::span<const double> delta) {
  values_id_ = ++last_values_id_;
  for (std::size_t i = 0; i < x_.size(); ++i) x_[i] += delta[i];
  for (const VariableGroup& g : groups_) {
    if (g.angle_index >= 0) {
      double& a = x_[static_cast<std::size_t>(g.offset + g.angle_index)];
      a = normalize_angle(a);
    }
  }
}

bool BandProblem::residuals_unshielded(std::span<double> out) {
  if (jacobian_residuals_id_ == values_id_) {
    // The Jacobian was just evaluated at these values, and the residuals with it (the same values:
    // a term's residuals do not depend on whether its Jacobian is asked for).
    std::copy(jacobian_residuals_.begin(), jacobian_residuals_.end(), out.begin());
  } else {
    // The hot loop of a solver's trial steps: residual blocks only (never constraints), no Jacobian.
    const double* x = x_.data();
    for (int i = 0; i < residual_blocks_; ++i) {
      const Block& b = blocks_[static_cast<std::size_t>(i)];
      gather(b, x);
      const std::span<double> r(out.data() + b.row, static_cast<std::size_t>(b.rows));
      if (!b.plugin->evaluate(b.input, r, nullptr)) return false;
      if (b.scale != 1.0)
        for (double& v : r) v *= b.scale;
    }
  }
  // One pass over all residuals: finite (the contract), and their cost, kept for cost().
  double sum = 0.0;
  for (const double r : out) {
    if (!std::isfinite(r)) return false;
    sum += r * r;
  }
  remember_cost(sum);
  return true;
}

void BandProblem::remember_cost(double cost) {
  for (KnownCost& known : known_cost_) {
    if (known.values_id == values_id_) {
      known.cost = cost;
      return;
    }
  }
  next_known_cost_ ^= 1;  // replace the older of the two
  known_cost_[next_known_cost_] = {values_id_, cost};
}


bool BandProblem::constraints_unshielded(std::span<double> out) {
  for (std::size_t i = static_cast<std::size_t>(residual_blocks_); i < blocks_.size(); ++i) {
    const Block& b = blocks_[i];
    if (!evaluate(b, x_.data(), {}, out.data() + b.row, nullptr)) return false;
  }
  return true;
}


double BandProblem::cost() {
  // The residuals at these very values were often just evaluated (the solver's last accepted step).
  for (const KnownCost& known : known_cost_)
    if (known.values_id == values_id_) return known.cost;
  scratch_cost_.resize(static_cast<std::size_t>(num_residuals_));
  if (!residuals(scratch_cost_)) return std::numeric_limits<double>::quiet_NaN();
  double c = 0.0;
  for (double r : scratch_cost_) c += r * r;
  return c;
}


}  // namespace hanav::framework::optim
