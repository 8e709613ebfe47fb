// Unit tests of the `visibility` term: hand-computed costs behind a human (mission_spec.md §2.3.6:
// active for d < ≈1.0 m with CoHAN's yaml threshold 2.5 and ε 0.01, d < 0.17 m with the cfg's 5.0
// and ε 0.1), no cost in front, beside-but-seen or heading the other way, the fov parameter, the
// analytic Jacobian of the active branch against central differences, and degenerate knots.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"
#include "visibility_term.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::VisibilityTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

constexpr double kPi = std::numbers::pi;

struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {}, double epsilon = 0.01) {
    const hanav::Status s =
        term.configure(hanav::testing::params_from_schema(VisibilityTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
    hanav::TermCycle cycle;
    cycle.penalty_epsilon = epsilon;
    EXPECT_TRUE(term.prepare(cycle));
  }
  // A human at the origin heading +x; the robot at (x, y) with heading theta.
  hanav::testing::Evaluation robot_at(double x, double y, double theta, bool with_jacobian = false) const {
    const TermWindow w{.robot = {{x, y, theta, 0.4}}, .human = {{0, 0, 0, 0.4}}};
    return evaluate(term, w.input(), with_jacobian);
  }
  hanav::testing::FakeHost host;
  VisibilityTerm term;
};

TEST(VisibilityTerm, SignatureAndDefaults) {
  const hanav::ParamSchema schema = VisibilityTerm::schema();
  EXPECT_EQ(std::get<double>(*schema.find("fov")->default_value), 90.0);
  EXPECT_EQ(std::get<double>(*schema.find("visibility_cost_threshold")->default_value), 2.5);
  EXPECT_EQ(std::get<double>(*schema.find("weight_human_robot_visibility")->default_value), 5.0);
  const Fixture f;
  const hanav::TermSignature s = f.term.signature();
  EXPECT_EQ(s.bands, hanav::TermBands::kRobotAndHuman);
  EXPECT_EQ(s.window, 1);
  EXPECT_TRUE(s.analytic_jacobian);
}

TEST(VisibilityTerm, CostBehindTheHumanHeadingTheSameWay) {
  const Fixture f({{"weight_human_robot_visibility", 1.0}});
  // 0.5 m behind: c = 5 · 2^(−0.25) = 4.2045, e = c − (2.5 − 0.01).
  const double c = 5.0 * std::pow(2.0, -0.25);
  const auto e = f.robot_at(-0.5, 0, 0.2, true);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.residuals[0], c - 2.49, 1e-12);
  // d c / d x_r = 2 ln 2 · c · P_x, P = (0.5, 0).
  EXPECT_NEAR(e.jacobian_at(0, 0), 2.0 * std::log(2.0) * c * 0.5, 1e-12);
  EXPECT_NEAR(e.jacobian_at(0, 4), -2.0 * std::log(2.0) * c * 0.5, 1e-12);
  EXPECT_EQ(e.jacobian_at(0, 2), 0.0);
  EXPECT_EQ(e.jacobian_at(0, 6), 0.0);
  // Exactly beside (ΔΨ = 90° = fov) counts as unseen, as CoHAN's ΔΨ ≥ fov.
  EXPECT_NEAR(f.robot_at(0, 0.5, 0).residuals[0], c - 2.49, 1e-12);
  // Diagonally behind, 0.6 m: 5 · 2^(−0.36).
  EXPECT_NEAR(f.robot_at(-0.6 * std::cos(0.3), 0.6 * std::sin(0.3), -1.0).residuals[0],
              5.0 * std::pow(2.0, -0.36) - 2.49, 1e-12);
}

TEST(VisibilityTerm, NoCostWhenSeenOrHeadingTheOtherWayOrFar) {
  const Fixture f;
  EXPECT_EQ(f.robot_at(0.5, 0, kPi).residuals[0], 0.0);                // in front
  EXPECT_EQ(f.robot_at(0.1, 0.5, 0).residuals[0], 0.0);                // beside, slightly ahead: seen
  EXPECT_EQ(f.robot_at(-0.5, 0, kPi).residuals[0], 0.0);               // behind, facing the human
  EXPECT_EQ(f.robot_at(-0.5, 0, 0.5 * kPi + 0.01).residuals[0], 0.0);  // h·r < 0
  // Active below d ≈ 1.003 m: 5 · 2^(−d²) > 2.49.
  EXPECT_GT(f.robot_at(-1.0, 0, 0).residuals[0], 0.0);
  EXPECT_EQ(f.robot_at(-1.01, 0, 0).residuals[0], 0.0);
  // With HATEB's cfg threshold 5.0 and ε 0.1 only below d ≈ 0.171 m.
  const Fixture cfg({{"visibility_cost_threshold", 5.0}}, 0.1);
  EXPECT_GT(cfg.robot_at(-0.16, 0, 0).residuals[0], 0.0);
  EXPECT_EQ(cfg.robot_at(-0.18, 0, 0).residuals[0], 0.0);
}

TEST(VisibilityTerm, FieldOfViewParameter) {
  const Fixture wide({{"fov", 120.0}});
  const Fixture normal;
  // The robot 100° off the human's heading, 0.5 m away, heading the same way.
  const double a = 100.0 * kPi / 180.0;
  EXPECT_GT(normal.robot_at(0.5 * std::cos(a), 0.5 * std::sin(a), 0).residuals[0], 0.0);
  EXPECT_EQ(wide.robot_at(0.5 * std::cos(a), 0.5 * std::sin(a), 0).residuals[0], 0.0);
  EXPECT_GT(wide.robot_at(-0.5, 0.1, 0).residuals[0], 0.0);
}

TEST(VisibilityTerm, AnalyticJacobianMatchesCentralDifferences) {
  hanav::testing::RandomKnots random(2021);
  const Fixture f;
  int active = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Knot h = random.knot(random.uniform(-2, 2), random.uniform(-2, 2));
    // The robot within 1.2 m, mostly behind the human, heading roughly its way.
    const double angle = h.theta + kPi + random.uniform(-1.8, 1.8);
    const double d = random.uniform(0.05, 1.2);
    Knot r = random.knot(h.x + d * std::cos(angle), h.y + d * std::sin(angle));
    r.theta = h.theta + random.uniform(-1.8, 1.8);
    const TermWindow w{.robot = {r}, .human = {h}};
    const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, w.input());
    ASSERT_TRUE(c.evaluated);
    const bool near_edge = std::abs(std::cos(r.theta - h.theta)) < 1e-3 ||
                           std::abs(std::cos(std::atan2(r.y - h.y, r.x - h.x) - h.theta)) < 1e-3;
    if (!near_edge) {
      EXPECT_LT(c.max_abs_error, 1e-6) << "trial " << trial << ": " << c.describe();
    }
    active += evaluate(f.term, w.input()).residuals[0] != 0.0 ? 1 : 0;
  }
  EXPECT_GT(active, 80);
}

TEST(VisibilityTerm, DegenerateKnotsGiveFiniteOutput) {
  const Fixture f;
  const auto on_top = f.robot_at(0, 0, 0, true);  // robot on the human
  EXPECT_TRUE(on_top.ok);
  EXPECT_TRUE(on_top.all_finite());
  EXPECT_EQ(on_top.residuals[0], 0.0);
  const TermWindow w{.robot = {{1, 1, 0.3, 0.0}}, .human = {{1.2, 1, 0.3, 0.0}}};
  EXPECT_TRUE(evaluate(f.term, w.input(), true).all_finite());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(f.robot_at(nan, 0, 0).ok);
}

}  // namespace
