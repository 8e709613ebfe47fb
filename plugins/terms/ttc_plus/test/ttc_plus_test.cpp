// Unit tests of the `ttc_plus` term: the collision branch (the ttc term's 4.7 s head-on example),
// the near-miss branch CoHAN computes with √ of a negative f (here finite, hand-computed), static
// humans and overlap, the DualBand gate, the per-human arming that replaces CoHAN's static counters
// (conflict time, a short gap that does not reset it, a long one that does), the analytic Jacobian
// against central differences, and finite output for degenerate knots.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"
#include "ttc_plus_term.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::TtcPlusTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

constexpr double kEpsilon = 0.01;
constexpr double kPi = std::numbers::pi;

struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {{"ttcplus_timer", 0.0}}) {
    host.robot_limits.footprint_radius = 0.3;
    const hanav::Status s = term.configure(hanav::testing::params_from_schema(TtcPlusTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
    prepare(hanav::PlanningMode::kDualBand);
  }
  // The cycle: `robot` and one human band `human` (radius 0.3).
  void prepare(hanav::PlanningMode mode, std::vector<Knot> robot = {}, std::vector<Knot> human = {}) {
    robot_band = std::move(robot);
    human_band = std::move(human);
    banded.clear();
    if (!human_band.empty()) {
      hanav::BandedHuman h;
      h.id = 1;
      h.radius = 0.3;
      h.band = human_band;
      banded.push_back(h);
    }
    hanav::TermCycle cycle;
    cycle.penalty_epsilon = kEpsilon;
    cycle.mode = mode;
    cycle.robot_band = robot_band;
    cycle.banded_humans = banded;
    ASSERT_TRUE(term.prepare(cycle));
  }
  // Robot and human each at a point moving at a velocity for 0.5 s.
  hanav::testing::Evaluation at(double rx, double ry, double rvx, double rvy, double hx, double hy, double hvx,
                                double hvy, bool with_jacobian = false) const {
    const TermWindow w{.robot = {{rx, ry, 0, 0.5}, {rx + 0.5 * rvx, ry + 0.5 * rvy, 0, 0}},
                       .human = {{hx, hy, kPi, 0.5}, {hx + 0.5 * hvx, hy + 0.5 * hvy, kPi, 0}},
                       .human_radius = 0.3};
    return evaluate(term, w.input(), with_jacobian);
  }
  // The prepared bands' window at pair i.
  hanav::testing::Evaluation band_window(int i) const {
    TermWindow w{.robot = {robot_band[static_cast<std::size_t>(i)], robot_band[static_cast<std::size_t>(i) + 1]},
                 .human = {human_band[static_cast<std::size_t>(i)], human_band[static_cast<std::size_t>(i) + 1]},
                 .first_index = i};
    hanav::TermInput in = w.input();
    in.human_index = 0;
    return evaluate(term, in);
  }
  hanav::testing::FakeHost host;
  TtcPlusTerm term;
  std::vector<Knot> robot_band;
  std::vector<Knot> human_band;
  std::vector<hanav::BandedHuman> banded;
};

TEST(TtcPlusTerm, SignatureAndDefaults) {
  const hanav::ParamSchema schema = TtcPlusTerm::schema();
  EXPECT_EQ(std::get<double>(*schema.find("ttcplus_threshold")->default_value), 5.0);
  EXPECT_EQ(std::get<double>(*schema.find("ttcplus_timer")->default_value), 1.0);
  EXPECT_TRUE(std::get<bool>(*schema.find("near_miss")->default_value));
  EXPECT_TRUE(std::get<bool>(*schema.find("dual_band_only")->default_value));
  EXPECT_FALSE(std::get<bool>(*schema.find("scale")->default_value));
  EXPECT_EQ(std::get<double>(*schema.find("alpha")->default_value), 1.0);
  EXPECT_EQ(std::get<double>(*schema.find("weight_human_robot_ttcplus")->default_value), 1.0);
  const Fixture f;
  const hanav::TermSignature s = f.term.signature();
  EXPECT_EQ(s.bands, hanav::TermBands::kRobotAndHuman);
  EXPECT_EQ(s.window, 2);
  EXPECT_EQ(s.residuals, 1);
  EXPECT_TRUE(s.analytic_jacobian);
}

TEST(TtcPlusTerm, CollisionBranchIsTheTimeToCollision) {
  const Fixture f;
  // Head-on at 1 m/s each from 10 m, radii 0.3 + 0.3: ttc+ = 4.7 s, e = 5.01 − 4.7.
  EXPECT_NEAR(f.at(0, 0, 1, 0, 10, 0, -1, 0).residuals[0], 0.31, 1e-12);
  // Overlap: 0 whatever the velocities (e = 5.01), also with a static human.
  EXPECT_NEAR(f.at(0, 0, 1, 0, 0.5, 0, 0, 0).residuals[0], 5.01, 1e-12);
  // A static human on the robot's course: CoHAN requires ‖v_h‖ > 0, so +inf.
  EXPECT_EQ(f.at(0, 0, 1, 0, 3, 0, 0, 0).residuals[0], 0.0);
  // Diverging: +inf.
  EXPECT_EQ(f.at(0, 0, -1, 0, 3, 0, 1, 0).residuals[0], 0.0);
}

TEST(TtcPlusTerm, NearMissBranchIsFinite) {
  const Fixture f;
  // Human 2 m to the side: C = (10, 2), V = (2, 0), R = 0.6, f = 400 − 4 (104 − 0.36) < 0 (no contact).
  // ttc+ = (C·V)² / (‖C‖ ‖V‖³) = 400 / (√104 · 8) = 4.9029 s, e = 5.01 − 4.9029 (CoHAN: √f = NaN).
  const auto e = f.at(0, 0, 1, 0, 10, 2, -1, 0, true);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.residuals[0], 5.01 - 50.0 / std::sqrt(104.0), 1e-12);
  EXPECT_TRUE(e.all_finite());
  // The near-miss branch's gradient, and the collision branch's, against central differences.
  for (const double side : {2.0, 0.3}) {
    const TermWindow w{.robot = {{0, 0, 0, 0.5}, {0.5, 0, 0, 0}}, .human = {{10, side, kPi, 0.5}, {9.5, side, kPi, 0}}};
    const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, w.input());
    ASSERT_TRUE(c.evaluated);
    EXPECT_LT(c.max_abs_error, 1e-6) << "side " << side << ": " << c.describe();
  }
  // near_miss: false gives what CoHAN's NaN amounts to: no penalty.
  const Fixture off({{"ttcplus_timer", 0.0}, {"near_miss", false}});
  EXPECT_EQ(off.at(0, 0, 1, 0, 10, 2, -1, 0).residuals[0], 0.0);
  EXPECT_NEAR(off.at(0, 0, 1, 0, 10, 0, -1, 0).residuals[0], 0.31, 1e-12);
  // Scaled: × alpha / ‖C‖² = 3 / 104.
  const Fixture scaled({{"ttcplus_timer", 0.0}, {"scale", true}, {"alpha", 3.0}});
  EXPECT_NEAR(scaled.at(0, 0, 1, 0, 10, 2, -1, 0).residuals[0], (5.01 - 50.0 / std::sqrt(104.0)) * 3.0 / 104.0, 1e-12);
}

TEST(TtcPlusTerm, BindsOnlyInDualBandMode) {
  Fixture f;
  const std::vector<Knot> robot{{0, 0, 0, 0.4}, {0.4, 0, 0, 0}};
  const std::vector<Knot> human{{5, 0, kPi, 0.4}, {4.6, 0, kPi, 0}};
  f.prepare(hanav::PlanningMode::kSingleBand, robot, human);
  EXPECT_EQ(f.term.signature().residuals, 0);
  f.prepare(hanav::PlanningMode::kVelObs, robot, human);
  EXPECT_EQ(f.term.signature().residuals, 0);
  f.prepare(hanav::PlanningMode::kDualBand, robot, human);
  EXPECT_EQ(f.term.signature().residuals, 1);
  f.prepare(hanav::PlanningMode::kSingleBand);  // no human band: nothing to gate
  EXPECT_EQ(f.term.signature().residuals, 1);
  Fixture any({{"dual_band_only", false}});
  any.prepare(hanav::PlanningMode::kBackoff, robot, human);
  EXPECT_EQ(any.term.signature().residuals, 1);
}

// A robot band along +x at 1 m/s (0.4 s steps) and a human walking at it from x = 10, pausing
// (static segments: ttc+ = +inf) on the segments listed.
void conflict_bands(int knots, const std::vector<int>& pauses, std::vector<Knot>& robot, std::vector<Knot>& human) {
  robot.clear();
  human.clear();
  double hx = 10.0;
  for (int i = 0; i < knots; ++i) {
    const double dt = i + 1 < knots ? 0.4 : 0.0;
    robot.push_back({0.4 * i, 0, 0, dt});
    human.push_back({hx, 0, kPi, dt});
    if (std::find(pauses.begin(), pauses.end(), i) == pauses.end()) hx -= 0.4;
  }
}

TEST(TtcPlusTerm, ArmedOnceTheConflictLastsTheTimer) {
  Fixture f({});  // ttcplus_timer 1.0
  std::vector<Knot> robot, human;
  conflict_bands(8, {2}, robot, human);
  f.prepare(hanav::PlanningMode::kDualBand, robot, human);
  // Conflict time after pairs 0, 1: 0.4, 0.8 s (< 1); pair 2 a miss (0.4 s < 5 s: no reset); pair 3: 1.2 s.
  EXPECT_FALSE(f.term.armed(0, 0));
  EXPECT_FALSE(f.term.armed(0, 1));
  EXPECT_FALSE(f.term.armed(0, 2));
  EXPECT_TRUE(f.term.armed(0, 3));
  EXPECT_TRUE(f.term.armed(0, 6));
  EXPECT_FALSE(f.term.armed(1, 3));  // no such band
  EXPECT_FALSE(f.term.armed(0, 7));  // no such pair
  // Unarmed windows give 0 even on a collision course; armed ones the penalty.
  EXPECT_EQ(f.band_window(1).residuals[0], 0.0);
  EXPECT_GT(f.band_window(3).residuals[0], 0.0);
}

TEST(TtcPlusTerm, ALongMissResetsTheConflictTime) {
  Fixture f({{"ttcplus_timer", 0.5}});
  std::vector<Knot> robot, human;
  conflict_bands(12, {2, 3, 4, 5, 6, 7, 8}, robot, human);  // 7 misses: 2.8 s >= 5 · 0.5
  f.prepare(hanav::PlanningMode::kDualBand, robot, human);
  EXPECT_FALSE(f.term.armed(0, 0));  // 0.4 s
  EXPECT_TRUE(f.term.armed(0, 1));   // 0.8 s
  EXPECT_FALSE(f.term.armed(0, 9));  // reset at pair 8: 0.4 s again (1.2 s without the reset)
  EXPECT_TRUE(f.term.armed(0, 10));  // 0.8 s
}

TEST(TtcPlusTerm, AnalyticJacobianMatchesCentralDifferences) {
  hanav::testing::RandomKnots random(777);
  int disagreements = 0;
  int active = 0;
  for (const bool scale : {false, true}) {
    const Fixture f({{"ttcplus_timer", 0.0}, {"scale", scale}});
    for (int trial = 0; trial < 200; ++trial) {
      const double heading = random.uniform(-kPi, kPi);
      const double gap = random.uniform(1.0, 4.0);
      std::vector<Knot> robot = random.chain(2, random.uniform(0.1, 0.5), heading);
      const double hx = robot[0].x + gap * std::cos(heading) + random.uniform(-1.0, 1.0);
      const double hy = robot[0].y + gap * std::sin(heading) + random.uniform(-1.0, 1.0);
      const double step = random.uniform(0.05, 0.5);
      std::vector<Knot> human{random.knot(hx, hy),
                              random.knot(hx - step * std::cos(heading), hy - step * std::sin(heading))};
      robot[1].dt = human[1].dt = 0.0;
      const TermWindow w{.robot = robot, .human = human};
      const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, w.input());
      ASSERT_TRUE(c.evaluated);
      const auto e = evaluate(f.term, w.input(), true);
      double largest = 1.0;
      for (const double j : e.jacobian) largest = std::max(largest, std::abs(j));
      // ttc+ jumps where the branches meet (f = 0) and at the penalty's threshold: a sample there may
      // straddle it; a wrong derivative would disagree almost everywhere.
      if (c.max_abs_error / largest > 1e-5) ++disagreements;
      active += e.residuals[0] != 0.0 ? 1 : 0;
    }
  }
  EXPECT_LE(disagreements, 4);
  EXPECT_GT(active, 150);
}

TEST(TtcPlusTerm, DegenerateKnotsGiveFiniteOutput) {
  for (const bool scale : {false, true}) {
    const Fixture f({{"ttcplus_timer", 0.0}, {"scale", scale}});
    const std::vector<std::pair<std::vector<Knot>, std::vector<Knot>>> cases = {
        {{{1, 1, 0, 0.0}, {1.5, 1, 0, 0}}, {{3, 1, kPi, 0.0}, {2.5, 1, kPi, 0}}},  // zero time steps
        {{{1, 1, 0, 0.4}, {1, 1, 0, 0}}, {{1, 1, 0, 0.4}, {1, 1, 0, 0}}},          // all coincident
        {{{1, 1, 0, 0.0}, {1.2, 1, 0, 0}}, {{1, 1, 0, 0.0}, {1.1, 1, 0, 0}}},      // robot on the human, dt 0
        {{{0, 0, 0, 0.5}, {1, 0, 0, 0}}, {{10, 0.6, 0, 0.5}, {9.9, 0.6, 0, 0}}},   // grazing (f ≈ 0)
    };
    for (const auto& [robot, human] : cases) {
      const TermWindow w{.robot = robot, .human = human};
      const auto e = evaluate(f.term, w.input(), true);
      EXPECT_TRUE(e.ok);
      EXPECT_TRUE(e.all_finite());
    }
  }
  const Fixture f;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(f.at(0, nan, 1, 0, 10, 0, -1, 0).ok);
}

}  // namespace
