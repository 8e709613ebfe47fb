// Unit tests of PointBuckets (terms/common/point_buckets.hpp): against a scan of every point, at
// seeded random point sets and queries, both visits find every point within the radius; the buckets
// come nearest first with gaps that bound their points' distances from below; bad input (no points,
// a NaN point, a NaN or far-away query) visits nothing and does not crash.
#include "terms/common/point_buckets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "hanav/sdk/random.hpp"

namespace {

using hanav::Point2D;
using hanav::plugins::terms::PointBuckets;

std::vector<Point2D> random_points(hanav::sdk::Random& rng, int count, double extent) {
  std::vector<Point2D> points;
  for (int i = 0; i < count; ++i) points.push_back({rng.uniform(-extent, extent), rng.uniform(-extent, extent)});
  return points;
}

std::set<int> within(const std::vector<Point2D>& points, double x, double y, double radius) {
  std::set<int> out;
  for (int j = 0; j < static_cast<int>(points.size()); ++j)
    if (std::hypot(points[static_cast<std::size_t>(j)].x - x, points[static_cast<std::size_t>(j)].y - y) <= radius)
      out.insert(j);
  return out;
}

TEST(PointBuckets, VisitsEveryPointWithinTheRadiusOnce) {
  hanav::sdk::Random rng(17);
  for (int trial = 0; trial < 40; ++trial) {
    const double extent = rng.uniform(0.5, 20.0);
    const double radius = rng.uniform(0.05, 3.0);
    const std::vector<Point2D> points = random_points(rng, 1 + trial * 25, extent);
    PointBuckets buckets;
    buckets.build(points, radius);
    for (int q = 0; q < 30; ++q) {
      const double x = rng.uniform(-extent - 1.0, extent + 1.0);
      const double y = rng.uniform(-extent - 1.0, extent + 1.0);
      std::vector<int> visited;
      buckets.for_each_near(x, y, [&](int j) { visited.push_back(j); });
      std::vector<int> sorted = visited;
      std::sort(sorted.begin(), sorted.end());
      EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "a point visited twice";
      for (const int j : within(points, x, y, radius))
        EXPECT_TRUE(std::binary_search(sorted.begin(), sorted.end(), j)) << "trial " << trial << " missed point " << j;
    }
  }
}

TEST(PointBuckets, NearestFirstGapsBoundTheDistancesAndDoNotDecrease) {
  hanav::sdk::Random rng(23);
  for (int trial = 0; trial < 20; ++trial) {
    // Dense enough that every bucket around the query holds points.
    const double radius = rng.uniform(0.2, 2.0);
    const std::vector<Point2D> points = random_points(rng, 3000, 3.0);
    PointBuckets buckets;
    buckets.build(points, radius);
    const double x = rng.uniform(-3.0, 3.0);
    const double y = rng.uniform(-3.0, 3.0);
    std::set<int> seen;
    double last_gap = 0.0;
    buckets.for_each_bucket_nearest_first(x, y, [&](double gap, std::span<const int> indices) {
      EXPECT_GE(gap, last_gap);
      last_gap = gap;
      for (const int j : indices) {
        const Point2D& p = points[static_cast<std::size_t>(j)];
        EXPECT_LE(gap, std::hypot(p.x - x, p.y - y) + 1e-12) << "the gap is not a lower bound";
        EXPECT_TRUE(seen.insert(j).second) << "a point in two buckets";
      }
      return true;
    });
    for (const int j : within(points, x, y, radius)) EXPECT_TRUE(seen.count(j)) << "missed point " << j;
  }
}

TEST(PointBuckets, StoppingEndsTheVisit) {
  const std::vector<Point2D> points = {{0, 0}, {0.9, 0}, {1.8, 0}};
  PointBuckets buckets;
  buckets.build(points, 2.0);
  int calls = 0;
  buckets.for_each_bucket_nearest_first(0.0, 0.0, [&](double, std::span<const int>) {
    ++calls;
    return false;
  });
  EXPECT_EQ(calls, 1);
}

TEST(PointBuckets, BadInputVisitsNothing) {
  PointBuckets buckets;
  int visits = 0;
  const auto count = [&](int) { ++visits; };
  buckets.for_each_near(0.0, 0.0, count);  // never built
  buckets.build({}, 1.0);
  buckets.for_each_near(0.0, 0.0, count);
  const std::vector<Point2D> with_nan = {{0, 0}, {std::nan(""), 1.0}};
  buckets.build(with_nan, 1.0);
  buckets.for_each_near(0.0, 0.0, count);
  EXPECT_EQ(visits, 0);

  const std::vector<Point2D> points = {{0, 0}, {1, 1}};
  buckets.build(points, 1.0);
  buckets.for_each_near(std::nan(""), 0.0, count);
  buckets.for_each_near(1e300, -1e300, count);  // far outside: no overflow, nothing near
  EXPECT_EQ(visits, 0);
  buckets.for_each_near(0.1, 0.1, count);
  EXPECT_EQ(visits, 2);
}

TEST(PointBuckets, FarFlungPointsKeepTheGridBounded) {
  // Two clusters 1e6 m apart with a small radius: the bucket count per axis is capped, buckets grow.
  std::vector<Point2D> points = {{0, 0}, {0.1, 0}, {1e6, 1e6}, {1e6 + 0.1, 1e6}};
  PointBuckets buckets;
  buckets.build(points, 0.5);
  std::set<int> visited;
  buckets.for_each_near(0.05, 0.0, [&](int j) { visited.insert(j); });
  EXPECT_TRUE(visited.count(0) && visited.count(1));
  EXPECT_FALSE(visited.count(2) || visited.count(3));
}

}  // namespace
