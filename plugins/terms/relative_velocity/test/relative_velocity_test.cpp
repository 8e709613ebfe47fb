// Unit tests of the `relative_velocity` term: mission_spec.md §2.3.5's worked example (0.7 m/s at a
// static human 2 m away → cost 1.55 → e = 0.06; at 1 m → 2.4 → 0.91), receding robot, approaching
// human, the analytic Jacobian against central differences at seeded random windows, and finite
// output for degenerate knots (zero dt, robot on the human).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "relative_velocity_term.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::RelativeVelocityTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

constexpr double kEpsilon = 0.01;  // CoHAN's penalty_epsilon

struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {}) {
    const hanav::Status s =
        term.configure(hanav::testing::params_from_schema(RelativeVelocityTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
    hanav::TermCycle cycle;
    cycle.penalty_epsilon = kEpsilon;
    EXPECT_TRUE(term.prepare(cycle));
  }
  // Robot at (rx, 0) and human at (hx, 0), each moving along x at the given speed for 0.5 s.
  hanav::testing::Evaluation along_x(double rx, double rv, double hx, double hv, bool with_jacobian = false) const {
    const TermWindow w{.robot = {{rx, 0, 0, 0.5}, {rx + 0.5 * rv, 0, 0, 0}},
                       .human = {{hx, 0, std::numbers::pi, 0.5}, {hx + 0.5 * hv, 0, std::numbers::pi, 0}}};
    return evaluate(term, w.input(), with_jacobian);
  }
  hanav::testing::FakeHost host;
  RelativeVelocityTerm term;
};

TEST(RelativeVelocityTerm, SignatureAndDefaults) {
  const hanav::ParamSchema schema = RelativeVelocityTerm::schema();
  EXPECT_EQ(std::get<double>(*schema.find("rel_vel_cost_threshold")->default_value), 1.5);
  EXPECT_EQ(std::get<double>(*schema.find("weight_human_robot_rel_vel")->default_value), 5.0);
  const Fixture f;
  const hanav::TermSignature s = f.term.signature();
  EXPECT_EQ(s.bands, hanav::TermBands::kRobotAndHuman);
  EXPECT_EQ(s.window, 2);
  EXPECT_EQ(s.residuals, 1);
  EXPECT_TRUE(s.analytic_jacobian);
}

TEST(RelativeVelocityTerm, WorkedExampleOfTheSpec) {
  const Fixture f({{"weight_human_robot_rel_vel", 1.0}});
  // 0.7 m/s straight at a static human 2 m away: (0.7 · 2 + 0.7 + 1) / 2 = 1.55, e = 1.55 − 1.49.
  const auto far = f.along_x(0, 0.7, 2, 0, true);
  ASSERT_TRUE(far.ok);
  EXPECT_NEAR(far.residuals[0], 0.06, 1e-12);
  // At 1 m: (0.7 + 0.7 + 1) / 1 = 2.4, e = 0.91.
  EXPECT_NEAR(f.along_x(0, 0.7, 1, 0).residuals[0], 0.91, 1e-12);
  // d cost / d x_h,0 at 2 m: n = V·P + ‖v_r‖ + 1, cost = n / ‖P‖:
  // (V_x − cost) / ‖P‖ = (0.7 − 1.55) / 2, plus v_h,x = (x_h,1 − x_h,0)/ΔT: −(−P_x/ΔT)/‖P‖ = +4/2.
  EXPECT_NEAR(far.jacobian_at(0, 8), (0.7 - 1.55) / 2.0 + 2.0 / 0.5 / 2.0, 1e-9);
  // The default weight is CoHAN's 5: r = √5 · e.
  const Fixture cohan;
  EXPECT_NEAR(cohan.along_x(0, 0.7, 2, 0).residuals[0], std::sqrt(5.0) * 0.06, 1e-12);
}

TEST(RelativeVelocityTerm, ClosingSpeedCountsOnlyWhenApproaching) {
  const Fixture f({{"weight_human_robot_rel_vel", 1.0}});
  // Driving away at 0.7 m/s from a human 1 m behind: (0 + 0.7 + 1) / 1 = 1.7 → 0.21.
  EXPECT_NEAR(f.along_x(1, 0.7, 0, 0).residuals[0], 1.7 - 1.49, 1e-12);
  // A static robot, a human walking at it from 2 m at 1 m/s: (2 + 0 + 1) / 2 = 1.5 → 0.01.
  EXPECT_NEAR(f.along_x(0, 0, 2, -1).residuals[0], 0.01, 1e-12);
  // Static and 2 m apart: 1 / 2 = 0.5 < 1.49.
  EXPECT_EQ(f.along_x(0, 0, 2, 0).residuals[0], 0.0);
}

TEST(RelativeVelocityTerm, AnalyticJacobianMatchesCentralDifferences) {
  hanav::testing::RandomKnots random(4711);
  const Fixture f;
  int active = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double heading = random.uniform(-std::numbers::pi, std::numbers::pi);
    std::vector<Knot> robot = random.chain(2, random.uniform(0.0, 0.5), heading);
    const double gap = random.uniform(0.4, 2.5);
    const double hx = robot[0].x + gap * std::cos(heading) + random.uniform(-0.5, 0.5);
    const double hy = robot[0].y + gap * std::sin(heading) + random.uniform(-0.5, 0.5);
    std::vector<Knot> human = random.chain(2, random.uniform(0.0, 0.5), random.uniform(-3.0, 3.0));
    const double shift_x = hx - human[0].x;
    const double shift_y = hy - human[0].y;
    for (Knot& k : human) k.x += shift_x, k.y += shift_y;
    const TermWindow w{.robot = robot, .human = human};
    const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, w.input());
    ASSERT_TRUE(c.evaluated);
    EXPECT_LT(c.max_abs_error, 1e-5) << "trial " << trial << ": " << c.describe();
    active += evaluate(f.term, w.input()).residuals[0] != 0.0 ? 1 : 0;
  }
  EXPECT_GT(active, 150);
}

TEST(RelativeVelocityTerm, DegenerateKnotsGiveFiniteOutput) {
  const Fixture f;
  const std::vector<std::pair<std::vector<Knot>, std::vector<Knot>>> cases = {
      {{{1, 1, 0, 0.0}, {1.5, 1, 0, 0}}, {{3, 1, 0, 0.0}, {2.5, 1, 0, 0}}},  // zero time steps
      {{{1, 1, 0, 0.4}, {1.3, 1, 0, 0}}, {{1, 1, 0, 0.4}, {1, 1, 0, 0}}},    // robot on the human
      {{{1, 1, 0, 0.0}, {1, 1, 0, 0}}, {{1, 1, 0, 0.0}, {1, 1, 0, 0}}},      // all coincident, dt 0
  };
  for (const auto& [robot, human] : cases) {
    const TermWindow w{.robot = robot, .human = human};
    const auto e = evaluate(f.term, w.input(), true);
    EXPECT_TRUE(e.ok);
    EXPECT_TRUE(e.all_finite());
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(f.along_x(nan, 0.7, 2, 0).ok);
}

}  // namespace
