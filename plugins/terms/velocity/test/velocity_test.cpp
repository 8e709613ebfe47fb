// Unit tests of the `velocity` term: zero inside the limits, hand-computed penalties outside them
// (forward, backward, turning, sideways), the variant choice, the analytic Jacobian against central
// differences at seeded random knots, and finite output for degenerate knots.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"
#include "velocity_term.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::VelocityTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

constexpr double kEpsilon = 0.1;

// Limits of the tests: forward 0.7, backward 0.2, turn 0.6 (so the allowed bands shrunk by ε are
// [-0.1, 0.6] m/s and [-0.5, 0.5] rad/s); holonomic robots also strafe at 0.4 m/s.
struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {}, bool holonomic = false) {
    host.robot_limits.max_vel_x = 0.7;
    host.robot_limits.max_vel_x_backwards = 0.2;
    host.robot_limits.max_vel_theta = 0.6;
    host.robot_limits.max_vel_y = holonomic ? 0.4 : 0.0;
    const hanav::Status s = term.configure(hanav::testing::params_from_schema(VelocityTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
    hanav::TermCycle cycle;
    cycle.penalty_epsilon = kEpsilon;
    EXPECT_TRUE(term.prepare(cycle));
  }
  hanav::testing::Evaluation at(Knot a, Knot b, bool with_jacobian = false) const {
    const TermWindow w{.robot = {a, b}};
    return evaluate(term, w.input(), with_jacobian);
  }
  hanav::testing::FakeHost host;
  VelocityTerm term;
};

TEST(VelocityTerm, SchemaDefaultsAreTebWeights) {
  const hanav::ParamSchema schema = VelocityTerm::schema();
  EXPECT_EQ(std::get<std::string>(*schema.find("variant")->default_value), "auto");
  EXPECT_EQ(std::get<double>(*schema.find("weight_x")->default_value), 2.0);
  EXPECT_EQ(std::get<double>(*schema.find("weight_y")->default_value), 2.0);
  EXPECT_EQ(std::get<double>(*schema.find("weight_theta")->default_value), 1.0);
  EXPECT_FALSE(std::get<bool>(*schema.find("exact_arc_length")->default_value));
}

TEST(VelocityTerm, AutoVariantFollowsTheRobotsSidewaysLimit) {
  const Fixture diff;
  EXPECT_EQ(diff.term.variant(), VelocityTerm::Variant::kDiffDrive);
  EXPECT_EQ(diff.term.signature().residuals, 2);
  const Fixture holo({}, /*holonomic=*/true);
  EXPECT_EQ(holo.term.variant(), VelocityTerm::Variant::kHolonomic);
  EXPECT_EQ(holo.term.signature().residuals, 3);
  const Fixture forced({{"variant", std::string("diff_drive")}}, /*holonomic=*/true);
  EXPECT_EQ(forced.term.variant(), VelocityTerm::Variant::kDiffDrive);
  const Fixture forced_holo({{"variant", std::string("holonomic")}});
  EXPECT_EQ(forced_holo.term.variant(), VelocityTerm::Variant::kHolonomic);

  const hanav::TermSignature s = diff.term.signature();
  EXPECT_EQ(s.bands, hanav::TermBands::kRobot);
  EXPECT_EQ(s.window, 2);
  EXPECT_EQ(s.placement, hanav::TermPlacement::kEveryWindow);
  EXPECT_TRUE(s.analytic_jacobian);
}

TEST(VelocityTerm, ZeroWithinTheLimits) {
  const Fixture f;
  for (const auto& [a, b] : {std::pair<Knot, Knot>{{0, 0, 0, 1.0}, {0.5, 0, 0, 0}},       // 0.5 m/s forward
                             std::pair<Knot, Knot>{{0, 0, 0, 1.0}, {-0.05, 0, 0.4, 0}},   // slow back, turning
                             std::pair<Knot, Knot>{{1, 1, 2.0, 0.5}, {1, 1, 1.8, 0}}}) {  // turning on the spot
    const auto e = f.at(a, b, true);
    ASSERT_TRUE(e.ok);
    EXPECT_EQ(e.residuals[0], 0.0);
    EXPECT_EQ(e.residuals[1], 0.0);
    for (const double j : e.jacobian) EXPECT_EQ(j, 0.0);
  }
}

TEST(VelocityTerm, ForwardSpeedAboveTheLimit) {
  const Fixture f;
  // 0.5 m in 0.5 s straight ahead: v = 1 * fast_sigmoid(100 * 0.5) = 50/51 m/s.
  const auto e = f.at({0, 0, 0, 0.5}, {0.5, 0, 0.2, 0}, true);
  ASSERT_TRUE(e.ok);
  const double v = 50.0 / 51.0;
  EXPECT_NEAR(e.residuals[0], std::sqrt(2.0) * (v - 0.6), 1e-12);
  EXPECT_EQ(e.residuals[1], 0.0);  // ω = 0.4 rad/s
  // dr0/d dt0 = √2 * (-v / dt).
  EXPECT_NEAR(e.jacobian_at(0, 3), std::sqrt(2.0) * (-v / 0.5), 1e-9);
}

TEST(VelocityTerm, BackwardSpeedBeyondTheLimit) {
  const Fixture f;
  // 0.5 m backwards in 1 s: v = -0.5 * 50/51; the bound is -0.2 + ε = -0.1.
  const auto e = f.at({0, 0, 0, 1.0}, {-0.5, 0, 0, 0});
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.residuals[0], std::sqrt(2.0) * (0.5 * 50.0 / 51.0 - 0.1), 1e-12);
}

TEST(VelocityTerm, TurnRateBeyondTheLimitBothWays) {
  const Fixture f({{"weight_theta", 4.0}});
  const auto left = f.at({0, 0, 0, 1.0}, {0, 0, 1.0, 0});
  EXPECT_NEAR(left.residuals[1], 2.0 * (1.0 - 0.5), 1e-12);
  const auto right = f.at({0, 0, 0, 0.5}, {0, 0, -0.5, 0});  // -1 rad/s
  EXPECT_NEAR(right.residuals[1], 2.0 * (1.0 - 0.5), 1e-12);
  // The heading change is normalised: 3.0 -> -3.0 is a turn of 2π - 6 rad (0.28), not -6 rad.
  const auto wrap = f.at({0, 0, 3.0, 0.25}, {0, 0, -3.0, 0});
  EXPECT_NEAR(wrap.residuals[1], 2.0 * ((2.0 * std::numbers::pi - 6.0) / 0.25 - 0.5), 1e-12);
}

TEST(VelocityTerm, HolonomicBoundsSidewaysSpeedWithoutEpsilon) {
  const Fixture f({}, /*holonomic=*/true);
  // Heading +x, moving +y at 0.6 m/s: vy = 0.6 > 0.4 (no ε on vy), vx = 0.
  const auto e = f.at({0, 0, 0, 1.0}, {0, 0.6, 0, 0});
  ASSERT_TRUE(e.ok);
  ASSERT_EQ(e.residuals.size(), 3u);
  EXPECT_NEAR(e.residuals[0], 0.0, 1e-15);
  EXPECT_NEAR(e.residuals[1], std::sqrt(2.0) * 0.2, 1e-12);
  EXPECT_EQ(e.residuals[2], 0.0);
  // Heading +y, the same motion is forward: vx = 0.6 is inside [-0.1, 0.6].
  const auto forward = f.at({0, 0, std::numbers::pi / 2, 1.0}, {0, 0.6, std::numbers::pi / 2, 0});
  EXPECT_EQ(forward.residuals[0], 0.0);
  EXPECT_NEAR(forward.residuals[1], 0.0, 1e-12);
  // Forward at 0.8 m/s: vx = 0.8 exceeds 0.7 - ε.
  const auto fast = f.at({0, 0, 0, 0.5}, {0.4, 0, 0, 0});
  EXPECT_NEAR(fast.residuals[0], std::sqrt(2.0) * (0.8 - 0.6), 1e-12);
}

TEST(VelocityTerm, ExactArcLengthIsLongerThanTheChord) {
  const Fixture chord;
  const Fixture arc({{"exact_arc_length", true}});
  // A quarter circle of radius 1 in 2 s: chord √2, arc π/2.
  const Knot a{0, 0, 0, 2.0};
  const Knot b{1, 1, std::numbers::pi / 2, 0};
  const double sign = 100.0 / 101.0;  // fast_sigmoid(100 * 1)
  EXPECT_NEAR(chord.at(a, b).residuals[0], std::sqrt(2.0) * (std::sqrt(2.0) / 2.0 * sign - 0.6), 1e-12);
  EXPECT_NEAR(arc.at(a, b).residuals[0], std::sqrt(2.0) * (std::numbers::pi / 4.0 * sign - 0.6), 1e-12);
}

TEST(VelocityTerm, AnalyticJacobianMatchesCentralDifferences) {
  hanav::testing::RandomKnots random(4242);
  int checked = 0;
  int active = 0;
  for (const bool holonomic : {false, true}) {
    for (const bool exact : {false, true}) {
      const Fixture f({{"exact_arc_length", exact}}, holonomic);
      for (int trial = 0; trial < 150; ++trial) {
        const TermWindow w{.robot = random.chain(2, random.uniform(0.0, 0.5), random.uniform(-3.0, 3.0))};
        const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, w.input());
        ASSERT_TRUE(c.evaluated);
        EXPECT_LT(c.max_abs_error, 1e-6) << "holonomic " << holonomic << " exact " << exact << " trial " << trial
                                         << ": " << c.describe();
        const auto e = evaluate(f.term, w.input());
        for (const double r : e.residuals) active += r != 0.0 ? 1 : 0;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 600);
  EXPECT_GT(active, 300);  // the penalties were active often enough to mean something
}

TEST(VelocityTerm, DegenerateKnotsGiveFiniteOutput) {
  for (const bool holonomic : {false, true}) {
    const Fixture f({{"exact_arc_length", true}}, holonomic);
    for (const auto& [a, b] : {std::pair<Knot, Knot>{{1, 1, 0.3, 0.0}, {1.5, 1, 0.5, 0}},    // dt = 0
                               std::pair<Knot, Knot>{{1, 1, 0.3, 0.4}, {1, 1, 0.3, 0}},      // coincident
                               std::pair<Knot, Knot>{{1, 1, 0.3, 0.0}, {1, 1, 0.3, 0}},      // both
                               std::pair<Knot, Knot>{{1, 1, 0.3, -0.2}, {2, 1, 0.3, 0}}}) {  // negative dt
      const auto e = f.at(a, b, true);
      EXPECT_TRUE(e.ok);
      EXPECT_TRUE(e.all_finite());
    }
  }
}

TEST(VelocityTerm, NanInputIsANumericFailure) {
  const Fixture f;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(f.at({0, 0, 0, 1.0}, {nan, 0, 0, 0}).ok);
}

TEST(VelocityTerm, RefusesNegativeRobotLimits) {
  hanav::testing::FakeHost host;
  host.robot_limits.max_vel_theta = -1.0;
  VelocityTerm term;
  EXPECT_FALSE(term.configure(hanav::testing::params_from_schema(VelocityTerm::schema()), host));
}

}  // namespace
