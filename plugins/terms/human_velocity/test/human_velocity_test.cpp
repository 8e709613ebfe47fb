// Unit tests of the `human_velocity` term: CoHAN defaults, the variant rule, hand-computed limit and
// nominal-speed residuals (diff drive and holonomic, the nominal floor), the limit rows equal to the
// robot `velocity` term's for the same limits, the analytic Jacobian against central differences at
// seeded random segments, and finite output for degenerate knots.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "human_velocity_term.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"
#include "velocity_term.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::HumanVelocityTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

constexpr double kEpsilon = 0.1;

// Two human bands: nominal speeds 1.1 and 0.1 (the latter floored to 0.3).
struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {}) {
    const hanav::Status s =
        term.configure(hanav::testing::params_from_schema(HumanVelocityTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
    humans[0].nominal_speed = 1.1;
    humans[1].nominal_speed = 0.1;
    hanav::TermCycle cycle;
    cycle.penalty_epsilon = kEpsilon;
    cycle.banded_humans = humans;
    EXPECT_TRUE(term.prepare(cycle));
  }
  hanav::testing::Evaluation at(Knot a, Knot b, bool with_jacobian = false, int human_index = 0) const {
    const TermWindow w{.human = {a, b}};
    hanav::TermInput in = w.input();
    in.human_index = human_index;
    return evaluate(term, in, with_jacobian);
  }
  hanav::testing::FakeHost host;
  std::vector<hanav::BandedHuman> humans = std::vector<hanav::BandedHuman>(2);
  HumanVelocityTerm term;
};

TEST(HumanVelocityTerm, SchemaDefaultsAreCohanValues) {
  const hanav::ParamSchema schema = HumanVelocityTerm::schema();
  const auto real = [&](const char* key) { return std::get<double>(*schema.find(key)->default_value); };
  EXPECT_EQ(real("max_human_vel_x"), 1.3);
  EXPECT_EQ(real("max_human_vel_x_backwards"), 0.01);
  EXPECT_EQ(real("max_human_vel_y"), 0.4);
  EXPECT_EQ(real("max_human_vel_theta"), 1.1);
  EXPECT_EQ(real("weight_x"), 4.0);
  EXPECT_EQ(real("weight_y"), 4.0);
  EXPECT_EQ(real("weight_theta"), 2.0);
  EXPECT_EQ(real("weight_nominal"), 2.0);
  EXPECT_EQ(real("min_nominal_speed"), 0.3);
  EXPECT_TRUE(std::get<bool>(*schema.find("use_elastic_velocity")->default_value));
}

TEST(HumanVelocityTerm, VariantAndSignature) {
  const Fixture holonomic;  // CoHAN: max_human_vel_y 0.4 > 0
  EXPECT_EQ(holonomic.term.variant(), HumanVelocityTerm::Variant::kHolonomic);
  EXPECT_EQ(holonomic.term.signature().residuals, 4);
  const Fixture diff({{"max_human_vel_y", 0.0}});
  EXPECT_EQ(diff.term.variant(), HumanVelocityTerm::Variant::kDiffDrive);
  EXPECT_EQ(diff.term.signature().residuals, 3);
  EXPECT_EQ(Fixture({{"variant", std::string("diff_drive")}}).term.variant(), HumanVelocityTerm::Variant::kDiffDrive);
  EXPECT_EQ(Fixture({{"variant", std::string("holonomic")}, {"max_human_vel_y", 0.0}}).term.variant(),
            HumanVelocityTerm::Variant::kHolonomic);
  EXPECT_EQ(Fixture({{"use_elastic_velocity", false}}).term.signature().residuals, 3);
  const hanav::TermSignature s = holonomic.term.signature();
  EXPECT_EQ(s.bands, hanav::TermBands::kHuman);
  EXPECT_EQ(s.window, 2);
  EXPECT_EQ(s.placement, hanav::TermPlacement::kEveryWindow);
  EXPECT_TRUE(s.analytic_jacobian);
  EXPECT_EQ(s.constraint_rows, 0);
}

TEST(HumanVelocityTerm, NominalSpeedPerHumanIsFloored) {
  const Fixture f;
  EXPECT_EQ(f.term.nominal_speed(0), 1.1);
  EXPECT_EQ(f.term.nominal_speed(1), 0.3);   // CoHAN: max(0.3, moving average)
  EXPECT_EQ(f.term.nominal_speed(-1), 0.3);  // unknown band: the floor
  EXPECT_EQ(f.term.nominal_speed(2), 0.3);
}

TEST(HumanVelocityTerm, DiffDriveTooFast) {
  const Fixture f({{"max_human_vel_y", 0.0}});
  // 1 m in 0.5 s straight ahead: v = 2 · fast_sigmoid(100) = 200/101 m/s > 1.3 − ε.
  const auto e = f.at({0, 0, 0, 0.5}, {1.0, 0, 0, 0}, true);
  ASSERT_TRUE(e.ok);
  const double v = 200.0 / 101.0;
  EXPECT_NEAR(e.residuals[0], 2.0 * (v - 1.2), 1e-12);             // √4 · (v − (1.3 − ε))
  EXPECT_EQ(e.residuals[1], 0.0);                                  // no turn
  EXPECT_NEAR(e.residuals[2], std::sqrt(2.0) * (v - 1.1), 1e-12);  // √2 · |1.1 − v|
  // d r2 / d x_b = √2 · dv/dx_b, dv/dx_b = (σ + L · 100 / (1 + 100)²) / ΔT with σ = 100/101, L = 1.
  EXPECT_NEAR(e.jacobian_at(2, 4), std::sqrt(2.0) * (100.0 / 101.0 + 100.0 / (101.0 * 101.0)) / 0.5, 1e-9);
  EXPECT_NEAR(e.jacobian_at(2, 3), -std::sqrt(2.0) * v / 0.5, 1e-9);  // d r2 / d ΔT
}

TEST(HumanVelocityTerm, StandingHumanIsPulledToTheFlooredNominalSpeed) {
  const Fixture f({{"max_human_vel_y", 0.0}});
  // Human 1 (nominal 0.1 → 0.3) stands still: v = 0. The lower bound −0.01 + ε = 0.09 > 0 penalises
  // standing (CoHAN's values with a penalty epsilon above max_human_vel_x_backwards).
  const auto e = f.at({2, 1, 0.5, 1.0}, {2, 1, 0.5, 0}, false, 1);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.residuals[0], 2.0 * 0.09, 1e-12);
  EXPECT_EQ(e.residuals[1], 0.0);
  EXPECT_NEAR(e.residuals[2], std::sqrt(2.0) * 0.3, 1e-12);
  // The same window on human 0 (nominal 1.1).
  EXPECT_NEAR(f.at({2, 1, 0.5, 1.0}, {2, 1, 0.5, 0}, false, 0).residuals[2], std::sqrt(2.0) * 1.1, 1e-12);
}

TEST(HumanVelocityTerm, HolonomicSidestepAndTurn) {
  const Fixture f;
  // Heading +x, 0.6 m to the left in 1 s, turning 1.5 rad: vx = 0, vy = 0.6, ω = 1.5.
  const auto e = f.at({0, 0, 0, 1.0}, {0, 0.6, 1.5, 0});
  ASSERT_TRUE(e.ok);
  ASSERT_EQ(e.residuals.size(), 4u);
  EXPECT_NEAR(e.residuals[0], 2.0 * 0.09, 1e-12);                    // vx = 0 below 0.09
  EXPECT_NEAR(e.residuals[1], 2.0 * (0.6 - 0.4), 1e-12);             // no ε on vy
  EXPECT_NEAR(e.residuals[2], std::sqrt(2.0) * (1.5 - 1.0), 1e-12);  // 1.1 − ε
  EXPECT_NEAR(e.residuals[3], std::sqrt(2.0) * (1.1 - 0.6), 1e-12);  // |nominal − ‖Δs‖/ΔT|
  // Backwards at 1.1 m/s: the holonomic nominal residual uses the unsigned speed, so it is zero.
  const auto back = f.at({0, 0, 0, 1.0}, {-1.1, 0, 0, 0});
  EXPECT_NEAR(back.residuals[3], 0.0, 1e-12);
  EXPECT_NEAR(back.residuals[0], 2.0 * (1.1 + 0.09), 1e-12);
}

TEST(HumanVelocityTerm, LimitRowsAreTheRobotVelocityTermsForTheSameLimits) {
  for (const bool holonomic : {false, true}) {
    const Fixture human({{"variant", std::string(holonomic ? "holonomic" : "diff_drive")}, {"weight_x", 3.0}});
    hanav::testing::FakeHost host;
    host.robot_limits.max_vel_x = 1.3;
    host.robot_limits.max_vel_x_backwards = 0.01;
    host.robot_limits.max_vel_y = 0.4;
    host.robot_limits.max_vel_theta = 1.1;
    hanav::plugins::VelocityTerm robot;
    ASSERT_TRUE(robot.configure(
        hanav::testing::params_from_schema(hanav::plugins::VelocityTerm::schema(),
                                           {{"variant", std::string(holonomic ? "holonomic" : "diff_drive")},
                                            {"weight_x", 3.0},
                                            {"weight_y", 4.0},
                                            {"weight_theta", 2.0}}),
        host));
    hanav::TermCycle cycle;
    cycle.penalty_epsilon = kEpsilon;
    ASSERT_TRUE(robot.prepare(cycle));
    hanav::testing::RandomKnots random(77);
    for (int trial = 0; trial < 100; ++trial) {
      const std::vector<Knot> knots = random.chain(2, random.uniform(0.0, 1.2), random.uniform(-3.0, 3.0));
      const auto h = human.at(knots[0], knots[1], true);
      const auto r = evaluate(robot, TermWindow{.robot = knots}.input(), true);
      for (std::size_t i = 0; i < r.residuals.size(); ++i) EXPECT_EQ(h.residuals[i], r.residuals[i]);
      for (std::size_t i = 0; i < r.jacobian.size(); ++i) EXPECT_EQ(h.jacobian[i], r.jacobian[i]);
    }
  }
}

TEST(HumanVelocityTerm, AnalyticJacobianMatchesCentralDifferences) {
  hanav::testing::RandomKnots random(9001);
  int active = 0;
  for (const char* variant : {"diff_drive", "holonomic"}) {
    for (const bool exact : {false, true}) {
      const Fixture f({{"variant", std::string(variant)}, {"exact_arc_length", exact}});
      for (int trial = 0; trial < 150; ++trial) {
        const TermWindow w{.human = random.chain(2, random.uniform(0.0, 1.0), random.uniform(-3.0, 3.0))};
        hanav::TermInput in = w.input();
        in.human_index = trial % 2;
        const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, in);
        ASSERT_TRUE(c.evaluated);
        EXPECT_LT(c.max_abs_error, 1e-6) << variant << " exact " << exact << " trial " << trial << ": " << c.describe();
        const auto plain = evaluate(f.term, in);
        const auto with = evaluate(f.term, in, true);
        for (std::size_t i = 0; i < plain.residuals.size(); ++i) {
          EXPECT_EQ(plain.residuals[i], with.residuals[i]);  // bit for bit
          active += plain.residuals[i] != 0.0 ? 1 : 0;
        }
      }
    }
  }
  EXPECT_GT(active, 900);
}

TEST(HumanVelocityTerm, DegenerateKnotsGiveFiniteOutput) {
  for (const char* variant : {"diff_drive", "holonomic"}) {
    const Fixture f({{"variant", std::string(variant)}, {"exact_arc_length", true}});
    for (const auto& [a, b] : {std::pair<Knot, Knot>{{1, 1, 0.3, 0.0}, {1.5, 1, 0.5, 0}},    // dt = 0
                               std::pair<Knot, Knot>{{1, 1, 0.3, 0.4}, {1, 1, 0.3, 0}},      // coincident
                               std::pair<Knot, Knot>{{1, 1, 0.3, 0.0}, {1, 1, 0.3, 0}},      // both
                               std::pair<Knot, Knot>{{1, 1, 0.3, -0.2}, {2, 1, 0.3, 0}}}) {  // negative dt
      const auto e = f.at(a, b, true);
      EXPECT_TRUE(e.ok);
      EXPECT_TRUE(e.all_finite());
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(f.at({0, 0, 0, 1.0}, {nan, 0, 0, 0}).ok);
  }
}

TEST(HumanVelocityTerm, RefusesNonFiniteLimits) {
  hanav::testing::FakeHost host;
  HumanVelocityTerm term;
  const hanav::Status s =
      term.configure(hanav::testing::params_from_schema(HumanVelocityTerm::schema(),
                                                        {{"max_human_vel_x", std::numeric_limits<double>::infinity()}}),
                     host);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("test.instance"), std::string::npos);
}

}  // namespace
