// Unit tests of the `obstacle` term: residual layout, hand-computed clearance and inflation
// penalties, TEB's non-legacy association (forced inclusion, cutoff, closest left and right with the
// corrected side test, nearest-first cap), the costmap filters (behind the robot, reach of the band),
// the analytic Jacobian against central differences, degenerate input, and the association's bucket
// search against a plain scan of every obstacle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "hanav/costmap.hpp"
#include "hanav/sdk/random.hpp"
#include "obstacle_term.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"

namespace {

using hanav::Knot;
using hanav::Point2D;
using hanav::plugins::ObstacleTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

constexpr double kEpsilon = 0.01;
constexpr double kRadius = 0.34;

// 6 m x 6 m at 0.1 m; cell centres at multiples of 0.1 m from -3.0 to 2.9.
hanav::Costmap empty_map() {
  hanav::GridGeometry g;
  g.size_x = 60;
  g.size_y = 60;
  g.resolution = 0.1;
  g.origin_x = -3.05;
  g.origin_y = -3.05;
  return hanav::Costmap(g);
}

void set_lethal(hanav::Costmap& map, double x, double y) {
  int mx = 0;
  int my = 0;
  ASSERT_TRUE(map.world_to_map(x, y, mx, my));
  map.set(static_cast<unsigned>(mx), static_cast<unsigned>(my), hanav::cost::kLethal);
}

// Knots every 0.5 m along +x at height y, heading +x.
std::vector<Knot> straight_band(double y = 0.0, int count = 5) {
  std::vector<Knot> band;
  for (int i = 0; i < count; ++i) band.push_back({0.5 * i, y, 0.0, i + 1 < count ? 0.5 : 0.0});
  return band;
}

bool near(const Point2D& a, double x, double y) { return std::abs(a.x - x) < 1e-9 && std::abs(a.y - y) < 1e-9; }

struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {}) {
    host.robot_limits.footprint_radius = kRadius;
    const hanav::Status s = term.configure(hanav::testing::params_from_schema(ObstacleTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
  }
  void prepare(const hanav::Costmap* map, std::vector<Knot> knots) {
    band = std::move(knots);
    hanav::TermCycle cycle;
    cycle.costmap = map;
    cycle.robot_band = band;
    cycle.penalty_epsilon = kEpsilon;
    ASSERT_TRUE(term.prepare(cycle));
  }
  hanav::testing::Evaluation at(int index, Knot knot, bool with_jacobian = false) const {
    const TermWindow w{.robot = {knot}, .first_index = index, .band_size = static_cast<int>(band.size())};
    return evaluate(term, w.input(), with_jacobian);
  }
  hanav::testing::FakeHost host;
  ObstacleTerm term;
  std::vector<Knot> band;
};

TEST(ObstacleTerm, SlotsFollowTheMostAttachedObstaclesWithTwoResidualsEachWhenInflated) {
  const Fixture inflated;
  // Before any prepare (and in open space) one slot: clearance + inflation.
  EXPECT_EQ(inflated.term.signature().residuals, 2);
  EXPECT_EQ(inflated.term.signature().window, 1);
  EXPECT_EQ(inflated.term.signature().placement, hanav::TermPlacement::kInterior);
  EXPECT_TRUE(inflated.term.signature().analytic_jacobian);
  const Fixture plain({{"inflation_dist", 0.2}});
  EXPECT_EQ(plain.term.signature().residuals, 1);
  // Two obstacles close to knot 2: two slots.
  hanav::Costmap map = empty_map();
  set_lethal(map, 1.0, 0.5);
  set_lethal(map, 1.0, -0.5);
  Fixture f;
  f.prepare(&map, straight_band());
  EXPECT_EQ(f.term.associated(2).size(), 2u);
  EXPECT_EQ(f.term.signature().residuals, 4);
  const hanav::Costmap open = empty_map();
  f.prepare(&open, straight_band());
  EXPECT_EQ(f.term.signature().residuals, 2);
}

TEST(ObstacleTerm, RefusesMoreThanSixteenResiduals) {
  hanav::testing::FakeHost host;
  ObstacleTerm term;
  const hanav::Status s = term.configure(
      hanav::testing::params_from_schema(ObstacleTerm::schema(), {{"max_obstacles_per_knot", std::int64_t{9}}}), host);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("max_obstacles_per_knot"), std::string::npos);
}

TEST(ObstacleTerm, HandComputedClearanceAndInflation) {
  hanav::Costmap map = empty_map();
  set_lethal(map, 1.0, 0.5);
  Fixture f;
  f.prepare(&map, straight_band());
  ASSERT_EQ(f.term.associated(2).size(), 1u);
  ASSERT_EQ(f.term.signature().residuals, 2);  // one slot: clearance, inflation
  // Knot 2 at (1, 0): d = 0.5 - 0.34 = 0.16; e0 = 0.3 + 0.01 - 0.16; e1 = 0.6 - 0.16.
  const auto e = f.at(2, {1.0, 0.0, 0.0, 0.5}, true);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.residuals[0], std::sqrt(50.0) * 0.15, 1e-12);
  EXPECT_NEAR(e.residuals[1], std::sqrt(0.1) * 0.44, 1e-12);
  // Moving towards the obstacle (+y) increases both residuals.
  EXPECT_NEAR(e.jacobian_at(0, 1), std::sqrt(50.0), 1e-12);
  EXPECT_NEAR(e.jacobian_at(1, 1), std::sqrt(0.1), 1e-12);
  EXPECT_NEAR(e.jacobian_at(0, 0), 0.0, 1e-12);
  // The association is fixed for the cycle; the residual follows the knot.
  const auto away = f.at(2, {1.0, -1.0, 0.0, 0.5});
  for (const double r : away.residuals) EXPECT_EQ(r, 0.0);
}

TEST(ObstacleTerm, ZeroWhenClearOfEveryObstacle) {
  hanav::Costmap map = empty_map();
  set_lethal(map, 1.0, 1.0);   // d = 0.66 at knot 2: beyond min_obstacle_dist and inflation_dist
  set_lethal(map, 1.0, -0.8);  // d = 0.46: beyond min_obstacle_dist + ε, inside inflation_dist
  Fixture f;
  f.prepare(&map, straight_band());
  const int slots = f.term.signature().residuals / 2;
  ASSERT_EQ(slots, 2);
  const auto e = f.at(2, {1.0, 0.0, 0.0, 0.5});
  for (int k = 0; k < slots; ++k) EXPECT_EQ(e.residuals[static_cast<std::size_t>(k)], 0.0);
  const double inflation = e.residuals[2] + e.residuals[3];
  EXPECT_NEAR(inflation, std::sqrt(0.1) * (0.6 - 0.46), 1e-9);
  Fixture g({{"inflation_dist", 0.0}});
  g.prepare(&map, straight_band());
  for (const double r : g.at(2, {1.0, 0.0, 0.0, 0.5}).residuals) EXPECT_EQ(r, 0.0);
}

TEST(ObstacleTerm, AssociationForcesCloseObstaclesAndKeepsTheClosestOnEachSide) {
  hanav::Costmap map = empty_map();
  set_lethal(map, 1.0, 0.5);   // d = 0.16 < 1.5 * 0.3: forced
  set_lethal(map, 1.0, 1.0);   // left, d = 0.66
  set_lethal(map, 1.0, 1.2);   // left, farther: dropped
  set_lethal(map, 1.0, -1.3);  // right, d = 0.96
  set_lethal(map, 1.0, -1.5);  // right, farther: dropped
  set_lethal(map, 1.0, 2.5);   // d = 2.16 > 5 * 0.3: beyond the cutoff
  Fixture f;
  f.prepare(&map, straight_band());
  const auto attached = f.term.associated(2);
  ASSERT_EQ(attached.size(), 3u);
  EXPECT_TRUE(near(attached[0], 1.0, 0.5));
  EXPECT_TRUE(near(attached[1], 1.0, 1.0));
  EXPECT_TRUE(near(attached[2], 1.0, -1.3));
}

TEST(ObstacleTerm, SideIsTakenRelativeToTheKnotNotTheOrigin) {
  // The band runs along y = 2; both obstacles have y > 0 but lie on opposite sides of it. HATEB's
  // test (heading x absolute centroid) would call both "left" and keep only the nearer.
  hanav::Costmap map = empty_map();
  set_lethal(map, 1.0, 2.8);  // left of the band, d = 0.46
  set_lethal(map, 1.0, 1.1);  // right of the band, d = 0.56
  Fixture f;
  f.prepare(&map, straight_band(2.0));
  const auto attached = f.term.associated(2);
  ASSERT_EQ(attached.size(), 2u);
  EXPECT_TRUE(near(attached[0], 1.0, 2.8));
  EXPECT_TRUE(near(attached[1], 1.0, 1.1));
}

TEST(ObstacleTerm, KeepsTheNearestObstaclesWhenMoreAreAttached) {
  hanav::Costmap map = empty_map();
  for (int i = 5; i <= 15; ++i) set_lethal(map, 0.1 * i, 0.5);  // a wall, all forced at knot 2
  Fixture f;
  f.prepare(&map, straight_band());
  const auto attached = f.term.associated(2);
  ASSERT_EQ(attached.size(), 4u);
  EXPECT_TRUE(near(attached[0], 1.0, 0.5));
  for (const Point2D& c : attached) EXPECT_LE(std::hypot(c.x - 1.0, c.y), 0.539);
  // All four slots are in use and ordered by distance.
  const auto e = f.at(2, {1.0, 0.0, 0.0, 0.5});
  for (int k = 0; k < 3; ++k)
    EXPECT_GE(e.residuals[static_cast<std::size_t>(k)], e.residuals[static_cast<std::size_t>(k + 1)]);
  EXPECT_GT(e.residuals[3], 0.0);
}

TEST(ObstacleTerm, IgnoresCellsFarBehindTheRobotAndOutOfReach) {
  hanav::Costmap map = empty_map();
  set_lethal(map, -2.5, 0.5);  // behind the robot (knot 0 faces +x), 2.55 m away: ignored
  set_lethal(map, -1.0, 0.8);  // behind, 1.28 m away: kept
  set_lethal(map, 2.8, 2.8);   // ahead, but beyond reach of every interior knot
  set_lethal(map, 2.0, 0.0);   // ahead: kept
  Fixture f;
  // The band turns back behind the robot so that every cell is within reach of some knot.
  f.prepare(&map, {{0, 0, 0, 0.5}, {-0.5, 0, 3.1, 0.5}, {-1.5, 0, 3.1, 0.5}, {0.5, 0, 0, 0.5}, {1.0, 0, 0, 0}});
  const auto points = f.term.obstacle_points();
  const auto has = [&](double x, double y) {
    return std::any_of(points.begin(), points.end(), [&](const Point2D& p) { return near(p, x, y); });
  };
  EXPECT_FALSE(has(-2.5, 0.5));
  EXPECT_TRUE(has(-1.0, 0.8));
  EXPECT_FALSE(has(2.8, 2.8));
  EXPECT_TRUE(has(2.0, 0.0));
  EXPECT_EQ(points.size(), 2u);
}

TEST(ObstacleTerm, FixedKnotsAndMissingCostmapGiveZero) {
  hanav::Costmap map = empty_map();
  set_lethal(map, 0.0, 0.3);
  Fixture f;
  f.prepare(&map, straight_band());
  EXPECT_TRUE(f.term.associated(0).empty());
  EXPECT_TRUE(f.term.associated(4).empty());
  EXPECT_TRUE(f.term.associated(99).empty());
  for (const double r : f.at(0, {0.0, 0.0, 0.0, 0.5}).residuals) EXPECT_EQ(r, 0.0);
  for (const double r : f.at(42, {0.0, 0.0, 0.0, 0.5}).residuals) EXPECT_EQ(r, 0.0);
  f.prepare(nullptr, straight_band());
  const auto e = f.at(1, {0.0, 0.3, 0.0, 0.5}, true);
  EXPECT_TRUE(e.ok);
  for (const double r : e.residuals) EXPECT_EQ(r, 0.0);
  for (const double j : e.jacobian) EXPECT_EQ(j, 0.0);
}

TEST(ObstacleTerm, CostExponentShapesTheClearancePenalty) {
  hanav::Costmap map = empty_map();
  set_lethal(map, 1.0, 0.5);
  Fixture f({{"obstacle_cost_exponent", 2.0}});
  f.prepare(&map, straight_band());
  // e0 = 0.3 * (0.15 / 0.3)^2.
  EXPECT_NEAR(f.at(2, {1.0, 0.0, 0.0, 0.5}).residuals[0], std::sqrt(50.0) * 0.075, 1e-12);
}

TEST(ObstacleTerm, AnalyticJacobianMatchesCentralDifferences) {
  hanav::testing::RandomKnots random(2024);
  hanav::Costmap map = empty_map();
  for (int i = 0; i < 40; ++i) set_lethal(map, random.uniform(-0.5, 2.5), random.uniform(-1.2, 1.2));
  int active = 0;
  for (const double exponent : {1.0, 2.0, 0.5}) {
    Fixture f({{"obstacle_cost_exponent", exponent}});
    f.prepare(&map, straight_band());
    for (int trial = 0; trial < 100; ++trial) {
      const int index = 1 + trial % 3;
      const Knot& k = f.band[static_cast<std::size_t>(index)];
      const TermWindow w{.robot = {random.knot(k.x, k.y)}, .first_index = index, .band_size = 5};
      const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, w.input());
      ASSERT_TRUE(c.evaluated);
      EXPECT_LT(c.max_abs_error, 1e-6) << "exponent " << exponent << " trial " << trial << ": " << c.describe();
      for (const double r : evaluate(f.term, w.input()).residuals) active += r > 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(active, 300);
}

TEST(ObstacleTerm, KnotOnTopOfAnObstacleIsFinite) {
  hanav::Costmap map = empty_map();
  set_lethal(map, 1.0, 0.0);
  Fixture f;
  f.prepare(&map, straight_band());
  const auto e = f.at(2, {1.0, 0.0, 0.0, 0.0}, true);
  EXPECT_TRUE(e.ok);
  EXPECT_TRUE(e.all_finite());
  EXPECT_NEAR(e.residuals[0], std::sqrt(50.0) * (0.3 + 0.01 + 0.34), 1e-12);
  EXPECT_FALSE(f.at(2, {std::nan(""), 0.0, 0.0, 0.5}).ok);
  // A band of coincident knots.
  f.prepare(&map, std::vector<Knot>(5, Knot{1.0, 0.0, 0.0, 0.0}));
  EXPECT_TRUE(f.at(2, {1.0, 0.0, 0.0, 0.0}, true).all_finite());
}

// TEB's association rule written as the plain scan of every obstacle (the term searches buckets
// and stops early): forced within min_obstacle_dist * force_inclusion, else the nearest on each side
// within min_obstacle_dist * cutoff, nearest first, ties by obstacle index, at most `keep`.
std::vector<Point2D> associate_by_scan(std::span<const Point2D> points, const Knot& knot, double force, double cutoff,
                                       std::size_t keep) {
  struct Candidate {
    double distance;
    int point;
  };
  const auto nearer = [](const Candidate& a, const Candidate& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.point < b.point);
  };
  std::vector<Candidate> candidates;
  Candidate left{1e300, -1};
  Candidate right{1e300, -1};
  for (int j = 0; j < static_cast<int>(points.size()); ++j) {
    const double dx = points[static_cast<std::size_t>(j)].x - knot.x;
    const double dy = points[static_cast<std::size_t>(j)].y - knot.y;
    const double d = hanav::planar_norm(dx, dy) - kRadius;
    if (d < force) {
      candidates.push_back({d, j});
    } else if (d <= cutoff) {
      Candidate& side = std::cos(knot.theta) * dy - std::sin(knot.theta) * dx > 0.0 ? left : right;
      if (nearer({d, j}, side)) side = {d, j};
    }
  }
  if (left.point >= 0) candidates.push_back(left);
  if (right.point >= 0) candidates.push_back(right);
  std::sort(candidates.begin(), candidates.end(), nearer);
  std::vector<Point2D> out;
  for (std::size_t k = 0; k < std::min(keep, candidates.size()); ++k)
    out.push_back(points[static_cast<std::size_t>(candidates[k].point)]);
  return out;
}

TEST(ObstacleTerm, AssociationMatchesAScanOfEveryObstacle) {
  hanav::sdk::Random rng(31);
  int attached = 0;
  for (int trial = 0; trial < 24; ++trial) {
    hanav::Costmap map = empty_map();
    // Scattered cells and a wall, so that knots see many obstacles on both sides at once.
    for (int i = 0; i < 30 + 20 * (trial % 4); ++i) set_lethal(map, rng.uniform(-2.9, 2.9), rng.uniform(-2.9, 2.9));
    const double wall_y = rng.uniform(-2.0, 2.0);
    for (double x = -2.9; x < 2.9; x += 0.1) set_lethal(map, x, wall_y);
    const double force_factor = trial % 3 == 0 ? 0.0 : rng.uniform(0.5, 3.0);
    const double cutoff_factor = rng.uniform(1.0, 8.0);
    const int keep = trial % 2 == 0 ? 4 : 8;
    Fixture f({{"association_force_inclusion_factor", force_factor},
               {"association_cutoff_factor", cutoff_factor},
               {"max_obstacles_per_knot", keep},
               {"inflation_dist", keep == 8 ? 0.0 : 0.6}});
    std::vector<Knot> band;
    for (int i = 0; i < 12; ++i)
      band.push_back({rng.uniform(-2.5, 2.5), rng.uniform(-2.5, 2.5), rng.uniform(-3.2, 3.2), 0.3});
    f.prepare(&map, band);
    for (int i = 1; i + 1 < static_cast<int>(band.size()); ++i) {
      const std::vector<Point2D> expected =
          associate_by_scan(f.term.obstacle_points(), band[static_cast<std::size_t>(i)], 0.3 * force_factor,
                            0.3 * cutoff_factor, static_cast<std::size_t>(keep));
      const auto got = f.term.associated(i);
      ASSERT_EQ(got.size(), expected.size()) << "trial " << trial << " knot " << i;
      for (std::size_t k = 0; k < got.size(); ++k) {
        EXPECT_EQ(got[k].x, expected[k].x) << "trial " << trial << " knot " << i << " slot " << k;
        EXPECT_EQ(got[k].y, expected[k].y) << "trial " << trial << " knot " << i << " slot " << k;
      }
      attached += static_cast<int>(got.size());
    }
  }
  EXPECT_GT(attached, 300);  // the comparison saw plenty of associations
}

}  // namespace
