// Unit tests of the `human_obstacle` term: lethal cells near the human bands attached per knot,
// the hand-computed clearance residual with the window's human radius, the robot `obstacle` term's
// association and residuals bit for bit for the same disc, no costmap, central differences,
// degenerate knots.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "human_obstacle_term.hpp"
#include "obstacle_term.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::HumanObstacleTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

constexpr double kEpsilon = 0.1;

// A 8 m x 5 m costmap at 0.1 m with lethal cells at the given points.
hanav::Costmap costmap_with(std::initializer_list<std::pair<double, double>> lethal) {
  hanav::Costmap map;
  hanav::GridGeometry g;
  g.size_x = 80;
  g.size_y = 50;
  g.resolution = 0.1;
  g.origin_x = -1.5;
  g.origin_y = -2.5;
  map.resize(g);
  for (const auto& [x, y] : lethal) {
    int mx = 0;
    int my = 0;
    if (map.world_to_map(x, y, mx, my)) map.set(static_cast<unsigned>(mx), static_cast<unsigned>(my), 254);
  }
  return map;
}

// A human band along y = `y`, knots 0.5 m apart.
std::vector<Knot> band_along(double y, int n = 10) {
  std::vector<Knot> band;
  for (int i = 0; i < n; ++i) band.push_back({0.5 * i, y, 0.0, i + 1 < n ? 0.4 : 0.0});
  return band;
}

struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {}) {
    const hanav::Status s =
        term.configure(hanav::testing::params_from_schema(HumanObstacleTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
  }
  void prepare(const hanav::Costmap* map, std::vector<hanav::BandedHuman>& humans) {
    hanav::TermCycle cycle;
    cycle.costmap = map;
    cycle.penalty_epsilon = kEpsilon;
    cycle.banded_humans = humans;
    ASSERT_TRUE(term.prepare(cycle));
  }
  hanav::testing::Evaluation at(int human_index, int knot, Knot p, double radius, bool with_jacobian = false) const {
    const TermWindow w{.human = {p}, .first_index = knot, .human_radius = radius};
    hanav::TermInput in = w.input();
    in.human_index = human_index;
    return evaluate(term, in, with_jacobian);
  }
  hanav::testing::FakeHost host;
  HumanObstacleTerm term;
};

TEST(HumanObstacleTerm, DefaultsAndSignature) {
  const auto schema = HumanObstacleTerm::schema();
  EXPECT_EQ(std::get<double>(*schema.find("min_obstacle_dist")->default_value), 0.3);
  EXPECT_EQ(std::get<double>(*schema.find("weight_obstacle")->default_value), 50.0);
  const Fixture f;
  const hanav::TermSignature s = f.term.signature();
  EXPECT_EQ(s.bands, hanav::TermBands::kHuman);
  EXPECT_EQ(s.window, 1);
  EXPECT_EQ(s.residuals, 1);
  EXPECT_EQ(s.placement, hanav::TermPlacement::kInterior);
  EXPECT_TRUE(s.analytic_jacobian);
}

TEST(HumanObstacleTerm, ClearanceOfTheHumanDisc) {
  Fixture f;
  const hanav::Costmap map = costmap_with({{2.05, 0.45}});
  const std::vector<Knot> band = band_along(0.0);
  std::vector<hanav::BandedHuman> humans(1);
  humans[0].band = band;
  humans[0].radius = 0.3;
  f.prepare(&map, humans);
  ASSERT_EQ(f.term.obstacle_points().size(), 1u);
  const hanav::Point2D c = f.term.obstacle_points()[0];
  EXPECT_NEAR(c.x, 2.05, 1e-9);
  EXPECT_NEAR(c.y, 0.45, 1e-9);
  // Knot 4 (2.0, 0): centre distance ‖(−0.05, −0.45)‖, clearance d = that − 0.3 < 0.3 + ε.
  ASSERT_EQ(f.term.associated(0, 4).size(), 1u);
  EXPECT_TRUE(f.term.associated(0, 0).empty());  // fixed start
  EXPECT_TRUE(f.term.associated(0, 9).empty());  // fixed goal
  const Knot p{2.0, 0.0, 0.0, 0.4};
  const double centre = std::hypot(p.x - c.x, p.y - c.y);
  const auto e = f.at(0, 4, p, 0.3, true);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.residuals[0], std::sqrt(50.0) * (0.3 + kEpsilon - (centre - 0.3)), 1e-12);
  EXPECT_NEAR(e.jacobian_at(0, 0), -std::sqrt(50.0) * (p.x - c.x) / centre, 1e-12);
  EXPECT_NEAR(e.jacobian_at(0, 1), -std::sqrt(50.0) * (p.y - c.y) / centre, 1e-12);
  // The window's human radius counts: a thinner human is clear sooner.
  const auto thin = f.at(0, 4, p, 0.0);
  EXPECT_NEAR(thin.residuals[0], std::sqrt(50.0) * std::max(0.0, 0.4 - centre), 1e-12);
  // Unknown band or knot: zero.
  EXPECT_EQ(f.at(3, 4, p, 0.3).residuals[0], 0.0);
  EXPECT_EQ(f.at(0, 40, p, 0.3).residuals[0], 0.0);
}

TEST(HumanObstacleTerm, SameAssociationAndResidualsAsTheRobotTerm) {
  const hanav::Costmap map = costmap_with(
      {{1.55, 0.55}, {2.55, -0.45}, {3.25, 0.75}, {0.55, -0.45}, {2.05, 0.25}, {2.15, 0.35}, {4.05, -0.35}});
  const std::vector<Knot> band = band_along(0.1);
  Fixture human({{"max_obstacles_per_knot", std::int64_t{3}}});
  std::vector<hanav::BandedHuman> humans(1);
  humans[0].band = band;
  humans[0].radius = 0.25;
  human.prepare(&map, humans);

  hanav::testing::FakeHost host;
  host.robot_limits.footprint_radius = 0.25;
  hanav::plugins::ObstacleTerm robot;
  ASSERT_TRUE(robot.configure(hanav::testing::params_from_schema(hanav::plugins::ObstacleTerm::schema(),
                                                                 {{"inflation_dist", 0.0},
                                                                  {"obstacles_behind_robot_dist", 100.0},
                                                                  {"max_obstacles_per_knot", std::int64_t{3}}}),
                              host));
  hanav::TermCycle cycle;
  cycle.costmap = &map;
  cycle.penalty_epsilon = kEpsilon;
  cycle.robot_band = band;
  ASSERT_TRUE(robot.prepare(cycle));
  ASSERT_EQ(human.term.signature().residuals, robot.signature().residuals);
  EXPECT_GT(human.term.signature().residuals, 1);
  hanav::testing::RandomKnots random(19);
  for (int knot = 1; knot + 1 < static_cast<int>(band.size()); ++knot) {
    const auto h = human.term.associated(0, knot);
    const auto r = robot.associated(knot);
    ASSERT_EQ(h.size(), r.size()) << knot;
    for (std::size_t k = 0; k < h.size(); ++k) {
      EXPECT_EQ(h[k].x, r[k].x);
      EXPECT_EQ(h[k].y, r[k].y);
    }
    for (int trial = 0; trial < 10; ++trial) {
      const Knot p = random.knot(band[static_cast<std::size_t>(knot)].x, band[static_cast<std::size_t>(knot)].y);
      const auto he = human.at(0, knot, p, 0.25, true);
      const auto re = evaluate(robot, TermWindow{.robot = {p}, .first_index = knot}.input(), true);
      EXPECT_EQ(he.residuals, re.residuals);
      EXPECT_EQ(he.jacobian, re.jacobian);
    }
  }
}

TEST(HumanObstacleTerm, NoCostmapOrNoHumans) {
  Fixture f;
  const std::vector<Knot> band = band_along(0.0);
  std::vector<hanav::BandedHuman> humans(1);
  humans[0].band = band;
  f.prepare(nullptr, humans);
  EXPECT_EQ(f.term.signature().residuals, 1);
  EXPECT_EQ(f.at(0, 4, band[4], 0.3).residuals[0], 0.0);
  const hanav::Costmap map = costmap_with({{2.05, 0.45}});
  std::vector<hanav::BandedHuman> none;
  f.prepare(&map, none);
  EXPECT_TRUE(f.term.obstacle_points().empty());
  EXPECT_EQ(f.at(0, 4, band[4], 0.3).residuals[0], 0.0);
}

TEST(HumanObstacleTerm, JacobianAndDegenerateKnots) {
  Fixture f({{"obstacle_cost_exponent", 2.0}});
  const hanav::Costmap map = costmap_with({{1.55, 0.25}, {2.55, -0.25}, {3.05, 0.35}});
  const std::vector<Knot> band = band_along(0.0);
  std::vector<hanav::BandedHuman> humans(1);
  humans[0].band = band;
  f.prepare(&map, humans);
  hanav::testing::RandomKnots random(23);
  int active = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int knot = 1 + trial % 8;
    const TermWindow w{.human = {random.knot(band[static_cast<std::size_t>(knot)].x, 0.0)}, .first_index = knot};
    hanav::TermInput in = w.input();
    in.human_index = 0;
    const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, in);
    ASSERT_TRUE(c.evaluated);
    EXPECT_LT(c.max_abs_error, 1e-5) << c.describe();
    for (const double r : evaluate(f.term, in).residuals) active += r != 0.0 ? 1 : 0;
  }
  EXPECT_GT(active, 30);
  const hanav::Point2D c = f.term.obstacle_points()[0];
  for (int knot = 1; knot < 9; ++knot) {
    const auto on = f.at(0, knot, {c.x, c.y, 0.0, 0.0}, 0.3, true);  // on top of an obstacle
    EXPECT_TRUE(on.ok);
    EXPECT_TRUE(on.all_finite());
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(f.at(0, 3, {nan, 0, 0, 0}, 0.3).ok);
}

}  // namespace
