// Unit tests of the `human_robot_safety` term: hand-computed penalties (mission_spec.md §2.3.1 with
// CoHAN's values: the penalty starts below a centre distance of 1.25 m), the linear RO-MAN form,
// the 2 m activation gate, the analytic Jacobian against central differences at seeded random
// knots, and finite output for degenerate knots.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "human_robot_safety_term.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::HumanRobotSafetyTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

constexpr double kEpsilon = 0.01;  // CoHAN's penalty_epsilon

struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {}) {
    host.robot_limits.footprint_radius = 0.34;
    const hanav::Status s =
        term.configure(hanav::testing::params_from_schema(HumanRobotSafetyTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
    prepare({});
  }
  // Human bands given by their first knot; the robot band starts at the origin.
  void prepare(const std::vector<Knot>& human_starts) {
    robot_band = {{0, 0, 0, 0.4}, {0.4, 0, 0, 0}};
    human_bands.assign(human_starts.size(), {});
    banded.clear();
    for (std::size_t k = 0; k < human_starts.size(); ++k) {
      human_bands[k] = {human_starts[k]};
      hanav::BandedHuman h;
      h.id = static_cast<int>(k) + 1;
      h.band = human_bands[k];
      banded.push_back(h);
    }
    hanav::TermCycle cycle;
    cycle.penalty_epsilon = kEpsilon;
    cycle.robot_band = robot_band;
    cycle.banded_humans = banded;
    ASSERT_TRUE(term.prepare(cycle));
  }
  hanav::testing::Evaluation at(Knot robot, Knot human, bool with_jacobian = false) const {
    const TermWindow w{.robot = {robot}, .human = {human}, .human_radius = 0.3};
    return evaluate(term, w.input(), with_jacobian);
  }
  hanav::testing::FakeHost host;
  HumanRobotSafetyTerm term;
  std::vector<Knot> robot_band;
  std::vector<std::vector<Knot>> human_bands;
  std::vector<hanav::BandedHuman> banded;
};

TEST(HumanRobotSafetyTerm, SchemaDefaultsAreCohans) {
  const hanav::ParamSchema schema = HumanRobotSafetyTerm::schema();
  EXPECT_EQ(std::get<double>(*schema.find("min_human_robot_dist")->default_value), 0.6);
  EXPECT_EQ(std::get<double>(*schema.find("active_distance")->default_value), 2.0);
  EXPECT_TRUE(std::get<bool>(*schema.find("quadratic")->default_value));
  EXPECT_EQ(std::get<double>(*schema.find("weight_human_robot_safety")->default_value), 2.0);
  const Fixture f;
  const hanav::TermSignature s = f.term.signature();
  EXPECT_EQ(s.bands, hanav::TermBands::kRobotAndHuman);
  EXPECT_EQ(s.window, 1);
  EXPECT_EQ(s.residuals, 1);
  EXPECT_EQ(s.placement, hanav::TermPlacement::kEveryWindow);
  EXPECT_TRUE(s.analytic_jacobian);
}

TEST(HumanRobotSafetyTerm, QuadraticPenaltyBelowOnePointTwoFiveMetres) {
  const Fixture f;
  // Centres 1 m apart: dist = 1 − 0.34 − 0.3 = 0.36, gap = 0.6 + 0.01 − 0.36 = 0.25,
  // e = 0.25² + 0.25 = 0.3125, r = √2 · e.
  const auto e = f.at({0, 0, 0, 0.4}, {1.0, 0, 0, 0.4}, true);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.residuals[0], std::sqrt(2.0) * 0.3125, 1e-12);
  // d r / d robot x = √2 · (−(2 · 0.25 + 1)) · (x_r − x_h)/‖·‖ = √2 · 1.5; the human's is opposite.
  EXPECT_NEAR(e.jacobian_at(0, 0), std::sqrt(2.0) * 1.5, 1e-12);
  EXPECT_NEAR(e.jacobian_at(0, 4), -std::sqrt(2.0) * 1.5, 1e-12);
  EXPECT_EQ(e.jacobian_at(0, 1), 0.0);
  EXPECT_EQ(e.jacobian_at(0, 3), 0.0);
  // The penalty starts at a centre distance of 0.34 + 0.3 + 0.6 + 0.01 = 1.25 m.
  EXPECT_EQ(f.at({0, 0, 0, 0}, {0, 1.2501, 0, 0}).residuals[0], 0.0);
  EXPECT_GT(f.at({0, 0, 0, 0}, {0, 1.2499, 0, 0}).residuals[0], 0.0);
  // Each human's radius counts: a 0.5 m human 1 m away: gap = 0.61 − (1 − 0.84) = 0.45.
  const TermWindow big{.robot = {{0, 0, 0, 0}}, .human = {{1, 0, 0, 0}}, .human_radius = 0.5};
  EXPECT_NEAR(evaluate(f.term, big.input()).residuals[0], std::sqrt(2.0) * (0.45 * 0.45 + 0.45), 1e-12);
}

TEST(HumanRobotSafetyTerm, LinearFormOfHateb2) {
  const Fixture f({{"quadratic", false}, {"weight_human_robot_safety", 1.0}});
  const auto e = f.at({0, 0, 0, 0}, {0.6, 0.8, 0, 0}, true);  // centres 1 m apart, gap 0.25
  EXPECT_NEAR(e.residuals[0], 0.25, 1e-12);
  EXPECT_NEAR(e.jacobian_at(0, 0), 0.6, 1e-12);  // −1 · (−0.6 / 1)
  EXPECT_NEAR(e.jacobian_at(0, 1), 0.8, 1e-12);
}

TEST(HumanRobotSafetyTerm, ActiveOnlyWhileAHumanStartsWithinTwoMetres) {
  Fixture f;
  f.prepare({{2.5, 0, 0, 0.4}, {0, -2.1, 0, 0.4}});
  EXPECT_FALSE(f.term.active());
  EXPECT_EQ(f.term.signature().residuals, 0);
  f.prepare({{2.5, 0, 0, 0.4}, {1.2, 1.5, 0, 0.4}});  // the second is 1.92 m away
  EXPECT_TRUE(f.term.active());
  EXPECT_EQ(f.term.signature().residuals, 1);
  f.prepare({});  // no human band: nothing to gate
  EXPECT_TRUE(f.term.active());
  Fixture always({{"active_distance", 0.0}});
  always.prepare({{5.0, 0, 0, 0.4}});
  EXPECT_TRUE(always.term.active());
}

TEST(HumanRobotSafetyTerm, AnalyticJacobianMatchesCentralDifferences) {
  hanav::testing::RandomKnots random(1701);
  int active = 0;
  for (const bool quadratic : {true, false}) {
    const Fixture f({{"quadratic", quadratic}});
    for (int trial = 0; trial < 200; ++trial) {
      const Knot r = random.knot(random.uniform(-2, 2), random.uniform(-2, 2));
      const double angle = random.uniform(-3.1, 3.1);
      const double distance = random.uniform(0.05, 1.6);
      const Knot h = random.knot(r.x + distance * std::cos(angle), r.y + distance * std::sin(angle));
      const TermWindow w{.robot = {r}, .human = {h}};
      const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, w.input());
      ASSERT_TRUE(c.evaluated);
      EXPECT_LT(c.max_abs_error, 1e-6) << "trial " << trial << ": " << c.describe();
      active += evaluate(f.term, w.input()).residuals[0] != 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(active, 200);
}

TEST(HumanRobotSafetyTerm, DegenerateKnotsGiveFiniteOutput) {
  const Fixture f;
  for (const auto& [r, h] : {std::pair<Knot, Knot>{{1, 1, 0.3, 0.0}, {1, 1, 2.0, 0.0}},   // coincident, dt 0
                             std::pair<Knot, Knot>{{1, 1, 0.3, 0.4}, {1.2, 1, 0, 0}}}) {  // overlapping
    const auto e = f.at(r, h, true);
    EXPECT_TRUE(e.ok);
    EXPECT_TRUE(e.all_finite());
    EXPECT_GT(e.residuals[0], 0.0);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(f.at({nan, 0, 0, 0}, {0, 0, 0, 0}).ok);
}

}  // namespace
