// Unit tests of the `ttc` term: hand-computed times to collision and penalties (head-on, the
// metric's example of metrics.md / eval_metrics_test, overlap, diverging, passing by, beyond the
// threshold), the alpha / ‖C‖² scale, the analytic Jacobian against central differences at seeded
// random approaching windows, and finite output for degenerate knots.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "hanav/sdk/social.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"
#include "ttc_term.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::TtcTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

constexpr double kEpsilon = 0.01;
constexpr double kPi = std::numbers::pi;

struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {}) {
    host.robot_limits.footprint_radius = 0.3;
    const hanav::Status s = term.configure(hanav::testing::params_from_schema(TtcTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
    hanav::TermCycle cycle;
    cycle.penalty_epsilon = kEpsilon;
    EXPECT_TRUE(term.prepare(cycle));
  }
  // Robot and human each at `p` moving at `v` for 0.5 s.
  hanav::testing::Evaluation at(double rx, double ry, double rvx, double rvy, double hx, double hy, double hvx,
                                double hvy, bool with_jacobian = false) const {
    const TermWindow w{.robot = {{rx, ry, 0, 0.5}, {rx + 0.5 * rvx, ry + 0.5 * rvy, 0, 0}},
                       .human = {{hx, hy, kPi, 0.5}, {hx + 0.5 * hvx, hy + 0.5 * hvy, kPi, 0}},
                       .human_radius = 0.3};
    return evaluate(term, w.input(), with_jacobian);
  }
  hanav::testing::FakeHost host;
  TtcTerm term;
};

TEST(TtcTerm, SignatureAndDefaults) {
  const hanav::ParamSchema schema = TtcTerm::schema();
  EXPECT_EQ(std::get<double>(*schema.find("ttc_threshold")->default_value), 5.0);
  EXPECT_FALSE(std::get<bool>(*schema.find("scale")->default_value));
  EXPECT_EQ(std::get<double>(*schema.find("alpha")->default_value), 1.0);
  EXPECT_EQ(std::get<double>(*schema.find("weight_human_robot_ttc")->default_value), 1.0);
  const Fixture f;
  const hanav::TermSignature s = f.term.signature();
  EXPECT_EQ(s.bands, hanav::TermBands::kRobotAndHuman);
  EXPECT_EQ(s.window, 2);
  EXPECT_EQ(s.residuals, 1);
  EXPECT_TRUE(s.analytic_jacobian);
}

TEST(TtcTerm, HeadOnTimeToCollisionIsTheMetricsValue) {
  const Fixture f;
  // Robot at 0 going +x at 1 m/s, human at 10 going −x at 1 m/s, radii 0.3 + 0.3: the gap of
  // 9.4 m closes at 2 m/s, ttc = 4.7 s (eval_metrics_test's example), e = 5 + 0.01 − 4.7 = 0.31.
  const auto e = f.at(0, 0, 1, 0, 10, 0, -1, 0, true);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.residuals[0], 0.31, 1e-12);
  // The metric's convention (r = p_r − p_h, v = v_r − v_h) gives the same time.
  EXPECT_NEAR(hanav::sdk::disc_time_to_collision(-10.0, 0.0, 2.0, 0.0, 0.6), 4.7, 1e-12);
  // Along x, ttc = (C_x − R) / V_x: ∂ttc/∂C_x = 1/V_x = 0.5, ∂ttc/∂V_x = −9.4/4 = −2.35, and e = 5.01 − ttc.
  // V_x = v_r,x − v_h,x with v = Δx / ΔT (ΔT = 0.5): ∂V_x/∂x_r,1 = 2, ∂V_x/∂x_h,0 = 2, ∂V_x/∂ΔT_r = −2.
  EXPECT_NEAR(e.jacobian_at(0, 0), 0.5 - 2.35 * 2.0, 1e-9);   // x_r,0: C_x − 1, V_x − 2
  EXPECT_NEAR(e.jacobian_at(0, 3), -2.35 * 2.0, 1e-9);        // ΔT_r
  EXPECT_NEAR(e.jacobian_at(0, 4), 2.35 * 2.0, 1e-9);         // x_r,1
  EXPECT_NEAR(e.jacobian_at(0, 8), -0.5 + 2.35 * 2.0, 1e-9);  // x_h,0: C_x + 1, V_x + 2
  EXPECT_NEAR(e.jacobian_at(0, 12), -2.35 * 2.0, 1e-9);       // x_h,1
  EXPECT_NEAR(e.jacobian_at(0, 1), 0.0, 1e-12);               // y: symmetric
  EXPECT_EQ(e.jacobian_at(0, 2), 0.0);                        // headings do not enter
}

TEST(TtcTerm, NoPenaltyWhenDivergingPassingOrFarInTime) {
  const Fixture f;
  EXPECT_EQ(f.at(0, 0, -1, 0, 10, 0, 1, 0).residuals[0], 0.0);              // moving apart
  EXPECT_EQ(f.at(0, 0, 1, 0, 10, 5, -1, 0).residuals[0], 0.0);              // passing 5 m apart
  EXPECT_EQ(f.at(0, 0, 0, 0, 10, 0, 0, 0).residuals[0], 0.0);               // no relative motion
  EXPECT_EQ(f.at(0, 0, 1, 0, 20, 0, -1, 0).residuals[0], 0.0);              // ttc 9.7 s > 5.01 s
  EXPECT_EQ(f.at(0, 0, 1, 0, 10.64, 0, -1, 0).residuals[0], 0.0);           // ttc 5.02 s > 5.01 s
  EXPECT_NEAR(f.at(0, 0, 1, 0, 10.6, 0, -1, 0).residuals[0], 0.01, 1e-12);  // ttc 5 s
}

TEST(TtcTerm, OverlappingDiscsHaveZeroTimeToCollision) {
  const Fixture f;
  const auto e = f.at(0, 0, 1, 0, 0.5, 0, 0, 0, true);  // centres 0.5 m < 0.6 m
  EXPECT_NEAR(e.residuals[0], 5.01, 1e-12);
  for (const double j : e.jacobian) EXPECT_EQ(j, 0.0);
}

TEST(TtcTerm, ScaleDividesBySquaredDistance) {
  const Fixture f({{"scale", true}, {"alpha", 2.0}, {"weight_human_robot_ttc", 4.0}});
  EXPECT_NEAR(f.at(0, 0, 1, 0, 10, 0, -1, 0).residuals[0], 2.0 * 0.31 * 2.0 / 100.0, 1e-12);
}

TEST(TtcTerm, AnalyticJacobianMatchesCentralDifferences) {
  hanav::testing::RandomKnots random(31337);
  int active = 0;
  for (const bool scale : {false, true}) {
    const Fixture f({{"scale", scale}});
    for (int trial = 0; trial < 200; ++trial) {
      // The robot heads roughly at a human 1 – 4 m ahead who walks roughly towards it.
      const double heading = random.uniform(-kPi, kPi);
      const double gap = random.uniform(1.0, 4.0);
      std::vector<Knot> robot = random.chain(2, random.uniform(0.1, 0.5), heading);
      const double hx = robot[0].x + gap * std::cos(heading) + random.uniform(-0.5, 0.5);
      const double hy = robot[0].y + gap * std::sin(heading) + random.uniform(-0.5, 0.5);
      const double step = random.uniform(0.0, 0.5);
      std::vector<Knot> human{random.knot(hx, hy),
                              random.knot(hx - step * std::cos(heading), hy - step * std::sin(heading))};
      robot[1].dt = human[1].dt = 0.0;
      const TermWindow w{.robot = robot, .human = human};
      const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, w.input());
      ASSERT_TRUE(c.evaluated);
      const auto e = evaluate(f.term, w.input(), true);
      double scale_of = 1.0;
      for (const double j : e.jacobian) scale_of = std::max(scale_of, std::abs(j));
      EXPECT_LT(c.max_abs_error / scale_of, 1e-5) << "trial " << trial << ": " << c.describe();
      active += e.residuals[0] != 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(active, 100);
}

TEST(TtcTerm, DegenerateKnotsGiveFiniteOutput) {
  for (const bool scale : {false, true}) {
    const Fixture f({{"scale", scale}});
    const std::vector<std::pair<std::vector<Knot>, std::vector<Knot>>> cases = {
        {{{1, 1, 0, 0.0}, {1.5, 1, 0, 0}}, {{3, 1, kPi, 0.0}, {2.5, 1, kPi, 0}}},  // zero time steps
        {{{1, 1, 0, 0.4}, {1, 1, 0, 0}}, {{1, 1, 0, 0.4}, {1, 1, 0, 0}}},          // all coincident
        {{{1, 1, 0, 0.0}, {1, 1, 0, 0}}, {{1, 1, 0, 0.0}, {1, 1, 0, 0}}},          // both
        {{{0, 0, 0, 0.5}, {1, 0, 0, 0}}, {{10, 0.6, 0, 0.5}, {10, 0.6, 0, 0}}},    // grazing (f ≈ 0)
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
  EXPECT_FALSE(f.at(nan, 0, 1, 0, 10, 0, -1, 0).ok);
}

}  // namespace
