// Unit tests of the `human_kinematics` term: the two models, hand-computed arc and forward-walking
// residuals on a human band, the robot `kinematics_diff_drive` residuals bit for bit, the analytic
// Jacobian against central differences, degenerate knots.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "human_kinematics_term.hpp"
#include "kinematics_diff_drive_term.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::HumanKinematicsTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {}) {
    const hanav::Status s =
        term.configure(hanav::testing::params_from_schema(HumanKinematicsTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
  }
  hanav::testing::Evaluation at(Knot a, Knot b, bool with_jacobian = false) const {
    return evaluate(term, TermWindow{.human = {a, b}}.input(), with_jacobian);
  }
  hanav::testing::FakeHost host;
  HumanKinematicsTerm term;
};

TEST(HumanKinematicsTerm, ModelsAndSignature) {
  const Fixture f;
  EXPECT_FALSE(f.term.holonomic());
  const hanav::TermSignature s = f.term.signature();
  EXPECT_EQ(s.bands, hanav::TermBands::kHuman);
  EXPECT_EQ(s.window, 2);
  EXPECT_EQ(s.residuals, 2);
  EXPECT_EQ(s.placement, hanav::TermPlacement::kEveryWindow);
  EXPECT_TRUE(s.analytic_jacobian);
  const Fixture holonomic({{"model", std::string("holonomic")}});
  EXPECT_TRUE(holonomic.term.holonomic());
  EXPECT_EQ(holonomic.term.signature().residuals, 0);  // no window is bound
  const auto schema = HumanKinematicsTerm::schema();
  EXPECT_EQ(std::get<double>(*schema.find("weight_nh")->default_value), 1000.0);
  EXPECT_EQ(std::get<double>(*schema.find("weight_forward_drive")->default_value), 1.0);
}

TEST(HumanKinematicsTerm, HandComputedResiduals) {
  const Fixture f({{"weight_nh", 4.0}, {"weight_forward_drive", 9.0}});
  // Walking straight ahead: on the arc (a straight line), forward.
  const auto straight = f.at({0, 0, 0, 0.5}, {0.5, 0, 0, 0});
  EXPECT_EQ(straight.residuals[0], 0.0);
  EXPECT_EQ(straight.residuals[1], 0.0);
  // A sidestep of 0.5 m, heading +x: arc = (1 + 1) · 0.5 = 1; forward component 0.
  const auto side = f.at({0, 0, 0, 0.5}, {0, 0.5, 0, 0});
  EXPECT_NEAR(side.residuals[0], 2.0 * 1.0, 1e-12);
  EXPECT_EQ(side.residuals[1], 0.0);
  // 0.5 m backwards: forward = −0.5, r1 = √9 · 0.5.
  const auto back = f.at({0, 0, 0, 0.5}, {-0.5, 0, 0, 0});
  EXPECT_NEAR(back.residuals[1], 3.0 * 0.5, 1e-12);
  // A quarter circle of radius 1 is on an arc.
  EXPECT_NEAR(f.at({0, 0, 0, 1}, {1, 1, std::numbers::pi / 2, 0}).residuals[0], 0.0, 1e-12);
}

TEST(HumanKinematicsTerm, SameResidualsAsTheRobotTerm) {
  const Fixture human({{"weight_nh", 50.0}});
  hanav::testing::FakeHost host;
  hanav::plugins::KinematicsDiffDriveTerm robot;
  ASSERT_TRUE(robot.configure(
      hanav::testing::params_from_schema(hanav::plugins::KinematicsDiffDriveTerm::schema(), {{"weight_nh", 50.0}}),
      host));
  hanav::testing::RandomKnots random(12);
  for (int trial = 0; trial < 100; ++trial) {
    const std::vector<Knot> knots = random.chain(2, random.uniform(-0.3, 0.6), random.uniform(-3.0, 3.0));
    const auto h = evaluate(human.term, TermWindow{.human = knots}.input(), true);
    const auto r = evaluate(robot, TermWindow{.robot = knots}.input(), true);
    EXPECT_EQ(h.residuals, r.residuals);
    EXPECT_EQ(h.jacobian, r.jacobian);
  }
}

TEST(HumanKinematicsTerm, AnalyticJacobianMatchesCentralDifferences) {
  const Fixture f;
  hanav::testing::RandomKnots random(4711);
  for (int trial = 0; trial < 200; ++trial) {
    const TermWindow w{.human = random.chain(2, random.uniform(-0.3, 0.6), random.uniform(-3.0, 3.0))};
    const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, w.input());
    ASSERT_TRUE(c.evaluated);
    EXPECT_LT(c.max_abs_error, 1e-4) << "trial " << trial << ": " << c.describe();  // rows scaled by √1000
  }
}

TEST(HumanKinematicsTerm, DegenerateKnotsGiveFiniteOutput) {
  const Fixture f;
  for (const auto& [a, b] : {std::pair<Knot, Knot>{{1, 1, 0.3, 0.0}, {1, 1, 0.3, 0}},
                             std::pair<Knot, Knot>{{1, 1, 0.3, 0.0}, {1.5, 1.2, 2.0, 0}}}) {
    const auto e = f.at(a, b, true);
    EXPECT_TRUE(e.ok);
    EXPECT_TRUE(e.all_finite());
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(f.at({0, 0, 0, 1.0}, {nan, 0, 0, 0}).ok);
}

}  // namespace
