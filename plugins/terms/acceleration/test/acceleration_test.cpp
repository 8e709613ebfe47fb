// Unit tests of the `acceleration`, `acceleration_start` and `acceleration_goal` terms: signatures,
// zero at constant velocity, hand-computed penalties (interior factor 2, boundary without it, the
// start and goal velocities from the cycle), the holonomic variant, the analytic Jacobian against
// central differences at seeded random knots, finite output for degenerate knots, and the same
// results whatever order the windows are evaluated in.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "acceleration_term.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::AccelerationPart;
using hanav::plugins::AccelerationTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

constexpr double kEpsilon = 0.1;

std::unique_ptr<AccelerationTerm> make(AccelerationPart part) {
  switch (part) {
    case AccelerationPart::kInterior:
      return std::make_unique<hanav::plugins::AccelerationInteriorTerm>();
    case AccelerationPart::kStart:
      return std::make_unique<hanav::plugins::AccelerationStartTerm>();
    case AccelerationPart::kGoal:
      return std::make_unique<hanav::plugins::AccelerationGoalTerm>();
  }
  return nullptr;
}

// Limits: acc_lim_x = acc_lim_theta = 0.5, so with ε = 0.1 the allowed band is [-0.4, 0.4].
// Holonomic robots: max_vel_y 0.4, acc_lim_y 0.5.
struct Fixture {
  Fixture(AccelerationPart part, std::initializer_list<hanav::testing::ParamOverride> overrides = {},
          bool holonomic = false, hanav::Twist2D start = {}, hanav::Twist2D goal = {})
      : term(make(part)) {
    host.robot_limits.acc_lim_x = 0.5;
    host.robot_limits.acc_lim_theta = 0.5;
    host.robot_limits.max_vel_y = holonomic ? 0.4 : 0.0;
    host.robot_limits.acc_lim_y = holonomic ? 0.5 : 0.0;
    const hanav::Status s =
        term->configure(hanav::testing::params_from_schema(AccelerationTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
    hanav::TermCycle cycle;
    cycle.penalty_epsilon = kEpsilon;
    cycle.start_velocity = start;
    cycle.goal_velocity = goal;
    EXPECT_TRUE(term->prepare(cycle));
  }
  hanav::testing::Evaluation at(std::vector<Knot> knots, bool with_jacobian = false) const {
    const TermWindow w{.robot = std::move(knots)};
    return evaluate(*term, w.input(), with_jacobian);
  }
  hanav::testing::FakeHost host;
  std::unique_ptr<AccelerationTerm> term;
};

TEST(AccelerationTerm, ThreePartsThreeSignatures) {
  const Fixture interior(AccelerationPart::kInterior);
  const Fixture start(AccelerationPart::kStart);
  const Fixture goal(AccelerationPart::kGoal);
  EXPECT_EQ(interior.term->signature().window, 3);
  EXPECT_EQ(interior.term->signature().placement, hanav::TermPlacement::kEveryWindow);
  EXPECT_EQ(start.term->signature().window, 2);
  EXPECT_EQ(start.term->signature().placement, hanav::TermPlacement::kStart);
  EXPECT_EQ(goal.term->signature().window, 2);
  EXPECT_EQ(goal.term->signature().placement, hanav::TermPlacement::kGoal);
  for (const Fixture* f : {&interior, &start, &goal}) {
    EXPECT_EQ(f->term->signature().residuals, 2);
    EXPECT_TRUE(f->term->signature().analytic_jacobian);
    EXPECT_EQ(f->term->signature().bands, hanav::TermBands::kRobot);
  }
}

TEST(AccelerationTerm, AutoVariantNeedsSidewaysSpeedAndAcceleration) {
  EXPECT_EQ(Fixture(AccelerationPart::kInterior, {}, true).term->variant(), AccelerationTerm::Variant::kHolonomic);
  EXPECT_EQ(Fixture(AccelerationPart::kInterior, {}, true).term->signature().residuals, 3);
  EXPECT_EQ(Fixture(AccelerationPart::kInterior).term->variant(), AccelerationTerm::Variant::kDiffDrive);
  // max_vel_y > 0 but acc_lim_y == 0: CoHAN uses the non-holonomic edge.
  hanav::testing::FakeHost host;
  host.robot_limits.max_vel_y = 0.4;
  host.robot_limits.acc_lim_y = 0.0;
  hanav::plugins::AccelerationInteriorTerm term;
  ASSERT_TRUE(term.configure(hanav::testing::params_from_schema(AccelerationTerm::schema()), host));
  EXPECT_EQ(term.variant(), AccelerationTerm::Variant::kDiffDrive);
  EXPECT_EQ(Fixture(AccelerationPart::kGoal, {{"variant", std::string("holonomic")}}).term->variant(),
            AccelerationTerm::Variant::kHolonomic);
}

TEST(AccelerationTerm, ZeroAtConstantVelocity) {
  const Fixture f(AccelerationPart::kInterior);
  const auto e = f.at({{0, 0, 0, 1.0}, {0.5, 0, 0.1, 1.0}, {1.0, 0, 0.2, 0}}, true);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.residuals[0], 0.0, 1e-15);
  EXPECT_EQ(e.residuals[1], 0.0);
  for (const double j : e.jacobian) EXPECT_EQ(j, 0.0);
  // Start and goal at the band's own velocities.
  const Fixture start(AccelerationPart::kStart, {}, false, {0.5 * 50.0 / 51.0, 0.0, 0.2});
  EXPECT_NEAR(start.at({{0, 0, 0, 1.0}, {0.5, 0, 0.2, 0}}).residuals[0], 0.0, 1e-12);
  EXPECT_NEAR(start.at({{0, 0, 0, 1.0}, {0.5, 0, 0.2, 0}}).residuals[1], 0.0, 1e-12);
}

TEST(AccelerationTerm, InteriorHandComputed) {
  const Fixture f(AccelerationPart::kInterior);
  // v1 = 0.2 * fast_sigmoid(10) = 0.2 * 10/11, v2 = 1 * 50/51; a = 2 (v2 - v1) / (0.5 + 0.5).
  // ω1 = 0, ω2 = 1.2; α = 2 * 1.2 / 1 = 2.4.
  const auto e = f.at({{0, 0, 0, 0.5}, {0.1, 0, 0, 0.5}, {0.6, 0, 0.6, 0}});
  ASSERT_TRUE(e.ok);
  const double a = 2.0 * (50.0 / 51.0 - 0.2 * 10.0 / 11.0);
  EXPECT_NEAR(e.residuals[0], a - 0.4, 1e-12);
  EXPECT_NEAR(e.residuals[1], 2.4 - 0.4, 1e-12);
  // Braking is penalised symmetrically.
  const auto brake = f.at({{0.6, 0, 0, 0.5}, {1.1, 0, 0, 0.5}, {1.2, 0, 0, 0}});
  EXPECT_NEAR(brake.residuals[0], a - 0.4, 1e-12);
}

TEST(AccelerationTerm, StartUsesTheMeasuredVelocityWithoutFactorTwo) {
  const Fixture f(AccelerationPart::kStart, {{"weight_x", 4.0}}, false, {0.6, 0.0, 0.5});
  // v2 = 0.2 * 10/11; a = (v2 - 0.6) / 0.5. ω2 = 0; α = (0 - 0.5) / 0.5 = -1.
  const auto e = f.at({{0, 0, 0, 0.5}, {0.1, 0, 0, 0}});
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.residuals[0], 2.0 * ((0.6 - 0.2 * 10.0 / 11.0) / 0.5 - 0.4), 1e-12);
  EXPECT_NEAR(e.residuals[1], 1.0 - 0.4, 1e-12);
}

TEST(AccelerationTerm, GoalUsesTheGoalVelocity) {
  const Fixture stop(AccelerationPart::kGoal);
  // v1 = 50/51; a = (0 - v1) / 0.5.
  const auto e = stop.at({{0, 0, 0, 0.5}, {0.5, 0, 0, 0}});
  EXPECT_NEAR(e.residuals[0], 2.0 * 50.0 / 51.0 - 0.4, 1e-12);
  const Fixture moving(AccelerationPart::kGoal, {}, false, {}, {50.0 / 51.0, 0.0, 0.0});
  EXPECT_NEAR(moving.at({{0, 0, 0, 0.5}, {0.5, 0, 0, 0}}).residuals[0], 0.0, 1e-12);
}

TEST(AccelerationTerm, HolonomicSidewaysAcceleration) {
  const Fixture f(AccelerationPart::kInterior, {}, true);
  // vy1 = 0.1, vy2 = 0.7 (heading +x, moving +y); a_y = 2 * 0.6 / 2 = 0.6.
  const auto e = f.at({{0, 0, 0, 1.0}, {0, 0.1, 0, 1.0}, {0, 0.8, 0, 0}});
  ASSERT_TRUE(e.ok);
  ASSERT_EQ(e.residuals.size(), 3u);
  EXPECT_NEAR(e.residuals[0], 0.0, 1e-15);
  EXPECT_NEAR(e.residuals[1], 0.6 - 0.4, 1e-12);
  EXPECT_EQ(e.residuals[2], 0.0);
  // Start: measured vy = 0.5, first segment vy = 0; a_y = -0.5 / 0.5 = -1.
  const Fixture start(AccelerationPart::kStart, {}, true, {0.0, 0.5, 0.0});
  EXPECT_NEAR(start.at({{0, 0, 0, 0.5}, {0, 0, 0, 0}}).residuals[1], 1.0 - 0.4, 1e-12);
  // Goal: last segment vx = 0.5 in its own frame (heading +y, moving +y), goal vx = 0.
  const Fixture goal(AccelerationPart::kGoal, {}, true);
  const auto g = goal.at({{0, 0, std::numbers::pi / 2, 1.0}, {0, 0.5, 0, 0}});
  EXPECT_NEAR(g.residuals[0], 0.5 - 0.4, 1e-12);
  EXPECT_NEAR(g.residuals[1], 0.0, 1e-12);
}

TEST(AccelerationTerm, AnalyticJacobianMatchesCentralDifferences) {
  hanav::testing::RandomKnots random(99);
  int checked = 0;
  int active = 0;
  for (const AccelerationPart part : {AccelerationPart::kInterior, AccelerationPart::kStart, AccelerationPart::kGoal}) {
    for (const bool holonomic : {false, true}) {
      for (const bool exact : {false, true}) {
        const hanav::Twist2D start{random.uniform(-0.3, 0.8), random.uniform(-0.3, 0.3), random.uniform(-1, 1)};
        const hanav::Twist2D goal{random.uniform(-0.3, 0.8), random.uniform(-0.3, 0.3), random.uniform(-1, 1)};
        const Fixture f(part, {{"exact_arc_length", exact}, {"weight_y", 3.0}}, holonomic, start, goal);
        const int window = f.term->signature().window;
        for (int trial = 0; trial < 60; ++trial) {
          const TermWindow w{.robot = random.chain(window, random.uniform(0.0, 0.5), random.uniform(-3.0, 3.0))};
          const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(*f.term, w.input());
          ASSERT_TRUE(c.evaluated);
          EXPECT_LT(c.max_abs_error, 2e-6) << "part " << static_cast<int>(part) << " holonomic " << holonomic
                                           << " exact " << exact << " trial " << trial << ": " << c.describe();
          for (const double r : evaluate(*f.term, w.input()).residuals) active += r != 0.0 ? 1 : 0;
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, 720);
  EXPECT_GT(active, 400);
}

TEST(AccelerationTerm, DegenerateKnotsGiveFiniteOutput) {
  for (const AccelerationPart part : {AccelerationPart::kInterior, AccelerationPart::kStart, AccelerationPart::kGoal}) {
    for (const bool holonomic : {false, true}) {
      const Fixture f(part, {{"exact_arc_length", true}}, holonomic, {0.3, 0.1, 0.2});
      const int window = f.term->signature().window;
      for (const Knot& k : {Knot{1, 1, 0.3, 0.0}, Knot{1, 1, 0.3, 0.4}}) {
        std::vector<Knot> coincident(static_cast<std::size_t>(window), k);
        const auto e = f.at(coincident, true);
        EXPECT_TRUE(e.ok);
        EXPECT_TRUE(e.all_finite());
      }
      std::vector<Knot> zero_dt;
      for (int i = 0; i < window; ++i) zero_dt.push_back({0.4 * i, 0.0, 0.1 * i, 0.0});
      const auto e = f.at(zero_dt, true);
      EXPECT_TRUE(e.ok);
      EXPECT_TRUE(e.all_finite());
    }
  }
}

TEST(AccelerationTerm, NanInputIsANumericFailure) {
  const Fixture f(AccelerationPart::kInterior);
  EXPECT_FALSE(f.at({{0, 0, 0, 1.0}, {0.5, 0, std::nan(""), 1.0}, {1.0, 0, 0, 0}}).ok);
}

// The interior term remembers the last heading it computed, and computes gradients only for rows
// whose penalty is active: windows of a band in any order, with and without a Jacobian, give the same
// residuals (and Jacobians) as a fresh term evaluating each window alone.
TEST(AccelerationTerm, WindowsInAnyOrderGiveTheSameResults) {
  hanav::testing::RandomKnots random(43);
  for (const bool holonomic : {false, true}) {
    // A gentle curve at constant speed (limits kept) with a few short time steps (limits violated).
    std::vector<Knot> band;
    for (int i = 0; i < 30; ++i) {
      band.push_back({0.2 * i + random.uniform(-0.01, 0.01), 0.004 * i * i, 0.04 * i + random.uniform(-0.02, 0.02),
                      i % 5 == 0 ? 0.05 : 0.5});
    }
    const Fixture walked(AccelerationPart::kInterior, {}, holonomic);
    const auto window = [&](std::size_t i) { return std::vector<Knot>{band[i], band[i + 1], band[i + 2]}; };
    std::vector<hanav::testing::Evaluation> in_order;
    int zero_rows = 0;
    for (std::size_t i = 0; i + 2 < band.size(); ++i) {
      in_order.push_back(walked.at(window(i), true));
      for (const double r : in_order.back().residuals) zero_rows += r == 0.0 ? 1 : 0;
    }
    EXPECT_GT(zero_rows, 5);  // inactive rows were exercised
    for (std::size_t n = 0; n < in_order.size(); ++n) {
      const std::size_t i = (n * 11) % in_order.size();  // 11 and 28 are coprime
      const Fixture fresh(AccelerationPart::kInterior, {}, holonomic);
      EXPECT_EQ(walked.at(window(i)).residuals, in_order[i].residuals) << "window " << i;
      const auto e = fresh.at(window(i), true);
      EXPECT_EQ(e.residuals, in_order[i].residuals) << "window " << i;
      EXPECT_EQ(e.jacobian, in_order[i].jacobian) << "window " << i;
    }
  }
}

}  // namespace
