// kind `term`: one cost or constraint term of the timed-elastic-band problem.
//
// What it is for: a term reads a few consecutive knots of one band (the robot's, or a human's), or
// of the robot band and a human band at the same index, and writes residuals. The framework
// (framework/optim) binds the term to every window it applies to, multiplies residuals by the
// square root of the weight so the cost is weight * r^2 as in TEB (mission_spec.md §1.2), and hands
// the problem to a solver. Weight, enable flag and role (penalty or hard constraint) come from YAML,
// not from the term.
//
// A knot is (x, y, theta, dt): dt is the time step from this knot to the next (the last knot's dt
// is 0 and fixed). The Jacobian block is row-major: `signature().residuals` rows, and one column per
// knot variable of the window, robot knots first, then human knots, then the second human's knots
// (kHumanPair), each (x, y, theta, dt).
//
// Human bands (HATEB, mission_spec.md §2.1): human knot i is paired with robot knot i (index-based
// time alignment); a kRobotAndHuman or kHumanPair window reads the same indices in both bands, up to
// the shorter band. `TermCycle::banded_humans` describes every human band of the cycle, and
// `TermInput::human_index` says which one a window reads.
//
//   class TimeOptimal final : public Term {
//     TermSignature signature() const override { return {.window = 2, .residuals = 1}; }
//     bool evaluate(const TermInput& in, std::span<double> r, double* jac) const override {
//       r[0] = in.robot[0].dt;
//       if (jac) { std::fill_n(jac, 8, 0.0); jac[3] = 1.0; }   // d r0 / d dt_0
//       return true;
//     }
//   };
//
// Lifecycle: configure -> {prepare(cycle), signature(), evaluate*}* . `prepare` is cold: it runs
// before every (re)build of the problem, i.e. at each outer iteration after the band was resized,
// with `cycle.robot_band` the current band; it may allocate (e.g. collect obstacle points near the
// band and associate them with knots by index). `signature()` is read after each prepare. `evaluate` is hot: no allocation, no throw,
// no logging; it returns false on a numeric failure (NaN), and must return finite residuals for
// degenerate knots (zero dt, coincident poses).
#pragma once

#include <cstdint>
#include <span>

#include "hanav/costmap.hpp"
#include "hanav/plugin.hpp"
#include "hanav/world.hpp"

namespace hanav {

struct Knot {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  double dt = 0.0;
};
inline constexpr int kKnotSize = 4;

enum class TermBands : std::uint8_t {
  kRobot = 0,      // windows of the robot band
  kHuman,          // windows of each human band
  kRobotAndHuman,  // the robot band and one human band at the same indices
  kHumanPair,      // two human bands at the same indices, every unordered pair once (ABI 1.1)
};

enum class TermPlacement : std::uint8_t {
  kEveryWindow = 0,  // every window of `window` consecutive knots
  kInterior,         // windows that touch neither the fixed start nor the fixed goal knot
  kStart,            // only the window beginning at knot 0
  kGoal,             // only the window ending at the last knot
};

inline constexpr int kMaxTermWindow = 4;      // knots per band a term may read
inline constexpr int kMaxTermResiduals = 16;  // residuals per window

struct TermSignature {
  TermBands bands = TermBands::kRobot;
  int window = 1;      // consecutive knots read, 1..kMaxTermWindow
  int residuals = 1;   // residuals per window, 1..kMaxTermResiduals; may change after prepare(), and
                       // may then be 0: the term binds no window this cycle (penalty role only)
  TermPlacement placement = TermPlacement::kEveryWindow;
  bool analytic_jacobian = false;  // false: the framework differentiates numerically
  // Rows of the signed hard-constraint form offered by evaluate_constraints (0: none; a pipeline
  // may then not give this term `role: constraint`). 0..kMaxTermResiduals.
  int constraint_rows = 0;
};

// A human planned jointly with the robot this cycle: one human band (ABI 1.1).
struct BandedHuman {
  int id = 0;
  double radius = 0.3;                    // m
  std::span<const Knot> band;             // the human band as initialised this cycle
  const TimedPath* prediction = nullptr;  // the prediction the band was initialised from (t from now)
  Twist2D start_velocity;                 // map-frame velocity (vx, vy, omega) at the band's start
  double nominal_speed = 0.0;             // m/s, moving average of the tracked speed (CoHAN floors it at 0.3)
  HumanState state = HumanState::kUnknown;
};

// Per-cycle data a term may precompute from (valid during `prepare` only).
struct TermCycle {
  const WorldSnapshot* world = nullptr;
  const Costmap* costmap = nullptr;                      // local costmap; may be null
  std::span<const HumanPrediction> human_predictions;    // predicted humans (dynamic obstacles)
  std::span<const Pose2D> via_points;
  const RobotLimits* robot = nullptr;
  Twist2D start_velocity;                                // measured robot velocity (body frame)
  Twist2D goal_velocity;                                 // desired velocity at the goal
  std::span<const Knot> robot_band;                      // the band as initialised this cycle
  double penalty_epsilon = 0.1;                          // the band planner's safety margin (TEB)
  // ABI 1.1: the human bands of this cycle, in band order (TermInput::human_index indexes it), and
  // the planning mode. `human_predictions` holds every predicted human, with a band or without.
  std::span<const BandedHuman> banded_humans;
  PlanningMode mode = PlanningMode::kSingleBand;
};

struct TermInput {
  std::span<const Knot> robot;  // `window` robot knots (empty for kHuman terms)
  std::span<const Knot> human;  // `window` human knots (empty for kRobot terms)
  int first_index = 0;          // index of the first knot of the window in its band
  int band_size = 0;            // knots in the band
  double time_at_first = 0.0;   // s, sum of dt before the window (fixed when the problem is built)
  int human_id = 0;             // for human windows
  double human_radius = 0.3;
  // ABI 1.1. For windows that read a human band: which one (index in TermCycle::banded_humans), its
  // size and the time of the window's first knot in it (robot windows: -1, 0, 0). For kHuman
  // windows these equal band_size and time_at_first.
  int human_index = -1;
  int human_band_size = 0;
  double human_time_at_first = 0.0;
  // kHumanPair windows: the second human band (the first is `human`), otherwise empty / -1.
  std::span<const Knot> human2;
  int human2_index = -1;
  int human2_id = 0;
  double human2_radius = 0.3;
  int human2_band_size = 0;
  double human2_time_at_first = 0.0;
};

class Term : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::kTerm;
  [[nodiscard]] PluginKind kind() const final { return kKind; }

  [[nodiscard]] virtual TermSignature signature() const = 0;
  // Cold, once per cycle before the problem is built. Default: nothing to precompute.
  virtual Status prepare(const TermCycle& /*cycle*/) { return Status::ok(); }
  // Hot. `residuals.size() == signature().residuals`. `jacobian` is null or points at
  // residuals x (kKnotSize * window * bands read) doubles, row-major; written only if analytic.
  virtual bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const = 0;
  // Hot, optional: the term as hard constraints g(x) <= 0, signed (negative inside the limits, e.g.
  // v - v_max), so that constrained solvers see a smooth boundary; used for `role: constraint`.
  // `g.size() == signature().constraint_rows`; the Jacobian (same layout as evaluate) is analytic
  // and written whenever `jacobian` is not null. Default: not offered.
  virtual bool evaluate_constraints(const TermInput& /*input*/, std::span<double> /*g*/, double* /*jacobian*/) const {
    return false;
  }
};

}  // namespace hanav
