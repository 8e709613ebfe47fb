// Unit tests of the `astar` global planner.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "astar_planner.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

using hanav::Costmap;
using hanav::GridGeometry;
using hanav::Path;
using hanav::PlanStatistics;
using hanav::Pose2D;
using hanav::Status;
using hanav::StatusCode;
using hanav::plugins::AStarPlanner;
namespace cost = hanav::cost;

constexpr double kRes = 0.1;

Costmap grid(unsigned size_x, unsigned size_y, std::uint8_t fill = cost::kFree) {
  GridGeometry g;
  g.size_x = size_x;
  g.size_y = size_y;
  g.resolution = kRes;
  g.origin_x = -1.0;
  g.origin_y = 2.0;
  return Costmap(g, fill);
}

Pose2D centre(const Costmap& map, int mx, int my, double theta = 0.0) {
  const hanav::Point2D p = map.map_to_world(mx, my);
  return {p.x, p.y, theta};
}

struct Planner {
  explicit Planner(std::initializer_list<hanav::testing::ParamOverride> overrides = {}) {
    const Status s = planner.configure(hanav::testing::params_from_schema(AStarPlanner::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
  }
  Status plan(const Costmap& map, const Pose2D& start, const Pose2D& goal) {
    return planner.plan(map, start, goal, path, &stats);
  }
  hanav::testing::FakeHost host;
  AStarPlanner planner;
  Path path;
  PlanStatistics stats;
};

// The cell of a path pose.
std::pair<int, int> cell_of(const Costmap& map, const Pose2D& p) {
  int mx = -1;
  int my = -1;
  EXPECT_TRUE(map.world_to_map(p.x, p.y, mx, my));
  return {mx, my};
}

bool passes_through(const Costmap& map, const Path& path, int mx, int my) {
  for (const Pose2D& p : path)
    if (cell_of(map, p) == std::make_pair(mx, my)) return true;
  return false;
}

// Every step moves to one of the 8 neighbouring cells.
void expect_connected(const Costmap& map, const Path& path) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const auto [ax, ay] = cell_of(map, path[i]);
    const auto [bx, by] = cell_of(map, path[i + 1]);
    EXPECT_LE(std::abs(ax - bx), 1) << "step " << i;
    EXPECT_LE(std::abs(ay - by), 1) << "step " << i;
  }
}

TEST(AStarPlanner, FreeGridPathHasOctileLength) {
  const Costmap map = grid(30, 20);
  Planner p;
  const Pose2D start = centre(map, 2, 3, 0.7);
  const Pose2D goal = centre(map, 25, 15, -1.2);
  ASSERT_TRUE(p.plan(map, start, goal));
  // dx = 23, dy = 12: 12 diagonal and 11 straight steps.
  const double octile = (12 * std::numbers::sqrt2 + 11) * kRes;
  EXPECT_NEAR(p.stats.length_m, octile, 1e-9);
  EXPECT_NEAR(p.stats.cost, octile, 1e-9);  // free cells: cost = length
  EXPECT_EQ(p.path.size(), 24u);            // 23 steps
  EXPECT_GT(p.stats.expanded_cells, 0);
  expect_connected(map, p.path);
}

// On free cells every cell of the band of equal-cost paths has the same f, so only the tie rule
// keeps A* narrow: with exact (fixed-point) costs and ties to the cell nearest the straight line
// it walks along that line to the goal. Float costs broke those ties by rounding noise and
// expanded the whole band: 11 900 cells for a 300-cell path in a crowd of 200 humans (issue #12).
TEST(AStarPlanner, EqualCostPathsDoNotWidenTheSearch) {
  const Costmap map = grid(400, 300);
  Planner p;
  for (const auto& [gx, gy] : {std::pair{390, 290}, std::pair{390, 150}, std::pair{250, 290}, std::pair{390, 10}}) {
    ASSERT_TRUE(p.plan(map, centre(map, 5, 10), centre(map, gx, gy)));
    const long path_cells = static_cast<long>(p.path.size());
    EXPECT_LE(p.stats.expanded_cells, 2 * path_cells) << "goal (" << gx << ", " << gy << "), path of " << path_cells;
    const int dx = std::abs(gx - 5);
    const int dy = std::abs(gy - 10);
    EXPECT_NEAR(p.stats.cost, (std::min(dx, dy) * std::numbers::sqrt2 + std::abs(dx - dy)) * kRes, 1e-3 * kRes);
    // Of the equal-cost paths, the one along the straight line: no cell a cell or more off it.
    for (const Pose2D& pose : p.path) {
      const auto [mx, my] = cell_of(map, pose);
      const double off = std::abs(static_cast<double>(mx - 5) * dy - static_cast<double>(my - 10) * (gx - 5)) /
                         std::hypot(gx - 5, gy - 10);
      EXPECT_LT(off, 1.0) << "cell (" << mx << ", " << my << ") on the way to (" << gx << ", " << gy << ")";
    }
  }
}

TEST(AStarPlanner, EndsAreExactAndHeadingsFollowThePath) {
  const Costmap map = grid(30, 20);
  Planner p;
  const Pose2D start{0.03, 2.57, 0.4};  // not at a cell centre
  const Pose2D goal{1.41, 3.12, 2.5};
  ASSERT_TRUE(p.plan(map, start, goal));
  ASSERT_GE(p.path.size(), 3u);
  EXPECT_EQ(p.path.front().x, start.x);
  EXPECT_EQ(p.path.front().y, start.y);
  EXPECT_EQ(p.path.front().theta, start.theta);
  EXPECT_EQ(p.path.back().x, goal.x);
  EXPECT_EQ(p.path.back().y, goal.y);
  EXPECT_EQ(p.path.back().theta, goal.theta);
  for (std::size_t i = 1; i + 1 < p.path.size(); ++i) {
    const Pose2D& a = p.path[i];
    const Pose2D& b = p.path[i + 1];
    EXPECT_DOUBLE_EQ(a.theta, std::atan2(b.y - a.y, b.x - a.x)) << "pose " << i;
    // Intermediate poses sit at cell centres.
    const auto [mx, my] = cell_of(map, a);
    EXPECT_NEAR(a.x, map.map_to_world(mx, my).x, 1e-12);
    EXPECT_NEAR(a.y, map.map_to_world(mx, my).y, 1e-12);
  }
}

TEST(AStarPlanner, StartAndGoalInOneCell) {
  const Costmap map = grid(5, 5);
  Planner p;
  const Pose2D start{-0.77, 2.22, 0.1};
  const Pose2D goal{-0.72, 2.27, 1.0};
  ASSERT_TRUE(p.plan(map, start, goal));
  ASSERT_EQ(p.path.size(), 2u);
  EXPECT_EQ(p.path[0].theta, 0.1);
  EXPECT_EQ(p.path[1].theta, 1.0);
  EXPECT_NEAR(p.stats.length_m, std::hypot(0.05, 0.05), 1e-12);
}

Costmap wall_map(bool with_gap) {
  Costmap map = grid(30, 20);
  for (unsigned y = 0; y < 20; ++y)
    if (!with_gap || y != 4) map.set(15, y, cost::kLethal);
  return map;
}

TEST(AStarPlanner, GoesThroughTheGapInAWall) {
  const Costmap map = wall_map(true);
  Planner p;
  ASSERT_TRUE(p.plan(map, centre(map, 3, 15), centre(map, 27, 15)));
  EXPECT_TRUE(passes_through(map, p.path, 15, 4));
  for (const Pose2D& pose : p.path) EXPECT_NE(map.cost_at(pose.x, pose.y), cost::kLethal);
  expect_connected(map, p.path);
}

TEST(AStarPlanner, NoPathThroughAClosedWall) {
  const Costmap map = wall_map(false);
  Planner p;
  const Status s = p.plan(map, centre(map, 3, 15), centre(map, 27, 15));
  EXPECT_EQ(s.code(), StatusCode::kNoSolution);
  EXPECT_EQ(s.message(), "no path from start to goal");
  EXPECT_TRUE(p.path.empty());
  EXPECT_GT(p.stats.expanded_cells, 0);
}

TEST(AStarPlanner, AvoidsExpensiveCellsWhenADetourIsCheaper) {
  Costmap map = grid(30, 21);
  for (unsigned y = 5; y <= 15; ++y)
    for (unsigned x = 10; x < 20; ++x) map.set(x, y, 200);
  const Pose2D start = centre(map, 2, 10);
  const Pose2D goal = centre(map, 27, 10);

  Planner aware;
  ASSERT_TRUE(aware.plan(map, start, goal));
  for (const Pose2D& pose : aware.path) EXPECT_NE(map.cost_at(pose.x, pose.y), 200);
  EXPECT_GT(aware.stats.length_m, 25 * kRes + 1e-9);  // the detour is longer than straight

  Planner blind({{"cost_factor", 0.0}});  // cost-blind: the straight line through the block
  ASSERT_TRUE(blind.plan(map, start, goal));
  EXPECT_NEAR(blind.stats.length_m, 25 * kRes, 1e-9);
  EXPECT_TRUE(passes_through(map, blind.path, 15, 10));
  // Straight through would cost 15 free steps plus 10 steps into cells of cost 200.
  EXPECT_LT(aware.stats.cost, (15 + 10 * (1.0 + 3.0 * 200 / 252.0)) * kRes);
}

TEST(AStarPlanner, StartOrGoalOutsideTheMapIsInvalidArgument) {
  const Costmap map = grid(10, 10);
  Planner p;
  Status s = p.plan(map, Pose2D{-1.5, 2.5, 0.0}, centre(map, 5, 5));
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message().rfind("start (-1.500, 2.500) is outside the map", 0), 0u) << s.message();
  s = p.plan(map, centre(map, 5, 5), Pose2D{0.5, 3.2, 0.0});
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message().rfind("goal (0.500, 3.200) is outside the map", 0), 0u) << s.message();
}

TEST(AStarPlanner, StartOrGoalInAnObstacleSaysWhich) {
  Costmap map = grid(10, 10);
  map.set(1, 1, cost::kLethal);
  map.set(8, 8, cost::kInscribed);
  Planner p;
  Status s = p.plan(map, centre(map, 1, 1), centre(map, 5, 5));
  EXPECT_EQ(s.code(), StatusCode::kNoSolution);
  EXPECT_NE(s.message().find("start"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("obstacle (cell cost 254)"), std::string::npos) << s.message();
  s = p.plan(map, centre(map, 5, 5), centre(map, 8, 8));
  EXPECT_EQ(s.code(), StatusCode::kNoSolution);
  EXPECT_EQ(s.message().rfind("goal", 0), 0u) << s.message();
  EXPECT_NE(s.message().find("(cell cost 253)"), std::string::npos) << s.message();
}

TEST(AStarPlanner, LethalCostDecidesWhatIsAnObstacle) {
  Costmap map = grid(30, 20);
  for (unsigned y = 0; y < 20; ++y) map.set(15, y, cost::kInscribed);
  Planner strict;
  EXPECT_EQ(strict.plan(map, centre(map, 3, 10), centre(map, 27, 10)).code(), StatusCode::kNoSolution);
  Planner lenient({{"lethal_cost", 254}});
  ASSERT_TRUE(lenient.plan(map, centre(map, 3, 10), centre(map, 27, 10)));
  EXPECT_TRUE(passes_through(map, lenient.path, 15, 10));
}

TEST(AStarPlanner, UnknownCellsOnlyWithAllowUnknown) {
  Costmap map = grid(30, 20);
  for (unsigned y = 0; y < 20; ++y) map.set(15, y, cost::kUnknown);
  Planner closed;
  EXPECT_EQ(closed.plan(map, centre(map, 3, 10), centre(map, 27, 10)).code(), StatusCode::kNoSolution);
  Planner open({{"allow_unknown", true}});
  ASSERT_TRUE(open.plan(map, centre(map, 3, 10), centre(map, 27, 10)));
  // 24 straight steps; the one into the unknown cell is costed like 252: 1 + 3 * 252 / 252 = 4.
  EXPECT_NEAR(open.stats.cost, (23 + 4) * kRes, 1e-9);
}

TEST(AStarPlanner, NoDiagonalSqueezeBetweenTwoBlockedCorners) {
  Costmap map = grid(2, 2);
  map.set(1, 0, cost::kLethal);
  map.set(0, 1, cost::kLethal);
  Planner p;
  EXPECT_EQ(p.plan(map, centre(map, 0, 0), centre(map, 1, 1)).code(), StatusCode::kNoSolution);
  map.set(0, 1, cost::kFree);  // one blocked corner: the diagonal touches it only at a point
  ASSERT_TRUE(p.plan(map, centre(map, 0, 0), centre(map, 1, 1)));
  EXPECT_EQ(p.path.size(), 2u);
  EXPECT_NEAR(p.stats.length_m, std::numbers::sqrt2 * kRes, 1e-12);
}

TEST(AStarPlanner, DeterministicAcrossCallsAndBufferReuse) {
  Costmap map = wall_map(true);
  for (unsigned y = 8; y < 12; ++y)
    for (unsigned x = 5; x < 25; ++x) map.set(x, y, 120);
  const Pose2D start = centre(map, 1, 1);
  const Pose2D goal = centre(map, 28, 18, 0.3);
  Planner p;
  ASSERT_TRUE(p.plan(map, start, goal));
  const Path first = p.path;
  const PlanStatistics first_stats = p.stats;

  ASSERT_TRUE(p.plan(grid(50, 60), Pose2D{0.0, 3.0, 0.0}, Pose2D{2.0, 6.0, 0.0}));  // another, larger map
  ASSERT_TRUE(p.plan(map, start, goal));
  ASSERT_EQ(p.path.size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(p.path[i].x, first[i].x);
    EXPECT_EQ(p.path[i].y, first[i].y);
    EXPECT_EQ(p.path[i].theta, first[i].theta);
  }
  EXPECT_EQ(p.stats.cost, first_stats.cost);
  EXPECT_EQ(p.stats.expanded_cells, first_stats.expanded_cells);

  Planner fresh;  // a second instance finds the same path
  ASSERT_TRUE(fresh.plan(map, start, goal));
  ASSERT_EQ(fresh.path.size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(fresh.path[i].x, first[i].x);
}

TEST(AStarPlanner, PlanBeforeConfigureFails) {
  AStarPlanner planner;
  Path path;
  const Costmap map = grid(3, 3);
  EXPECT_EQ(planner.plan(map, centre(map, 0, 0), centre(map, 2, 2), path, nullptr).code(),
            StatusCode::kFailedPrecondition);
}

}  // namespace
