// Unit tests of the `human_via_point` term: via points picked along the prediction every
// via_point_separation, attached to the nearest knot of the human band and clamped to its free
// knots (not the robot band's), one per knot, no residuals without a prediction, hand-computed
// residual and Jacobian, central differences, degenerate knots.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "human_via_point_term.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::HumanViaPointTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

// A band of `n` knots 0.5 m apart along +x.
std::vector<Knot> straight_band(int n) {
  std::vector<Knot> band;
  for (int i = 0; i < n; ++i) band.push_back({0.5 * i, 0.0, 0.0, i + 1 < n ? 0.4 : 0.0});
  return band;
}

// A predicted path along y = `y` with a pose every 0.25 m, from x0 to x1.
hanav::TimedPath path_along(double x0, double x1, double y) {
  hanav::TimedPath path;
  for (int i = 0; x0 + 0.25 * i <= x1 + 1e-9; ++i) path.push_back({{x0 + 0.25 * i, y, 0.0}, {}, 0.2 * i});
  return path;
}

struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {}) {
    const hanav::Status s =
        term.configure(hanav::testing::params_from_schema(HumanViaPointTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
  }
  void prepare(std::vector<hanav::BandedHuman>& humans, int robot_band_size = 20) {
    const std::vector<Knot> robot = straight_band(robot_band_size);
    hanav::TermCycle cycle;
    cycle.robot_band = robot;
    cycle.banded_humans = humans;
    ASSERT_TRUE(term.prepare(cycle));
  }
  hanav::testing::Evaluation at(int human_index, int knot, Knot p, bool with_jacobian = false) const {
    const TermWindow w{.human = {p}, .first_index = knot};
    hanav::TermInput in = w.input();
    in.human_index = human_index;
    return evaluate(term, in, with_jacobian);
  }
  hanav::testing::FakeHost host;
  HumanViaPointTerm term;
};

TEST(HumanViaPointTerm, DefaultsAndSignature) {
  const auto schema = HumanViaPointTerm::schema();
  EXPECT_EQ(std::get<double>(*schema.find("via_point_separation")->default_value), 0.2);
  EXPECT_EQ(std::get<double>(*schema.find("weight_viapoint")->default_value), 0.5);
  const Fixture f;
  const hanav::TermSignature s = f.term.signature();
  EXPECT_EQ(s.bands, hanav::TermBands::kHuman);
  EXPECT_EQ(s.window, 1);
  EXPECT_EQ(s.placement, hanav::TermPlacement::kInterior);
  EXPECT_EQ(s.residuals, 0);  // nothing attached before a prepare
}

TEST(HumanViaPointTerm, ViaPointsEverySeparationOnTheNearestKnot) {
  Fixture f({{"via_point_separation", 0.4}});
  const std::vector<Knot> band = straight_band(10);
  const hanav::TimedPath path = path_along(0.0, 4.5, 0.2);
  std::vector<hanav::BandedHuman> humans(1);
  humans[0].band = band;
  humans[0].prediction = &path;
  f.prepare(humans);
  EXPECT_EQ(f.term.signature().residuals, 1);
  // Poses 0.25 m apart, separation 0.4: via points at x = 0.5, 1.0, …, 4.5 (every second pose after
  // the start). Each lands on the knot below it; 4.5 (knot 9, the fixed goal) moves to knot 8, which
  // keeps its own, nearer via point (4.0, 0.2).
  EXPECT_FALSE(f.term.via_point_at(0, 0));
  for (int k = 1; k <= 8; ++k) {
    const auto via = f.term.via_point_at(0, k);
    ASSERT_TRUE(via) << k;
    EXPECT_NEAR(via->x, 0.5 * k, 1e-12);
    EXPECT_NEAR(via->y, 0.2, 1e-12);
  }
  EXPECT_FALSE(f.term.via_point_at(0, 9));
  // r = √0.5 · ‖p − via‖, gradient √0.5 · (p − via) / ‖p − via‖.
  const auto e = f.at(0, 3, {1.5, 0.0, 0.0, 0.4}, true);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.residuals[0], std::sqrt(0.5) * 0.2, 1e-12);
  EXPECT_NEAR(e.jacobian_at(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(e.jacobian_at(0, 1), -std::sqrt(0.5), 1e-12);
  EXPECT_EQ(e.jacobian_at(0, 2), 0.0);
  EXPECT_EQ(e.jacobian_at(0, 3), 0.0);
}

TEST(HumanViaPointTerm, ClampsToTheHumanBandNotTheRobotBand) {
  Fixture f({{"via_point_separation", 0.4}});
  // A 4-knot human band (x = 0 … 1.5) beside a 20-knot robot band; the prediction goes on to x = 3.
  const std::vector<Knot> band = straight_band(4);
  const hanav::TimedPath path = path_along(-1.0, 3.0, 0.1);
  std::vector<hanav::BandedHuman> humans(1);
  humans[0].band = band;
  humans[0].prediction = &path;
  f.prepare(humans, 20);
  // Via points behind the start land on knot 1, those past the goal on knot 2 = n − 2 (CoHAN's clamp
  // with the robot band's size would have allowed knot 3, the fixed goal, and beyond).
  EXPECT_FALSE(f.term.via_point_at(0, 0));
  ASSERT_TRUE(f.term.via_point_at(0, 1));
  ASSERT_TRUE(f.term.via_point_at(0, 2));
  EXPECT_FALSE(f.term.via_point_at(0, 3));
  EXPECT_NEAR(f.term.via_point_at(0, 1)->x, 0.5, 1e-12);  // the nearest of those on knot 1
  EXPECT_NEAR(f.term.via_point_at(0, 2)->x, 1.0, 1e-12);
}

TEST(HumanViaPointTerm, NoPredictionNoSeparationNoResiduals) {
  const std::vector<Knot> band = straight_band(10);
  const hanav::TimedPath path = path_along(0.0, 4.5, 0.2);
  {
    Fixture f;
    std::vector<hanav::BandedHuman> humans(2);
    humans[0].band = band;  // no prediction
    humans[1].band = band;
    f.prepare(humans);
    EXPECT_EQ(f.term.signature().residuals, 0);
  }
  {
    Fixture f({{"via_point_separation", -0.1}});  // TEB's "off"
    std::vector<hanav::BandedHuman> humans(1);
    humans[0].band = band;
    humans[0].prediction = &path;
    f.prepare(humans);
    EXPECT_EQ(f.term.signature().residuals, 0);
  }
  {
    // Band 1 has a prediction, band 0 not: band 0's windows (and unknown bands) give 0.
    Fixture f;
    std::vector<hanav::BandedHuman> humans(2);
    humans[0].band = band;
    humans[1].band = band;
    humans[1].prediction = &path;
    f.prepare(humans);
    ASSERT_EQ(f.term.signature().residuals, 1);
    EXPECT_EQ(f.at(0, 3, {7, 7, 0, 0.4}).residuals[0], 0.0);
    EXPECT_EQ(f.at(5, 3, {7, 7, 0, 0.4}).residuals[0], 0.0);
    EXPECT_EQ(f.at(1, 42, {7, 7, 0, 0.4}).residuals[0], 0.0);
    EXPECT_GT(f.at(1, 3, {7, 7, 0, 0.4}).residuals[0], 0.0);
  }
}

TEST(HumanViaPointTerm, JacobianAndDegenerateKnots) {
  Fixture f;
  const std::vector<Knot> band = straight_band(10);
  const hanav::TimedPath path = path_along(0.0, 4.5, 0.3);
  std::vector<hanav::BandedHuman> humans(1);
  humans[0].band = band;
  humans[0].prediction = &path;
  f.prepare(humans);
  hanav::testing::RandomKnots random(8);
  for (int trial = 0; trial < 100; ++trial) {
    const int knot = 1 + trial % 8;
    const TermWindow w{.human = {random.knot(0.5 * knot, 0.0)}, .first_index = knot};
    hanav::TermInput in = w.input();
    in.human_index = 0;
    const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, in);
    ASSERT_TRUE(c.evaluated);
    EXPECT_LT(c.max_abs_error, 1e-6) << c.describe();
  }
  const auto via = f.term.via_point_at(0, 4);
  ASSERT_TRUE(via);
  const auto on = f.at(0, 4, {via->x, via->y, 0.0, 0.0}, true);
  EXPECT_TRUE(on.ok);
  EXPECT_TRUE(on.all_finite());
  EXPECT_EQ(on.residuals[0], 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(f.at(0, 4, {nan, 0, 0, 0}).ok);
}

}  // namespace
