// Unit tests of the `kinematics_diff_drive` term: zero on circular arcs and straight lines, the
// hand-computed arc violation and backward penalty, the analytic Jacobian against central
// differences at seeded random knots, finite output for degenerate knots, and the same results
// whatever order the windows are evaluated in (the term remembers its last heading).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "kinematics_diff_drive_term.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::KinematicsDiffDriveTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {}) {
    const hanav::Status s =
        term.configure(hanav::testing::params_from_schema(KinematicsDiffDriveTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
  }
  hanav::testing::Evaluation at(Knot a, Knot b, bool with_jacobian = false) const {
    const TermWindow w{.robot = {a, b}};
    return evaluate(term, w.input(), with_jacobian);
  }
  hanav::testing::FakeHost host;
  KinematicsDiffDriveTerm term;
};

TEST(KinematicsDiffDriveTerm, SignatureAndTebDefaults) {
  const Fixture f;
  const hanav::TermSignature s = f.term.signature();
  EXPECT_EQ(s.window, 2);
  EXPECT_EQ(s.residuals, 2);
  EXPECT_EQ(s.placement, hanav::TermPlacement::kEveryWindow);
  EXPECT_TRUE(s.analytic_jacobian);
  const hanav::ParamSchema schema = KinematicsDiffDriveTerm::schema();
  EXPECT_EQ(std::get<double>(*schema.find("weight_nh")->default_value), 1000.0);
  EXPECT_EQ(std::get<double>(*schema.find("weight_forward_drive")->default_value), 1.0);
}

TEST(KinematicsDiffDriveTerm, ZeroOnArcsAndStraightLines) {
  const Fixture f;
  EXPECT_EQ(f.at({0, 0, 0, 0.3}, {1, 0, 0, 0}).residuals[0], 0.0);
  // Left and right turns on circles of radius 1 and 2, from a rotated start pose.
  for (const double radius : {1.0, -2.0}) {
    for (const double phi : {0.2, 0.7, 1.5}) {
      const double heading = 0.4;
      const double turn = radius > 0 ? phi : -phi;
      // Local arc end (|r| sin φ, r (1 − cos φ)), rotated by the start heading and moved to (1, 2).
      const double lx = std::abs(radius) * std::sin(phi);
      const double ly = radius * (1.0 - std::cos(phi));
      const Knot a{1.0, 2.0, heading, 0.3};
      const Knot b{1.0 + lx * std::cos(heading) - ly * std::sin(heading),
                   2.0 + lx * std::sin(heading) + ly * std::cos(heading), heading + turn, 0};
      const auto e = f.at(a, b);
      EXPECT_NEAR(e.residuals[0], 0.0, 1e-12) << "radius " << radius << " phi " << phi;
      EXPECT_EQ(e.residuals[1], 0.0);
    }
  }
}

TEST(KinematicsDiffDriveTerm, SidewaysStepViolatesTheArcCondition) {
  const Fixture f;
  // (cos 0 + cos 0) * 1 - 0 = 2.
  const auto e = f.at({0, 0, 0, 0.3}, {0, 1, 0, 0}, true);
  EXPECT_NEAR(e.residuals[0], std::sqrt(1000.0) * 2.0, 1e-12);
  EXPECT_EQ(e.residuals[1], 0.0);                                    // no backward component
  EXPECT_NEAR(e.jacobian_at(0, 5), std::sqrt(1000.0) * 2.0, 1e-12);  // d r0 / d y_b
  const Fixture light({{"weight_nh", 1.0}});
  EXPECT_NEAR(light.at({0, 0, 0, 0.3}, {0, -1, 0, 0}).residuals[0], 2.0, 1e-12);  // |·|: the same to the right
}

TEST(KinematicsDiffDriveTerm, AHolonomicRobotUsesTheHolonomicWeight) {
  hanav::testing::FakeHost host;
  host.robot_limits.max_vel_y = 0.7;  // CoHAN's PR2
  KinematicsDiffDriveTerm term;
  ASSERT_TRUE(term.configure(hanav::testing::params_from_schema(KinematicsDiffDriveTerm::schema()), host));
  const TermWindow w{.robot = {{0, 0, 0, 0.3}, {0, 1, 0, 0}}};
  EXPECT_NEAR(evaluate(term, w.input(), false).residuals[0], std::sqrt(1.0) * 2.0, 1e-12)
      << "weight_nh_holonomic 1.0 (CoHAN PR2), not weight_nh 1000";
  KinematicsDiffDriveTerm custom;
  ASSERT_TRUE(custom.configure(
      hanav::testing::params_from_schema(KinematicsDiffDriveTerm::schema(), {{"weight_nh_holonomic", 4.0}}), host));
  EXPECT_NEAR(evaluate(custom, w.input(), false).residuals[0], 2.0 * 2.0, 1e-12);
}

TEST(KinematicsDiffDriveTerm, BackwardMotionIsPenalised) {
  const Fixture f({{"weight_forward_drive", 4.0}});
  const auto e = f.at({0, 0, 0, 0.3}, {-0.5, 0, 0, 0}, true);
  EXPECT_NEAR(e.residuals[0], 0.0, 1e-15);
  EXPECT_NEAR(e.residuals[1], 2.0 * 0.5, 1e-12);
  EXPECT_NEAR(e.jacobian_at(1, 4), -2.0, 1e-12);  // moving b forward reduces it
  // Facing the other way the same step is forward.
  EXPECT_EQ(f.at({0, 0, std::numbers::pi, 0.3}, {-0.5, 0, std::numbers::pi, 0}).residuals[1], 0.0);
}

TEST(KinematicsDiffDriveTerm, AnalyticJacobianMatchesCentralDifferences) {
  const Fixture f({{"weight_forward_drive", 2.5}});
  hanav::testing::RandomKnots random(31337);
  int backward = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const TermWindow w{.robot = random.chain(2, random.uniform(-0.5, 0.5), random.uniform(-3.0, 3.0))};
    const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, w.input());
    ASSERT_TRUE(c.evaluated);
    EXPECT_LT(c.max_abs_error, 1e-5) << "trial " << trial << ": " << c.describe();
    backward += evaluate(f.term, w.input()).residuals[1] > 0.0 ? 1 : 0;
  }
  EXPECT_GT(backward, 100);
  EXPECT_LT(backward, 300);
}

TEST(KinematicsDiffDriveTerm, DegenerateKnotsGiveFiniteOutput) {
  const Fixture f;
  const auto coincident = f.at({1, 1, 0.5, 0.0}, {1, 1, 0.5, 0}, true);
  EXPECT_TRUE(coincident.ok);
  EXPECT_TRUE(coincident.all_finite());
  EXPECT_EQ(coincident.residuals[0], 0.0);
  EXPECT_EQ(coincident.residuals[1], 0.0);
  EXPECT_FALSE(f.at({1, 1, std::nan(""), 0.3}, {2, 1, 0.5, 0}).ok);
}

// The term remembers the last heading it computed (the next window's first knot): the windows of a
// band give the same residuals and Jacobians in any order, and the same as a fresh term each.
TEST(KinematicsDiffDriveTerm, WindowsInAnyOrderGiveTheSameResults) {
  hanav::testing::RandomKnots random(41);
  const std::vector<Knot> band = random.chain(24, 0.3, 0.4);
  const Fixture walked;
  std::vector<hanav::testing::Evaluation> in_order;
  for (std::size_t i = 0; i + 1 < band.size(); ++i) in_order.push_back(walked.at(band[i], band[i + 1], i % 2 == 0));
  for (std::size_t n = 0; n < in_order.size(); ++n) {
    const std::size_t i = (n * 7) % in_order.size();  // a permutation: 7 and 23 are coprime
    const Fixture fresh;
    for (const auto* f : {&walked, &fresh}) {
      const auto e = f->at(band[i], band[i + 1], i % 2 == 0);
      ASSERT_TRUE(e.ok);
      EXPECT_EQ(e.residuals, in_order[i].residuals) << "window " << i;
      EXPECT_EQ(e.jacobian, in_order[i].jacobian) << "window " << i;
    }
  }
}

}  // namespace
