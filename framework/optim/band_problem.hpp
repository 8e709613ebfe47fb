// The band problem (ARCHITECTURE.md §7, layer 2): owns the variables of all bands, fixes the start
// and goal poses, binds every enabled term to the knots it reads, applies weights (the residual is
// multiplied by sqrt(weight) so the cost is weight * r^2, as TEB's information matrices do;
// mission_spec.md §1.2), and exposes the narrow ProblemView to solvers.
//
// Variables by time slice: knot i of the robot band, then knot i of each human band, then slice
// i + 1, so that windows over the robot and a human band stay a few columns wide (banded normal
// equations). Per band, knot 0 contributes dt_0; interior knots x, y, theta, dt; the last knot
// nothing (a human band with `free_goal`: x, y, theta). One VariableGroup per knot with variables.
// Within a Jacobian row, columns ascend. Terms with role `constraint` become inequality
// constraints r(x) <= 0 instead of residuals.
//
// Evaluation is the solvers' hot path (issue #3): each block is bound once per build with its term,
// weight, knot sources and a ready TermInput; a solve only gathers the window's knots and calls the
// term. Work is not repeated: residuals() reuses the residuals computed with the Jacobian at the same
// values (a term's residuals do not depend on whether its Jacobian is asked for; the term
// conformance suite checks it), and cost() reuses the cost of the last residuals() at the same
// values (the solver's last accepted step). Values are told apart by an id that every update
// changes and restore() brings back. The numbers are the same as evaluating afresh, bit for bit.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "framework/optim/band.hpp"
#include "hanav/solver.hpp"
#include "hanav/term.hpp"

namespace hanav::framework::optim {

struct BoundTerm {
  const Term* term = nullptr;
  double weight = 1.0;          // applied squared-root to residuals
  bool constraint = false;      // role: constraint
  std::string_view name;        // for messages; its owner (the planner's term list) outlives the problem
};

struct HumanBand {
  Band* knots = nullptr;
  int human_id = 0;
  double radius = 0.3;
  bool free_goal = false;  // the last knot's pose is a variable (the first is always fixed)
};

class BandProblem final : public ProblemView {
 public:
  // Binds `terms` to `robot` (and `humans`). Bands are read now and written by `commit()`.
  void build(Band& robot, std::span<HumanBand> humans, std::span<const BoundTerm> terms);
  // Writes the current variable values back into the bands.
  void commit();
  [[nodiscard]] int num_bound_windows() const { return static_cast<int>(blocks_.size()); }
  // What a term threw during an evaluation since the last build ("term 'x' threw an exception:
  // …"), or empty. The evaluation itself returned false, as for a NaN residual.
  [[nodiscard]] const std::string& fault() const { return fault_; }

  // ProblemView
  [[nodiscard]] int num_variables() const override { return static_cast<int>(x_.size()); }
  [[nodiscard]] int num_residuals() const override { return num_residuals_; }
  [[nodiscard]] std::uint64_t structure_version() const override { return version_; }
  [[nodiscard]] std::span<const double> values() const override { return x_; }
  void set_values(std::span<const double> values) override;
  void apply_update(std::span<const double> delta) override;
  void save() override {
    saved_ = x_;
    saved_values_id_ = values_id_;
  }
  void restore() override {
    x_ = saved_;
    values_id_ = saved_values_id_;
  }
  bool residuals(std::span<double> out) override;
  [[nodiscard]] int jacobian_nonzeros() const override { return static_cast<int>(jac_rows_.size()); }
  void jacobian_structure(std::span<int> rows, std::span<int> cols) const override;
  bool jacobian_values(std::span<double> values) override;
  [[nodiscard]] std::span<const VariableGroup> groups() const override { return groups_; }
  [[nodiscard]] int num_blocks() const override;
  [[nodiscard]] ResidualBlock block(int index) const override;
  bool evaluate_block(int index, std::span<const double* const> group_values, double* residuals,
                      double* jacobian) override;
  [[nodiscard]] int num_constraints() const override { return num_constraints_; }
  void constraint_bounds(std::span<double> lower, std::span<double> upper) const override;
  bool constraints(std::span<double> out) override;
  [[nodiscard]] int constraint_jacobian_nonzeros() const override { return static_cast<int>(con_rows_.size()); }
  void constraint_jacobian_structure(std::span<int> rows, std::span<int> cols) const override;
  bool constraint_jacobian_values(std::span<double> values) override;

  // Sum of squared weighted residuals at the current values (NaN on failure). Not re-evaluated when
  // residuals() already ran at these values (the cost of the last two value sets is kept).
  double cost();

 private:
  static constexpr int kMaxWindowKnots = 8;  // window 4 x 2 bands
  struct KnotRef {
    int band = 0;   // 0 robot, 1 + h human h
    int index = 0;
  };
  // What the evaluation loops read comes first (one or two cache lines per block), the rest after.
  struct Block {
    const Term* plugin = nullptr;  // terms_[term].term
    double scale = 1.0;            // sqrt(weight); 1 for constraints
    int row = 0;                   // first residual (or constraint) row
    int rows = 0;
    int knots = 0;           // robot knots first, then human knots
    int jac_offset = 0;      // first entry of this block in the triplet arrays
    int free_variables = 0;  // knot variables of the window that are free
    bool constraint = false;
    bool analytic = false;                // the term writes its Jacobian
    int free_from[kMaxWindowKnots];       // first variable when all four components are free and consecutive, else -1
    TermInput input;                      // what the term sees; its spans point into window_ (built once)
    const Knot* stored[kMaxWindowKnots];  // the knots in their bands (valid until the next build)
    int var[4 * kMaxWindowKnots];         // variable index of (knot, component), -1 when fixed
    int term = 0;
    KnotRef knot[kMaxWindowKnots];
    bool in_place = false;  // all knot variables free and in column order: the term writes the triplets
    int groups[kMaxWindowKnots];  // group ids of the knots with variables, in knot order
    int group_count = 0;
  };

  // The ProblemView evaluations without the exception shield (band_problem_evaluation.cpp).
  bool residuals_unshielded(std::span<double> out);
  bool constraints_unshielded(std::span<double> out);
  bool jacobian_values_unshielded(std::span<double> values);
  bool evaluate_block_unshielded(int index, std::span<const double* const> group_values, double* residuals,
                                 double* jacobian);
  bool constraint_jacobian_values_unshielded(std::span<double> values);
  template <class F>
  bool shielded(F&& evaluate) noexcept;
  void note_fault(const char* what) noexcept;

  Band& band(int b) { return b == 0 ? *robot_ : *humans_[static_cast<std::size_t>(b - 1)].knots; }
  [[nodiscard]] int group_of(const KnotRef& k) const;
  void add_windows(int term_index, const TermSignature& sig, bool constraint);
  // A window of `sig.window` knots from `start` in `first_band` and, when >= 0, in `second_band`
  // (band indices: 0 robot, 1 + h human h).
  void add_block(int term_index, const TermSignature& sig, bool constraint, int first_band, int second_band, int start);
  // Jacobian entries of blocks [first_block, last_block) in the triplet order of the structure.
  bool fill_jacobian(int first_block, int last_block, std::span<double> values);
  // Evaluates block `b` with knots taken from `x` (flat) or `group_values` (see evaluate_gathered).
  bool evaluate(const Block& b, const double* x, std::span<const double* const> group_values, double* residuals,
                double* full);
  void gather(const Block& b, const double* x);  // the block's knots into window_, from x and the bands
  void gather(const Block& b, std::span<const double* const> group_values);
  // Evaluates block `b` on the knots in window_: weighted residuals (false unless finite), and the
  // full per-knot Jacobian `full` (rows x 4*knots) when non-null.
  bool evaluate_gathered(const Block& b, double* residuals, double* full);
  bool numeric_jacobian(const Block& b, std::span<double> r, double* full);
  void remember_cost(double cost);  // of the residuals at the current values

  const Block* current_ = nullptr;  // the block last gathered (the one being evaluated)
  std::string fault_;               // a term's exception since the last build

  Band* robot_ = nullptr;
  std::vector<HumanBand> humans_;
  std::vector<BoundTerm> terms_;
  std::vector<TermSignature> signatures_;
  std::vector<double> sqrt_weight_;
  std::vector<std::vector<int>> band_var_;    // per band: 4 entries per knot (var index or -1)
  std::vector<std::vector<int>> band_group_;  // per band: group id per knot or -1
  std::vector<std::vector<double>> band_time_;  // per band: sum of dt before each knot, at build
  std::vector<VariableGroup> groups_;
  std::vector<Block> blocks_;                 // residual blocks first, then constraint blocks
  int residual_blocks_ = 0;
  std::vector<double> x_, saved_;
  std::vector<int> jac_rows_, jac_cols_, con_rows_, con_cols_;
  std::vector<int> jac_source_,
      con_source_;  // per triplet: index in the term's own Jacobian block (blocks with fixed variables)
  int num_residuals_ = 0;
  int num_constraints_ = 0;
  std::uint64_t version_ = 0;
  // Identity of the current values (changed by every update, restored by restore()), and the cost
  // of the residuals last evaluated at two of them, for cost().
  struct KnownCost {
    std::uint64_t values_id = 0;
    double cost = 0.0;
  };
  std::uint64_t values_id_ = 0, saved_values_id_ = 0, last_values_id_ = 0;
  KnownCost known_cost_[2];
  int next_known_cost_ = 0;
  std::vector<double> jacobian_residuals_;   // evaluated with the last Jacobian, at jacobian_residuals_id_
  std::uint64_t jacobian_residuals_id_ = 0;  // 0: none
  // Scratch for evaluation (sized at build; no allocation while solving).
  std::vector<double> scratch_jac_, scratch_res_, scratch_plus_, scratch_minus_, scratch_cost_;
  Knot window_[kMaxWindowKnots];  // the knots of the block being evaluated (a member: not zeroed per call)
};

}  // namespace hanav::framework::optim
