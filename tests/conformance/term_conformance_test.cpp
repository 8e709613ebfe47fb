// Conformance of every `term` plugin (HOUSE_STYLE.md §8: one suite per interface, run over every
// plugin of that kind).
//
// The suite loads the plugin libraries of the build tree through the real registry
// (PluginSearchPath::standard), so a new term plugin is covered as soon as it is built. Each term is
// configured with its schema defaults, for a differential-drive and for a holonomic robot, prepared
// once with a small synthetic cycle (a 10-knot robot band, a costmap with a few lethal cells, three
// humans with predictions, two of them with human bands — one ahead, one 1.8 m away — in DualBand
// mode, one via point), and then evaluated on 50 seeded random windows placed as its signature says:
// robot, human, robot-and-human and human-pair windows alike. A term must:
//   - declare a signature within term.hpp's bounds;
//   - write exactly its declared residuals, all finite, the same on a second call, without
//     allocating (operator new is counted below), and return true;
//   - write its Jacobian only if it declares one analytic, and then agree with central differences
//     (a disagreement counts only if it persists at a nearby point, so a sample straddling a
//     penalty kink is not a failure);
//   - give finite residuals (and Jacobian) on degenerate windows: zero time steps, coincident
//     knots, knots on top of an obstacle, a human or the via point.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <numbers>
#include <ostream>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "framework/plugin_host/plugin_registry.hpp"
#include "hanav/sdk/jacobian.hpp"
#include "hanav/term.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

// ---- Allocation counting: evaluate is a hot path and must not allocate (term.hpp). -------------
// Replacing the global operator new in the test executable also replaces it for the plugin
// libraries it loads (they resolve operator new through the global scope, where the executable
// comes first); AllocationCounterSeesPluginCode checks that.
namespace {
std::atomic<long> g_allocations{0};
void* counted_allocation(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return counted_allocation(size); }
void* operator new[](std::size_t size) { return counted_allocation(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

namespace hf = hanav::framework;
using hanav::Knot;
using hanav::Term;
using hanav::TermBands;
using hanav::TermPlacement;
using hanav::TermSignature;

constexpr int kBandSize = 10;
constexpr int kWindows = 50;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kSentinel = -12345.678;  // a value no term writes by accident

// ---- The plugins of the build tree, loaded once. ------------------------------------------------
struct LoadedPlugins {
  hf::PluginRegistry registry;
  std::vector<hanav::Status> problems;
  std::vector<std::string> terms;  // names, sorted
};

LoadedPlugins& plugins() {
  static LoadedPlugins* loaded = [] {
    auto* p = new LoadedPlugins;
    p->problems = p->registry.load_search_path(hf::PluginSearchPath::standard({}));
    for (const hf::RegisteredPlugin* r : p->registry.list())
      if (r->descriptor.kind == hanav::PluginKind::kTerm) p->terms.push_back(r->descriptor.name);
    std::sort(p->terms.begin(), p->terms.end());
    return p;
  }();
  return *loaded;
}

// ---- The synthetic cycle. -------------------------------------------------------------------------
enum class Robot { kDiffDrive, kHolonomic };

void PrintTo(Robot robot, std::ostream* os) { *os << (robot == Robot::kHolonomic ? "holonomic" : "diff_drive"); }

hanav::RobotLimits robot_limits(Robot robot) {
  hanav::RobotLimits limits;  // 0.7 m/s forward, 0.2 back, 0.6 rad/s, 0.5 m/s², footprint 0.34 m
  if (robot == Robot::kHolonomic) {
    limits.max_vel_y = 0.4;
    limits.acc_lim_y = 0.4;
  }
  return limits;
}

struct SyntheticCycle {
  SyntheticCycle() {
    // The robot drives 4.5 m along +x; knots 0.5 m and 0.4 s apart (1.25 m/s: velocity
    // penalties are active).
    for (int i = 0; i < kBandSize; ++i) robot_band.push_back({0.5 * i, 0.0, 0.0, i + 1 < kBandSize ? 0.4 : 0.0});
    // Human 1 walks towards the robot 0.8 m to its left; human 2 crosses 1.8 m away. Both have
    // bands of their own (human 3, farther, has none).
    for (int i = 0; i < kBandSize; ++i)
      human_band.push_back({4.5 - 0.45 * i, 0.8, std::numbers::pi, i + 1 < kBandSize ? 0.4 : 0.0});
    for (int i = 0; i < kBandSize; ++i)
      human2_band.push_back({1.5 + 0.04 * i, -1.0 + 0.16 * i, std::numbers::pi / 2, i + 1 < kBandSize ? 0.4 : 0.0});

    hanav::GridGeometry g;
    g.size_x = 80;
    g.size_y = 50;
    g.resolution = 0.1;
    g.origin_x = -1.5;
    g.origin_y = -2.5;
    costmap.resize(g);
    for (const auto& [x, y] : {std::pair{1.55, 0.55}, std::pair{2.55, -0.45}, std::pair{3.25, 0.75},
                               std::pair{0.55, -1.45}, std::pair{-0.85, 0.05}, std::pair{4.05, -0.35}}) {
      int mx = 0;
      int my = 0;
      if (costmap.world_to_map(x, y, mx, my)) costmap.set(static_cast<unsigned>(mx), static_cast<unsigned>(my), 254);
    }
    int lethal_x = 0;
    int lethal_y = 0;
    costmap.world_to_map(1.55, 0.55, lethal_x, lethal_y);
    lethal_cell = costmap.map_to_world(lethal_x, lethal_y);

    hanav::HumanTrack h1;
    h1.id = 1;
    h1.pose = {4.5, 0.8, std::numbers::pi};
    h1.velocity = {-1.1, 0.0, 0.0};
    h1.radius = 0.3;
    h1.state = hanav::HumanState::kMoving;
    hanav::HumanTrack h2;
    h2.id = 2;
    h2.pose = {1.5, -1.0, std::numbers::pi / 2};
    h2.velocity = {0.1, 0.4, 0.0};
    h2.radius = 0.25;
    h2.state = hanav::HumanState::kMoving;
    hanav::HumanTrack h3;
    h3.id = 3;
    h3.pose = {2.0, -2.2, 0.0};
    h3.velocity = {0.3, 0.0, 0.0};
    h3.radius = 0.3;
    h3.state = hanav::HumanState::kMoving;
    world.time = 10.0;
    world.robot.pose = {0.0, 0.0, 0.0};
    world.robot.velocity = {0.3, 0.0, 0.1};
    world.goal = hanav::Pose2D{4.5, 0.0, 0.0};
    world.humans = {h1, h2, h3};
    for (const hanav::HumanTrack& h : world.humans) {
      hanav::HumanPrediction p;
      p.human_id = h.id;
      for (int i = 0; i < kBandSize; ++i) {
        const double t = 0.4 * i;
        p.path.push_back({{h.pose.x + t * h.velocity.vx, h.pose.y + t * h.velocity.vy, h.pose.theta}, h.velocity, t});
      }
      predictions.push_back(p);
    }
    via_points = {{2.0, 0.3, 0.0}};
    const std::vector<Knot>* bands[] = {&human_band, &human2_band};
    for (int b = 0; b < 2; ++b) {
      const hanav::HumanTrack& h = world.humans[static_cast<std::size_t>(b)];
      banded.push_back({h.id, h.radius, *bands[b], &predictions[static_cast<std::size_t>(b)].path, h.velocity, 1.1, h.state});
    }
  }

  hanav::TermCycle cycle(const hanav::RobotLimits& limits) const {
    hanav::TermCycle c;
    c.world = &world;
    c.costmap = &costmap;
    c.human_predictions = predictions;
    c.via_points = via_points;
    c.robot = &limits;
    c.start_velocity = world.robot.velocity;
    c.goal_velocity = {};
    c.robot_band = robot_band;
    c.penalty_epsilon = 0.05;
    c.banded_humans = banded;
    c.mode = hanav::PlanningMode::kDualBand;
    return c;
  }

  std::vector<Knot> robot_band;
  std::vector<Knot> human_band;
  std::vector<Knot> human2_band;
  std::vector<hanav::BandedHuman> banded;
  hanav::Costmap costmap;
  hanav::Point2D lethal_cell;
  hanav::WorldSnapshot world;
  std::vector<hanav::HumanPrediction> predictions;
  std::vector<hanav::Pose2D> via_points;
};

const SyntheticCycle& synthetic() {
  static const SyntheticCycle* cycle = new SyntheticCycle;
  return *cycle;
}

// ---- Windows. -------------------------------------------------------------------------------------
// The first knot indices the framework would bind a term to.
std::pair<int, int> first_index_range(const TermSignature& s, int band_size) {
  switch (s.placement) {
    case TermPlacement::kEveryWindow:
      return {0, band_size - s.window};
    case TermPlacement::kInterior:
      return {1, band_size - 1 - s.window};
    case TermPlacement::kStart:
      return {0, 0};
    case TermPlacement::kGoal:
      return {band_size - s.window, band_size - s.window};
  }
  return {0, -1};
}

bool reads_robot(const TermSignature& s) { return s.bands == TermBands::kRobot || s.bands == TermBands::kRobotAndHuman; }
bool reads_human(const TermSignature& s) { return s.bands != TermBands::kRobot; }
bool reads_human2(const TermSignature& s) { return s.bands == TermBands::kHumanPair; }

// A window as the band problem binds it: the first banded human (id 1, index 0) for human windows,
// and the second (id 2, index 1) as `human2` of human-pair windows; all bands have kBandSize knots
// with the same time steps.
struct Window {
  std::vector<Knot> robot;
  std::vector<Knot> human;
  std::vector<Knot> human2;
  hanav::TermInput input;

  void bind(int first) {
    input.robot = robot;
    input.human = human;
    input.human2 = human2;
    input.first_index = first;
    input.band_size = kBandSize;
    input.time_at_first = 0.0;
    for (int i = 0; i < first; ++i) input.time_at_first += synthetic().robot_band[static_cast<std::size_t>(i)].dt;
    input.human_id = 1;
    input.human_radius = 0.3;
    input.human_index = human.empty() ? -1 : 0;
    input.human_band_size = human.empty() ? 0 : kBandSize;
    input.human_time_at_first = human.empty() ? 0.0 : input.time_at_first;
    input.human2_index = human2.empty() ? -1 : 1;
    input.human2_id = human2.empty() ? 0 : 2;
    input.human2_radius = 0.25;
    input.human2_band_size = human2.empty() ? 0 : kBandSize;
    input.human2_time_at_first = human2.empty() ? 0.0 : input.time_at_first;
  }
};

// The band's knots of the window, each perturbed: ±0.2 m, ±0.6 rad, ΔT in [0.15, 0.8] s (the
// last knot's ΔT stays 0).
Window random_window(const TermSignature& s, std::mt19937& rng) {
  const auto [lo, hi] = first_index_range(s, kBandSize);
  const int first = std::uniform_int_distribution<int>(lo, hi)(rng);
  std::uniform_real_distribution<double> offset(-0.2, 0.2);
  std::uniform_real_distribution<double> turn(-0.6, 0.6);
  std::uniform_real_distribution<double> step(0.15, 0.8);
  const auto perturb = [&](const std::vector<Knot>& band) {
    std::vector<Knot> knots;
    for (int k = 0; k < s.window; ++k) {
      const int index = first + k;
      Knot knot = band[static_cast<std::size_t>(index)];
      knot.x += offset(rng);
      knot.y += offset(rng);
      knot.theta = hanav::normalize_angle(knot.theta + turn(rng));
      knot.dt = index + 1 < kBandSize ? step(rng) : 0.0;
      knots.push_back(knot);
    }
    return knots;
  };
  Window w;
  if (reads_robot(s)) w.robot = perturb(synthetic().robot_band);
  if (reads_human(s)) w.human = perturb(synthetic().human_band);
  if (reads_human2(s)) w.human2 = perturb(synthetic().human2_band);
  w.bind(first);
  return w;
}

// The same window with every knot moved by up to 1e-4 (to step off a penalty kink).
Window nudged(const Window& w, std::mt19937& rng) {
  std::uniform_real_distribution<double> nudge(-1e-4, 1e-4);
  Window out = w;
  for (std::vector<Knot>* band : {&out.robot, &out.human, &out.human2}) {
    for (Knot& k : *band) {
      k.x += nudge(rng);
      k.y += nudge(rng);
      k.theta += nudge(rng);
      if (k.dt > 0.0) k.dt += nudge(rng);
    }
  }
  out.bind(w.input.first_index);
  return out;
}

// Degenerate windows: every knot the same pose `at`, time steps `dt`.
Window degenerate_window(const TermSignature& s, Knot at, double dt) {
  const auto [lo, hi] = first_index_range(s, kBandSize);
  const int first = (lo + hi) / 2;
  Window w;
  for (int k = 0; k < s.window; ++k) {
    Knot knot = at;
    knot.dt = first + k + 1 < kBandSize ? dt : 0.0;
    if (reads_robot(s)) w.robot.push_back(knot);
    if (reads_human(s)) w.human.push_back(knot);
    if (reads_human2(s)) w.human2.push_back(knot);
  }
  w.bind(first);
  return w;
}

// ---- The fixture: one configured and prepared term. -----------------------------------------------
using Param = std::tuple<std::string, Robot>;

class TermConformance : public ::testing::TestWithParam<Param> {
 protected:
  void SetUp() override {
    const auto& [name, robot] = GetParam();
    host_.robot_limits = robot_limits(robot);
    limits_ = host_.robot_limits;
    ASSERT_TRUE(plugins().registry.create<Term>(name, term_)) << name;
    const hf::RegisteredPlugin* registered = plugins().registry.find(hanav::PluginKind::kTerm, name);
    ASSERT_NE(registered, nullptr);
    for (const hanav::ParamSpec& spec : registered->descriptor.schema.specs()) {
      ASSERT_TRUE(spec.default_value.has_value())
          << "term '" << name << "' has required parameter '" << spec.name
          << "': the conformance suite configures every term with its schema defaults";
    }
    const hanav::Status configured =
        term_->configure(hanav::testing::params_from_schema(registered->descriptor.schema), host_);
    ASSERT_TRUE(configured) << configured.message();
    const hanav::Status prepared = term_->prepare(synthetic().cycle(limits_));
    ASSERT_TRUE(prepared) << prepared.message();
    // The signature is read after prepare (term.hpp): it may depend on the cycle.
    signature_ = term_->signature();
    ASSERT_GE(signature_.window, 1);
    ASSERT_LE(signature_.window, hanav::kMaxTermWindow);
    ASSERT_GE(signature_.residuals, 1);
    ASSERT_LE(signature_.residuals, hanav::kMaxTermResiduals);
    const auto [lo, hi] = first_index_range(signature_, kBandSize);
    ASSERT_LE(lo, hi) << "no window of a " << kBandSize << "-knot band fits the signature";
    rng_.seed(20240611);
  }

  [[nodiscard]] int columns() const { return hanav::sdk::jacobian_columns(signature_); }

  // Evaluates with guard cells after the residuals and the Jacobian, pre-filled with NaN.
  struct Result {
    bool ok = false;
    std::vector<double> residuals;  // declared count + 4 guard cells
    std::vector<double> jacobian;   // rows x columns + 4 guard cells
    long allocations = 0;
  };
  Result evaluate(const hanav::TermInput& input, bool with_jacobian) const {
    Result r;
    const auto rows = static_cast<std::size_t>(signature_.residuals);
    r.residuals.assign(rows + 4, kSentinel);
    std::fill_n(r.residuals.begin(), rows, kNan);
    r.jacobian.assign(rows * static_cast<std::size_t>(columns()) + 4, kSentinel);
    if (signature_.analytic_jacobian) std::fill_n(r.jacobian.begin(), rows * static_cast<std::size_t>(columns()), kNan);
    const long before = g_allocations.load();
    r.ok = term_->evaluate(input, std::span<double>(r.residuals.data(), rows),
                           with_jacobian ? r.jacobian.data() : nullptr);
    r.allocations = g_allocations.load() - before;
    return r;
  }

  // Residuals of the declared count, all finite, nothing written past them.
  void expect_well_formed(const Result& r, bool with_jacobian, const std::string& where) const {
    const auto rows = static_cast<std::size_t>(signature_.residuals);
    const std::size_t entries = rows * static_cast<std::size_t>(columns());
    EXPECT_TRUE(r.ok) << where << ": evaluate returned false";
    for (std::size_t i = 0; i < rows; ++i) EXPECT_TRUE(std::isfinite(r.residuals[i])) << where << ": residual " << i;
    for (std::size_t i = rows; i < r.residuals.size(); ++i)
      EXPECT_EQ(r.residuals[i], kSentinel) << where << ": wrote past its " << rows << " residuals";
    EXPECT_EQ(r.allocations, 0) << where << ": evaluate allocated";
    if (!with_jacobian) return;
    if (signature_.analytic_jacobian) {
      for (std::size_t i = 0; i < entries; ++i)
        EXPECT_TRUE(std::isfinite(r.jacobian[i])) << where << ": Jacobian entry " << i << " (row " << i / columns()
                                                  << ", column " << i % columns() << ") not written or not finite";
      for (std::size_t i = entries; i < r.jacobian.size(); ++i)
        EXPECT_EQ(r.jacobian[i], kSentinel) << where << ": wrote past its Jacobian";
    } else {
      for (const double j : r.jacobian) EXPECT_EQ(j, kSentinel) << where << ": wrote a Jacobian it declares numeric";
    }
  }

  // Largest |analytic − numeric| relative to max(1, largest |entry|).
  [[nodiscard]] double jacobian_error(const Window& w) const {
    const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(*term_, w.input);
    if (!c.evaluated) return std::numeric_limits<double>::infinity();
    const Result r = evaluate(w.input, true);
    double scale = 1.0;
    for (std::size_t i = 0; i + 4 < r.jacobian.size(); ++i) scale = std::max(scale, std::abs(r.jacobian[i]));
    return c.max_abs_error / scale;
  }

  hanav::testing::FakeHost host_;
  hanav::RobotLimits limits_;
  hf::PluginPtr<Term> term_;
  TermSignature signature_;
  mutable std::mt19937 rng_;
};

TEST_P(TermConformance, RandomWindowsGiveFiniteResidualsOfTheDeclaredCount) {
  int nonzero = 0;
  for (int trial = 0; trial < kWindows; ++trial) {
    const Window w = random_window(signature_, rng_);
    const std::string where = "window " + std::to_string(trial) + " at knot " + std::to_string(w.input.first_index);
    const Result plain = evaluate(w.input, false);
    expect_well_formed(plain, false, where);
    const Result with_jacobian = evaluate(w.input, true);
    expect_well_formed(with_jacobian, true, where);
    // Deterministic, and the Jacobian request does not change the residuals.
    for (int i = 0; i < signature_.residuals; ++i) {
      EXPECT_EQ(plain.residuals[static_cast<std::size_t>(i)], with_jacobian.residuals[static_cast<std::size_t>(i)])
          << where << ": residual " << i;
      nonzero += plain.residuals[static_cast<std::size_t>(i)] != 0.0 ? 1 : 0;
    }
  }
  RecordProperty("nonzero_residuals", nonzero);
}

TEST_P(TermConformance, AnalyticJacobianMatchesCentralDifferences) {
  if (!signature_.analytic_jacobian) GTEST_SKIP() << "numeric Jacobian: the framework differentiates this term";
  int kinks = 0;
  for (int trial = 0; trial < kWindows; ++trial) {
    const Window w = random_window(signature_, rng_);
    const double error = jacobian_error(w);
    if (error < 1e-5) continue;
    // A sample straddling a penalty kink disagrees; a wrong derivative disagrees nearby too.
    ++kinks;
    const double nearby = jacobian_error(nudged(w, rng_));
    EXPECT_LT(nearby, 1e-5) << "window " << trial << " at knot " << w.input.first_index
                            << ": analytic and numeric Jacobians differ (relative " << error << ", nearby " << nearby
                            << "); " << hanav::sdk::check_jacobian(*term_, w.input).describe();
  }
  EXPECT_LE(kinks, kWindows / 10) << "too many samples needed a second look";
}

// Terms offering a hard-constraint form (role: constraint): finite signed values of the declared
// count and an analytic Jacobian that matches central differences.
TEST_P(TermConformance, ConstraintFormJacobianMatchesCentralDifferences) {
  const int rows = signature_.constraint_rows;
  if (rows == 0) GTEST_SKIP() << "the term offers no hard-constraint form";
  ASSERT_LE(rows, hanav::kMaxTermResiduals);
  const int cols = columns();
  int disagreements = 0;
  for (int trial = 0; trial < kWindows; ++trial) {
    Window w = random_window(signature_, rng_);
    std::vector<double> g(static_cast<std::size_t>(rows)), jac(static_cast<std::size_t>(rows * cols), kNan);
    ASSERT_TRUE(term_->evaluate_constraints(w.input, g, jac.data())) << "window " << trial;
    for (double v : g) EXPECT_TRUE(std::isfinite(v));
    for (double v : jac) ASSERT_TRUE(std::isfinite(v)) << "constraint Jacobian not fully written";
    // Central differences over every knot variable of the window (robot knots, then human knots).
    double worst = 0.0;
    int column = 0;
    for (std::vector<Knot>* band : {&w.robot, &w.human, &w.human2}) {
      for (Knot& k : *band) {
        for (double* v : {&k.x, &k.y, &k.theta, &k.dt}) {
          const double saved = *v, h = 1e-6;
          std::vector<double> gp(g.size()), gm(g.size());
          *v = saved + h;
          w.bind(w.input.first_index);
          ASSERT_TRUE(term_->evaluate_constraints(w.input, gp, nullptr));
          *v = saved - h;
          w.bind(w.input.first_index);
          ASSERT_TRUE(term_->evaluate_constraints(w.input, gm, nullptr));
          *v = saved;
          w.bind(w.input.first_index);
          for (int r = 0; r < rows; ++r) {
            const double numeric = (gp[static_cast<std::size_t>(r)] - gm[static_cast<std::size_t>(r)]) / (2 * h);
            worst = std::max(worst, std::abs(numeric - jac[static_cast<std::size_t>(r * cols + column)]) /
                                        std::max(1.0, std::abs(numeric)));
          }
          ++column;
        }
      }
    }
    if (worst > 1e-4) ++disagreements;
  }
  // Constraint forms are smooth except at a few sign and angle kinks.
  EXPECT_LE(disagreements, kWindows / 10);
}

TEST_P(TermConformance, DegenerateWindowsGiveFiniteResiduals) {
  const SyntheticCycle& s = synthetic();
  const hanav::Point2D via{s.via_points[0].x, s.via_points[0].y};
  const hanav::Point2D human{s.world.humans[0].pose.x, s.world.humans[0].pose.y};
  struct Case {
    const char* what;
    Knot at;
    double dt;
  };
  const Case cases[] = {
      {"zero time steps", {1.0, 0.2, 0.3, 0.0}, 0.0},
      {"coincident knots", {1.0, 0.2, 0.3, 0.0}, 0.4},
      {"on a lethal cell, zero time steps", {s.lethal_cell.x, s.lethal_cell.y, 0.0, 0.0}, 0.0},
      {"on a human", {human.x, human.y, 0.0, 0.0}, 0.4},
      {"on the via point", {via.x, via.y, 0.0, 0.0}, 0.4},
  };
  for (const Case& c : cases) {
    const Window w = degenerate_window(signature_, c.at, c.dt);
    expect_well_formed(evaluate(w.input, false), false, c.what);
    expect_well_formed(evaluate(w.input, true), true, c.what);
  }
  // Zero time steps with knots apart (infinite speeds if divided by naively).
  Window apart = random_window(signature_, rng_);
  for (std::vector<Knot>* band : {&apart.robot, &apart.human, &apart.human2})
    for (Knot& k : *band) k.dt = 0.0;
  apart.bind(apart.input.first_index);
  expect_well_formed(evaluate(apart.input, true), true, "zero time steps, knots apart");
}

std::string param_name(const ::testing::TestParamInfo<Param>& info) {
  return std::get<0>(info.param) + (std::get<1>(info.param) == Robot::kHolonomic ? "_holonomic" : "_diff_drive");
}

INSTANTIATE_TEST_SUITE_P(EveryTerm, TermConformance,
                         ::testing::Combine(::testing::ValuesIn(plugins().terms),
                                            ::testing::Values(Robot::kDiffDrive, Robot::kHolonomic)),
                         param_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(TermConformance);

// ---- The suite itself. ------------------------------------------------------------------------------
TEST(TermConformanceSuite, LoadsEveryPluginAndFindsTheRobotTerms) {
  std::string problems;
  for (const hanav::Status& s : plugins().problems) problems += s.message() + "\n";
  EXPECT_TRUE(plugins().problems.empty()) << problems;
  for (const char* name :
       {"velocity", "acceleration", "acceleration_start", "acceleration_goal", "kinematics_diff_drive", "time_optimal",
        "shortest_path", "obstacle", "dynamic_obstacle", "via_point"}) {
    EXPECT_NE(std::find(plugins().terms.begin(), plugins().terms.end(), name), plugins().terms.end())
        << "term plugin '" << name << "' was not found on the plugin path (the build tree's is " HANAV_PLUGIN_DIR ")";
  }
}

TEST(TermConformanceSuite, AllocationCounterSeesPluginCode) {
  // The obstacle term's prepare fills per-knot vectors: if the counter missed allocations made
  // inside plugin libraries, the "evaluate does not allocate" checks would prove nothing.
  hf::PluginPtr<Term> term;
  ASSERT_TRUE(plugins().registry.create<Term>("obstacle", term));
  hanav::testing::FakeHost host;
  const hf::RegisteredPlugin* registered = plugins().registry.find(hanav::PluginKind::kTerm, "obstacle");
  ASSERT_TRUE(term->configure(hanav::testing::params_from_schema(registered->descriptor.schema), host));
  const hanav::RobotLimits limits;
  const hanav::TermCycle cycle = synthetic().cycle(limits);
  const long before = g_allocations.load();
  ASSERT_TRUE(term->prepare(cycle));
  EXPECT_GT(g_allocations.load(), before);
}

}  // namespace
