// Unit tests of the `dynamic_obstacle` term: residual layout, hand-computed penalties at the knot's
// time (constant-velocity prediction), the per-knot choice of the nearest humans, the analytic
// Jacobian against central differences, and degenerate input.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dynamic_obstacle_term.hpp"
#include "hanav/world.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::DynamicObstacleTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

constexpr double kEpsilon = 0.01;
constexpr double kRadius = 0.34;

hanav::HumanTrack human(int id, double x, double y, double vx = 0.0, double vy = 0.0, double radius = 0.3) {
  hanav::HumanTrack h;
  h.id = id;
  h.pose = {x, y, 0.0};
  h.velocity = {vx, vy, 0.0};
  h.radius = radius;
  return h;
}

// Knots every 0.5 m along +x at height y, 0.5 s apart (knot i at t = 0.5 i).
std::vector<Knot> straight_band(double y = 0.0, int count = 5) {
  std::vector<Knot> band;
  for (int i = 0; i < count; ++i) band.push_back({0.5 * i, y, 0.0, i + 1 < count ? 0.5 : 0.0});
  return band;
}

struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {}) {
    host.robot_limits.footprint_radius = kRadius;
    const hanav::Status s =
        term.configure(hanav::testing::params_from_schema(DynamicObstacleTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
  }
  void prepare(std::vector<hanav::HumanTrack> humans, std::vector<Knot> knots, bool with_world = true,
               std::vector<hanav::BandedHuman> banded = {}) {
    world.humans = std::move(humans);
    band = std::move(knots);
    banded_ = std::move(banded);
    hanav::TermCycle cycle;
    cycle.world = with_world ? &world : nullptr;
    cycle.banded_humans = banded_;
    cycle.robot_band = band;
    cycle.penalty_epsilon = kEpsilon;
    ASSERT_TRUE(term.prepare(cycle));
  }
  hanav::testing::Evaluation at(int index, Knot knot, double time, bool with_jacobian = false) const {
    const TermWindow w{
        .robot = {knot}, .first_index = index, .band_size = static_cast<int>(band.size()), .time_at_first = time};
    return evaluate(term, w.input(), with_jacobian);
  }
  hanav::testing::FakeHost host;
  DynamicObstacleTerm term;
  hanav::WorldSnapshot world;
  std::vector<Knot> band;
  std::vector<hanav::BandedHuman> banded_;
};

TEST(DynamicObstacleTerm, ResidualLayout) {
  // One slot per human to evaluate (at least one), two residuals each with inflation.
  const Fixture inflated;
  EXPECT_EQ(inflated.term.signature().residuals, 2);
  EXPECT_EQ(inflated.term.signature().window, 1);
  EXPECT_EQ(inflated.term.signature().placement, hanav::TermPlacement::kInterior);
  EXPECT_TRUE(inflated.term.signature().analytic_jacobian);
  Fixture three({{"dynamic_obstacle_inflation_dist", 0.0}, {"max_obstacles", std::int64_t{8}}});
  EXPECT_EQ(three.term.signature().residuals, 1);
  three.prepare({human(1, 2.0, 1.0, 0.0, 0.0), human(2, 3.0, 1.0, 0.0, 0.0), human(3, 4.0, 1.0, 0.0, 0.0)},
                straight_band(1.0));
  EXPECT_EQ(three.term.signature().residuals, 3);
  Fixture capped({{"max_obstacles", std::int64_t{2}}});
  capped.prepare({human(1, 2.0, 1.0, 0.0, 0.0), human(2, 3.0, 1.0, 0.0, 0.0), human(3, 4.0, 1.0, 0.0, 0.0)},
                 straight_band(1.0));
  EXPECT_EQ(capped.term.signature().residuals, 4);
  hanav::testing::FakeHost host;
  DynamicObstacleTerm term;
  EXPECT_FALSE(term.configure(
      hanav::testing::params_from_schema(DynamicObstacleTerm::schema(), {{"max_obstacles", std::int64_t{9}}}), host));
}

TEST(DynamicObstacleTerm, PenaltyAtTheKnotsTime) {
  Fixture f;
  // Walking towards -x at 0.5 m/s from (2, 1): at t = 2 s it stands on the knot at (1, 1).
  f.prepare({human(7, 2.0, 1.0, -0.5, 0.0)}, straight_band(1.0));
  const auto e = f.at(2, {1.0, 1.0, 0.0, 0.5}, 2.0, true);
  ASSERT_TRUE(e.ok);
  // d = 0 - 0.34 - 0.3 = -0.64.
  EXPECT_NEAR(e.residuals[0], std::sqrt(50.0) * (0.3 + 0.01 + 0.64), 1e-12);
  EXPECT_NEAR(e.residuals[1], std::sqrt(0.1) * (0.6 + 0.64), 1e-12);
  // At t = 0 it is 1 m away: d = 0.36, inside inflation only.
  const auto now = f.at(2, {1.0, 1.0, 0.0, 0.5}, 0.0, true);
  EXPECT_EQ(now.residuals[0], 0.0);
  EXPECT_NEAR(now.residuals[1], std::sqrt(0.1) * (0.6 - 0.36), 1e-12);
  // Moving the knot away from the human (-x) lowers the inflation residual.
  EXPECT_NEAR(now.jacobian_at(1, 0), std::sqrt(0.1), 1e-12);
  // Far away and far in time: zero.
  for (const double r : f.at(2, {1.0, 1.0, 0.0, 0.5}, 10.0).residuals) EXPECT_EQ(r, 0.0);
}

TEST(DynamicObstacleTerm, EachKnotTakesItsNearestHumansAtItsTime) {
  Fixture f({{"max_obstacles", std::int64_t{2}}});
  // Knots at t = 0.5, 1.0, 1.5 s. C runs towards -x at 2 m/s and crosses knot 2 at t = 1 s.
  f.prepare({human(1, 0.5, 0.6), human(2, 2.0, 1.0), human(3, 3.0, 0.0, -2.0, 0.0)}, straight_band());
  const auto ids = [&](int knot) {
    std::vector<int> out;
    for (const auto& h : f.term.selected(knot)) out.push_back(h.id);
    return out;
  };
  EXPECT_EQ(ids(1), (std::vector<int>{1, 3}));
  EXPECT_EQ(ids(2), (std::vector<int>{3, 1}));
  EXPECT_EQ(ids(3), (std::vector<int>{2, 1}));
  EXPECT_TRUE(ids(0).empty());
  EXPECT_TRUE(ids(4).empty());
  // A larger radius counts: a human with a 1 m radius at 1.2 m is nearer than one of 0.3 m at 0.9 m.
  Fixture g({{"max_obstacles", std::int64_t{1}}});
  g.prepare({human(1, 1.0, 0.9), human(2, 1.0, -1.2, 0, 0, 1.0)}, straight_band());
  ASSERT_EQ(g.term.selected(2).size(), 1u);
  EXPECT_EQ(g.term.selected(2)[0].id, 2);
}

TEST(DynamicObstacleTerm, HumansWithABandOfTheirOwnAreNotCountedTwice) {
  Fixture f({{"max_obstacles", std::int64_t{2}}});
  hanav::BandedHuman banded;
  banded.id = 3;
  f.prepare({human(1, 0.5, 0.6), human(2, 2.0, 1.0), human(3, 3.0, 0.0, -2.0, 0.0)}, straight_band(), true, {banded});
  for (int knot = 1; knot <= 3; ++knot)
    for (const auto& h : f.term.selected(knot)) EXPECT_NE(h.id, 3) << "knot " << knot;
  EXPECT_EQ(f.term.selected(2).size(), 2u);  // humans 1 and 2 instead
  // With every human banded the term binds no window.
  hanav::BandedHuman b1, b2;
  b1.id = 1;
  b2.id = 2;
  f.prepare({human(1, 0.5, 0.6), human(2, 2.0, 1.0)}, straight_band(), true, {b1, b2});
  EXPECT_EQ(f.term.signature().residuals, 0);
}

TEST(DynamicObstacleTerm, NoWorldOrNoHumansGivesZero) {
  Fixture f;
  f.prepare({human(1, 1.0, 0.0)}, straight_band(), /*with_world=*/false);
  const auto e = f.at(2, {1.0, 0.0, 0.0, 0.5}, 1.0, true);
  EXPECT_TRUE(e.ok);
  for (const double r : e.residuals) EXPECT_EQ(r, 0.0);
  for (const double j : e.jacobian) EXPECT_EQ(j, 0.0);
  f.prepare({}, straight_band());
  for (const double r : f.at(2, {1.0, 0.0, 0.0, 0.5}, 1.0).residuals) EXPECT_EQ(r, 0.0);
  for (const double r : f.at(-1, {1.0, 0.0, 0.0, 0.5}, 1.0).residuals) EXPECT_EQ(r, 0.0);
}

TEST(DynamicObstacleTerm, AnalyticJacobianMatchesCentralDifferences) {
  hanav::testing::RandomKnots random(77);
  std::vector<hanav::HumanTrack> humans;
  for (int id = 1; id <= 6; ++id) {
    humans.push_back(human(id, random.uniform(-0.5, 2.5), random.uniform(-1, 1), random.uniform(-0.6, 0.6),
                           random.uniform(-0.6, 0.6), random.uniform(0.2, 0.4)));
  }
  Fixture f;
  f.prepare(humans, straight_band());
  int active = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int index = 1 + trial % 3;
    const Knot& k = f.band[static_cast<std::size_t>(index)];
    const TermWindow w{.robot = {random.knot(k.x, k.y)},
                       .first_index = index,
                       .band_size = 5,
                       .time_at_first = random.uniform(0.0, 2.0)};
    const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, w.input());
    ASSERT_TRUE(c.evaluated);
    EXPECT_LT(c.max_abs_error, 1e-6) << "trial " << trial << ": " << c.describe();
    for (const double r : evaluate(f.term, w.input()).residuals) active += r > 0.0 ? 1 : 0;
  }
  EXPECT_GT(active, 300);
}

TEST(DynamicObstacleTerm, DegenerateInput) {
  Fixture f;
  f.prepare({human(1, 1.0, 0.0)}, std::vector<Knot>(5, Knot{1.0, 0.0, 0.0, 0.0}));  // coincident, dt = 0
  const auto e = f.at(2, {1.0, 0.0, 0.0, 0.0}, 0.0, true);                          // on top of the human
  EXPECT_TRUE(e.ok);
  EXPECT_TRUE(e.all_finite());
  EXPECT_GT(e.residuals[0], 0.0);
  EXPECT_FALSE(f.at(2, {std::nan(""), 0.0, 0.0, 0.5}, 0.0).ok);
}

}  // namespace
