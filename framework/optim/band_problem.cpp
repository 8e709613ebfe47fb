// BandProblem, binding (band_problem.hpp): the variables of all bands by time slice, the windows of
// every term, and the triplet structure of the Jacobian. Evaluation is in band_problem_evaluation.cpp,
// the Jacobian scatter and the block view in band_problem_jacobian.cpp.
#include "framework/optim/band_problem.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <string>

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
  fault_.clear();
  current_ = nullptr;
  robot_ = &robot;
  humans_.assign(humans.begin(), humans.end());
  terms_.assign(terms.begin(), terms.end());
  signatures_.clear();
  sqrt_weight_.clear();
  for (const auto& t : terms_) {
    TermSignature sig;
    try {
      sig = t.term->signature();
    } catch (const std::exception& e) {  // binds nothing; the planner reads fault() and fails the cycle
      sig.residuals = 0;
      if (fault_.empty()) fault_ = "term '" + std::string(t.name) + "' threw an exception: " + e.what();
    } catch (...) {
      sig.residuals = 0;
      if (fault_.empty()) fault_ = "term '" + std::string(t.name) + "' threw a non-standard exception";
    }
    signatures_.push_back(sig);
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
