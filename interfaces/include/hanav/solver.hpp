// kind `solver`: a backend that minimises the band problem (`lm`, `ceres`, `ipopt`).
//
// What it is for: solvers see only the narrow `ProblemView` below (after control_box_rst: the
// problem is separate from the solver). The sparsity structure is given once per structure change
// (`structure_version`) and values every iteration. Each solver states its capabilities; the host
// rejects a pipeline that asks a solver for something it cannot do, with the reason, at load time.
// Lifecycle: configure -> solve* . `solve` is warm: it may grow its buffers when the structure
// changes, must not throw or log, and must honour the deadline.
#pragma once

#include <chrono>
#include <cstdint>
#include <span>

#include "hanav/plugin.hpp"

namespace hanav {

// A group of consecutive variables that move together (one knot: x, y, theta, dt). The variable at
// `angle_index` (or none when -1) lives on the circle: updates wrap it to (-pi, pi].
struct VariableGroup {
  int offset = 0;
  int size = 0;
  int angle_index = -1;
};

// One residual block: `residual_count` residuals that depend on the listed groups.
struct ResidualBlock {
  int residual_offset = 0;
  int residual_count = 0;
  std::span<const int> groups;
};

class ProblemView {
 public:
  ProblemView() = default;
  ProblemView(const ProblemView&) = delete;
  ProblemView& operator=(const ProblemView&) = delete;
  virtual ~ProblemView() = default;

  [[nodiscard]] virtual int num_variables() const = 0;
  [[nodiscard]] virtual int num_residuals() const = 0;
  // Changes whenever groups, blocks or the Jacobian structure change; unique in the process (a new
  // problem never repeats the version of another, even at the same address).
  [[nodiscard]] virtual std::uint64_t structure_version() const = 0;

  [[nodiscard]] virtual std::span<const double> values() const = 0;
  // Takes the values as given: angles are NOT wrapped (a solver that owns its parameters, e.g. Ceres,
  // wraps them itself or uses apply_update).
  virtual void set_values(std::span<const double> values) = 0;
  // x <- x (+) delta: plain addition, angles wrapped.
  virtual void apply_update(std::span<const double> delta) = 0;
  virtual void save() = 0;     // remember the current values
  virtual void restore() = 0;  // go back to the saved values

  // Weighted residuals at the current values; false on NaN.
  virtual bool residuals(std::span<double> out) = 0;
  // Sparse Jacobian of the weighted residuals in triplet form: structure once, values often.
  [[nodiscard]] virtual int jacobian_nonzeros() const = 0;
  virtual void jacobian_structure(std::span<int> rows, std::span<int> cols) const = 0;
  virtual bool jacobian_values(std::span<double> values) = 0;

  // Block view for solvers that own their parameter storage (Ceres).
  [[nodiscard]] virtual std::span<const VariableGroup> groups() const = 0;
  [[nodiscard]] virtual int num_blocks() const = 0;
  [[nodiscard]] virtual ResidualBlock block(int index) const = 0;
  // Not thread-safe: a problem evaluates one block at a time (it reuses scratch buffers); a solver
  // that evaluates in threads gives each thread its own problem or serialises the calls.
  // Evaluates block `index` at the given group values (one pointer per group of the block, each
  // to `size` doubles). `jacobian` is null or residual_count x (sum of group sizes), row-major.
  virtual bool evaluate_block(int index, std::span<const double* const> group_values, double* residuals,
                              double* jacobian) = 0;

  // Optional: simple bounds on variables and inequality constraints lower <= g(x) <= upper.
  [[nodiscard]] virtual bool has_bounds() const { return false; }
  virtual void bounds(std::span<double> /*lower*/, std::span<double> /*upper*/) const {}
  [[nodiscard]] virtual int num_constraints() const { return 0; }
  virtual void constraint_bounds(std::span<double> /*lower*/, std::span<double> /*upper*/) const {}
  virtual bool constraints(std::span<double> /*out*/) { return false; }
  [[nodiscard]] virtual int constraint_jacobian_nonzeros() const { return 0; }
  virtual void constraint_jacobian_structure(std::span<int> /*rows*/, std::span<int> /*cols*/) const {}
  virtual bool constraint_jacobian_values(std::span<double> /*values*/) { return false; }
};

struct SolverCapabilities {
  bool least_squares = true;   // minimises a sum of squared residuals
  bool bounds = false;         // honours variable bounds
  bool constraints = false;    // honours inequality constraints
  // Several instances may solve at the same time in threads of one process. False when the
  // backend keeps process-wide state (Ipopt with Debian's sequential MUMPS): `hanav eval --jobs N`
  // then runs the episodes that use it one at a time.
  bool thread_safe = true;
};

struct SolveOptions {
  int max_iterations = 5;
  double function_tolerance = 1e-9;
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

// kInfeasible (ABI 1.1): a constrained solver found no point satisfying the hard constraints.
enum class SolveStatus : int { kConverged = 0, kMaxIterations, kDeadline, kNumericalFailure, kInvalidProblem, kInfeasible };

constexpr const char* to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::kConverged: return "converged";
    case SolveStatus::kMaxIterations: return "max_iterations";
    case SolveStatus::kDeadline: return "deadline";
    case SolveStatus::kNumericalFailure: return "numerical_failure";
    case SolveStatus::kInvalidProblem: return "invalid_problem";
    case SolveStatus::kInfeasible: return "infeasible";
  }
  return "unknown";
}

struct SolveResult {
  SolveStatus status = SolveStatus::kInvalidProblem;
  int iterations = 0;
  double initial_cost = 0.0;  // sum of squared weighted residuals before the solve
  double final_cost = 0.0;    // and after it
  double solve_time_ms = 0.0;
  double max_constraint_violation = 0.0;
};

class Solver : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kSolver;
  [[nodiscard]] PluginKind kind() const final { return kKind; }

  [[nodiscard]] virtual SolverCapabilities capabilities() const = 0;
  virtual SolveResult solve(ProblemView& problem, const SolveOptions& options) = 0;
};

}  // namespace hanav
