#include "framework/optim/band_problem.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "hanav/sdk/jacobian.hpp"

namespace hanav::framework::optim {

namespace {
constexpr int kMaxResiduals = 16;
// Structure versions are unique in the process, not per problem: a solver that caches structures
// by version never mistakes a new problem (perhaps at the address of a destroyed one) for the last.
std::atomic<std::uint64_t> next_structure_version{1};
constexpr int kMaxColumns = 4 * 8;
}  // namespace

int BandProblem::group_of(const KnotRef& k) const {
  return band_group_[static_cast<std::size_t>(k.band)][static_cast<std::size_t>(k.index)];
}

void BandProblem::build(Band& robot, std::span<HumanBand> humans, std::span<const BoundTerm> terms) {
  robot_ = &robot;
  humans_.assign(humans.begin(), humans.end());
  terms_.assign(terms.begin(), terms.end());
  signatures_.clear();
  sqrt_weight_.clear();
  for (const auto& t : terms_) {
    signatures_.push_back(t.term->signature());
    sqrt_weight_.push_back(std::sqrt(t.weight));
  }
  x_.clear();
  groups_.clear();
  const int bands = static_cast<int>(1 + humans_.size());
  band_var_.resize(static_cast<std::size_t>(bands));
  band_group_.resize(static_cast<std::size_t>(bands));
  band_time_.resize(static_cast<std::size_t>(bands));
  int longest = 0;
  for (int b = 0; b < bands; ++b) {
    const Band& knots = band(b);
    const int n = static_cast<int>(knots.size());
    longest = std::max(longest, n);
    band_var_[static_cast<std::size_t>(b)].assign(static_cast<std::size_t>(4 * n), -1);
    band_group_[static_cast<std::size_t>(b)].assign(static_cast<std::size_t>(n), -1);
    auto& time = band_time_[static_cast<std::size_t>(b)];
    time.resize(static_cast<std::size_t>(n));
    double t = 0.0;
    for (int i = 0; i < n; ++i) {
      time[static_cast<std::size_t>(i)] = t;
      t += knots[static_cast<std::size_t>(i)].dt;
    }
  }
  // Variables by time slice: knot i of the robot band, then knot i of every human band, then knot
  // i + 1 ... A window over knots i..i+w-1 of two bands then spans about 4 (1 + humans) w columns,
  // and the normal equations stay banded (issue #8).
  for (int i = 0; i < longest; ++i) {
    for (int b = 0; b < bands; ++b) {
      const Band& knots = band(b);
      const int n = static_cast<int>(knots.size());
      if (i >= n) continue;
      const bool last = i == n - 1;
      if (last && (b == 0 || !humans_[static_cast<std::size_t>(b - 1)].free_goal)) continue;  // fixed goal pose
      const Knot& k = knots[static_cast<std::size_t>(i)];
      int* vars = &band_var_[static_cast<std::size_t>(b)][static_cast<std::size_t>(4 * i)];
      VariableGroup g;
      g.offset = static_cast<int>(x_.size());
      if (i == 0) {  // fixed start pose: only dt_0 is free
        vars[3] = static_cast<int>(x_.size());
        x_.push_back(k.dt);
        g.size = 1;
      } else {
        // A free human goal keeps its dt (0: nothing follows it) fixed.
        const int components = last ? 3 : 4;
        const double values[4] = {k.x, k.y, k.theta, k.dt};
        for (int c = 0; c < components; ++c) {
          vars[c] = static_cast<int>(x_.size());
          x_.push_back(values[c]);
        }
        g.size = components;
        g.angle_index = 2;
      }
      band_group_[static_cast<std::size_t>(b)][static_cast<std::size_t>(i)] = static_cast<int>(groups_.size());
      groups_.push_back(g);
    }
  }
  blocks_.clear();
  for (int pass = 0; pass < 2; ++pass) {  // residual blocks first, then constraint blocks
    for (int t = 0; t < static_cast<int>(terms_.size()); ++t) {
      if (terms_[static_cast<std::size_t>(t)].constraint == (pass == 1)) add_windows(t, signatures_[static_cast<std::size_t>(t)], pass == 1);
    }
    if (pass == 0) residual_blocks_ = static_cast<int>(blocks_.size());
  }
  num_residuals_ = 0;
  num_constraints_ = 0;
  // Rows and triplet ranges first, then the triplets written in place (no push_back per entry).
  int residual_entries = 0;
  int constraint_entries = 0;
  for (Block& b : blocks_) {
    int& row = b.constraint ? num_constraints_ : num_residuals_;
    int& entries = b.constraint ? constraint_entries : residual_entries;
    b.row = row;
    b.jac_offset = entries;
    row += b.rows;
    entries += b.rows * b.free_variables;
  }
  jac_rows_.resize(static_cast<std::size_t>(residual_entries));
  jac_cols_.resize(static_cast<std::size_t>(residual_entries));
  jac_source_.resize(static_cast<std::size_t>(residual_entries));
  con_rows_.resize(static_cast<std::size_t>(constraint_entries));
  con_cols_.resize(static_cast<std::size_t>(constraint_entries));
  con_source_.resize(static_cast<std::size_t>(constraint_entries));
  for (Block& b : blocks_) {
    const std::size_t first = static_cast<std::size_t>(b.jac_offset);
    int* rows = (b.constraint ? con_rows_ : jac_rows_).data() + first;
    int* cols = (b.constraint ? con_cols_ : jac_cols_).data() + first;
    int* source = (b.constraint ? con_source_ : jac_source_).data() + first;
    // Within a row, columns ascend (solvers that accumulate J^T J row by row rely on it): the free
    // (knot, component) pairs of the window sorted by variable.
    int order[4 * kMaxWindowKnots];
    int count = 0;
    for (int j = 0; j < 4 * b.knots; ++j)
      if (b.var[j] >= 0) order[count++] = j;
    std::sort(order, order + count, [&](int l, int r) { return b.var[l] < b.var[r]; });
    // A block whose knot variables are all free and already in that order needs no source:
    // fill_jacobian has the term write its rows in place.
    b.in_place = count == 4 * b.knots && std::is_sorted(b.var, b.var + count);
    int e = 0;
    for (int r = 0; r < b.rows; ++r) {
      for (int j = 0; j < count; ++j) {
        rows[e] = b.row + r;
        cols[e] = b.var[order[j]];
        if (!b.in_place) source[e] = r * 4 * b.knots + order[j];  // where the entry sits in the term's Jacobian
        ++e;
      }
    }
  }
  saved_ = x_;
  values_id_ = ++last_values_id_;  // new values: no cost known yet
  saved_values_id_ = values_id_;
  scratch_jac_.assign(kMaxResiduals * kMaxColumns, 0.0);
  scratch_res_.assign(kMaxResiduals, 0.0);
  jacobian_residuals_.assign(static_cast<std::size_t>(num_residuals_), 0.0);
  jacobian_residuals_id_ = 0;
  scratch_plus_.assign(kMaxResiduals, 0.0);
  scratch_minus_.assign(kMaxResiduals, 0.0);
  version_ = next_structure_version.fetch_add(1, std::memory_order_relaxed);
}

void BandProblem::add_windows(int term_index, const TermSignature& sig, bool constraint) {
  const auto starts = [&](int n, auto&& add) {
    const int w = sig.window;
    if (n < w || w < 1) return;
    switch (sig.placement) {
      case TermPlacement::kEveryWindow:
        for (int s = 0; s + w <= n; ++s) add(s);
        break;
      case TermPlacement::kInterior:
        for (int s = 1; s + w - 1 <= n - 2; ++s) add(s);
        break;
      case TermPlacement::kStart: add(0); break;
      case TermPlacement::kGoal: add(n - w); break;
    }
  };
  const int robot_n = static_cast<int>(robot_->size());
  const auto size_of = [&](int h) { return static_cast<int>(humans_[static_cast<std::size_t>(h)].knots->size()); };
  const int humans = static_cast<int>(humans_.size());
  switch (sig.bands) {
    case TermBands::kRobot:
      starts(robot_n, [&](int s) { add_block(term_index, sig, constraint, 0, -1, s); });
      break;
    case TermBands::kHuman:
      for (int h = 0; h < humans; ++h) starts(size_of(h), [&](int s) { add_block(term_index, sig, constraint, 1 + h, -1, s); });
      break;
    case TermBands::kRobotAndHuman:
      for (int h = 0; h < humans; ++h) {
        starts(std::min(robot_n, size_of(h)), [&](int s) { add_block(term_index, sig, constraint, 0, 1 + h, s); });
      }
      break;
    case TermBands::kHumanPair:
      for (int h1 = 0; h1 < humans; ++h1) {
        for (int h2 = h1 + 1; h2 < humans; ++h2) {
          starts(std::min(size_of(h1), size_of(h2)), [&](int s) { add_block(term_index, sig, constraint, 1 + h1, 1 + h2, s); });
        }
      }
      break;
  }
}

void BandProblem::add_block(int term_index, const TermSignature& sig, bool constraint, int first_band, int second_band,
                            int start) {
  Block& b = blocks_.emplace_back();  // built in place; dropped again when it has nothing to do
  b.term = term_index;
  b.plugin = terms_[static_cast<std::size_t>(term_index)].term;
  b.constraint = constraint;
  b.analytic = sig.analytic_jacobian;
  b.scale = constraint ? 1.0 : sqrt_weight_[static_cast<std::size_t>(term_index)];
  b.rows = constraint ? sig.constraint_rows : sig.residuals;
  if (b.rows <= 0) {
    blocks_.pop_back();
    return;
  }
  // Knots band by band: the robot's first, then the human bands' (term.hpp's Jacobian layout).
  for (const int band_index : {first_band, second_band}) {
    if (band_index < 0) continue;
    for (int i = 0; i < sig.window; ++i) b.knot[b.knots++] = {band_index, start + i};
  }
  for (int k = 0; k < b.knots; ++k) {
    const int g = group_of(b.knot[k]);
    if (g >= 0) b.groups[b.group_count++] = g;
    const int* band_vars =
        &band_var_[static_cast<std::size_t>(b.knot[k].band)][static_cast<std::size_t>(4 * b.knot[k].index)];
    for (int c = 0; c < 4; ++c) {
      b.var[4 * k + c] = band_vars[c];
      if (b.var[4 * k + c] >= 0) ++b.free_variables;
    }
    const int* v = b.var + 4 * k;
    b.free_from[k] = v[0] >= 0 && v[1] == v[0] + 1 && v[2] == v[0] + 2 && v[3] == v[0] + 3 ? v[0] : -1;
    b.stored[k] = &band(b.knot[k].band)[static_cast<std::size_t>(b.knot[k].index)];
  }
  if (b.group_count == 0) {  // nothing to optimise in this window
    blocks_.pop_back();
    return;
  }
  // What the term sees: spans into window_ (filled by gather), and where the window sits.
  const int w = sig.window;
  const int robot_knots = first_band == 0 ? w : 0;
  const int human_bands = (first_band > 0 ? 1 : 0) + (second_band > 0 ? 1 : 0);
  TermInput& in = b.input;
  in.robot = std::span<const Knot>(window_, static_cast<std::size_t>(robot_knots));
  in.human = std::span<const Knot>(window_ + robot_knots, static_cast<std::size_t>(human_bands >= 1 ? w : 0));
  in.human2 = std::span<const Knot>(window_ + robot_knots + w, static_cast<std::size_t>(human_bands == 2 ? w : 0));
  in.first_index = start;
  in.band_size = static_cast<int>(band(first_band).size());
  in.time_at_first = band_time_[static_cast<std::size_t>(first_band)][static_cast<std::size_t>(start)];
  const auto describe_human = [&](int band_index, int& index, int& id, double& radius, int& size, double& time) {
    const HumanBand& h = humans_[static_cast<std::size_t>(band_index - 1)];
    index = band_index - 1;
    id = h.human_id;
    radius = h.radius;
    size = static_cast<int>(h.knots->size());
    time = band_time_[static_cast<std::size_t>(band_index)][static_cast<std::size_t>(start)];
  };
  const int human_band = first_band > 0 ? first_band : second_band;
  if (human_band > 0) {
    describe_human(human_band, in.human_index, in.human_id, in.human_radius, in.human_band_size, in.human_time_at_first);
  }
  if (first_band > 0 && second_band > 0) {
    describe_human(second_band, in.human2_index, in.human2_id, in.human2_radius, in.human2_band_size,
                   in.human2_time_at_first);
  }
}

void BandProblem::gather(const Block& b, const double* x) {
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

bool BandProblem::residuals(std::span<double> out) {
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

void BandProblem::jacobian_structure(std::span<int> rows, std::span<int> cols) const {
  std::copy(jac_rows_.begin(), jac_rows_.end(), rows.begin());
  std::copy(jac_cols_.begin(), jac_cols_.end(), cols.begin());
}

bool BandProblem::jacobian_values(std::span<double> values) {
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

bool BandProblem::evaluate_block(int index, std::span<const double* const> group_values, double* residuals,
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

bool BandProblem::constraints(std::span<double> out) {
  for (std::size_t i = static_cast<std::size_t>(residual_blocks_); i < blocks_.size(); ++i) {
    const Block& b = blocks_[i];
    if (!evaluate(b, x_.data(), {}, out.data() + b.row, nullptr)) return false;
  }
  return true;
}

void BandProblem::constraint_jacobian_structure(std::span<int> rows, std::span<int> cols) const {
  std::copy(con_rows_.begin(), con_rows_.end(), rows.begin());
  std::copy(con_cols_.begin(), con_cols_.end(), cols.begin());
}

bool BandProblem::constraint_jacobian_values(std::span<double> values) {
  return fill_jacobian(residual_blocks_, static_cast<int>(blocks_.size()), values);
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

void BandProblem::commit() {
  for (int b = 0; b < static_cast<int>(band_var_.size()); ++b) {
    Band& knots = band(b);
    for (int i = 0; i < static_cast<int>(knots.size()); ++i) {
      Knot& k = knots[static_cast<std::size_t>(i)];
      double* fields[4] = {&k.x, &k.y, &k.theta, &k.dt};
      for (int c = 0; c < 4; ++c) {
        const int v = band_var_[static_cast<std::size_t>(b)][static_cast<std::size_t>(4 * i + c)];
        if (v >= 0) *fields[c] = x_[static_cast<std::size_t>(v)];
      }
    }
  }
}

}  // namespace hanav::framework::optim
