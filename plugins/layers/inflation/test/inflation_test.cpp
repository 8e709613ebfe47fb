// Unit tests of the `inflation` layer. Expected costs were computed independently (Python) from
// Nav2's computeCost: floor(252 * exp(-10 * (d - 0.2))) for 0.2 < d <= 0.55, 253 for d <= 0.2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "inflation_layer.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

using hanav::CellBounds;
using hanav::Costmap;
using hanav::GridGeometry;
using hanav::plugins::InflationLayer;
namespace cost = hanav::cost;

constexpr int kCentre = 20;  // the lethal cell of the 41 x 41 test grid

GridGeometry grid_geometry(unsigned size_x = 41, unsigned size_y = 41) {
  GridGeometry g;
  g.size_x = size_x;
  g.size_y = size_y;
  g.resolution = 0.05;
  g.origin_x = -1.0;
  g.origin_y = -1.0;
  return g;
}

// A configured layer with inflation_radius 0.55, cost_scaling_factor 10 and a 0.2 m robot.
struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {},
                   const GridGeometry& geometry = grid_geometry()) {
    host.robot_limits.footprint_radius = 0.2;
    const hanav::Status configured =
        layer.configure(hanav::testing::params_from_schema(InflationLayer::schema(), overrides), host);
    EXPECT_TRUE(configured) << configured.message();
    EXPECT_TRUE(layer.on_geometry(geometry));
    master.resize(geometry);
  }
  void inflate(const CellBounds& window) { layer.update_costs(hanav::LayerContext{}, master, window); }
  void inflate() { inflate(master.full_bounds()); }
  [[nodiscard]] int at_offset(int dx, int dy) const {
    return master.at(static_cast<unsigned>(kCentre + dx), static_cast<unsigned>(kCentre + dy));
  }

  hanav::testing::FakeHost host;
  InflationLayer layer;
  Costmap master;
};

TEST(InflationLayer, CostsAtKnownDistancesFromOneLethalCell) {
  Fixture f;
  f.master.set(kCentre, kCentre, cost::kLethal);
  f.inflate();
  EXPECT_EQ(f.at_offset(0, 0), 254);
  EXPECT_EQ(f.at_offset(5, 0), 152);    // 0.25 m
  EXPECT_EQ(f.at_offset(0, -5), 152);   // same distance, other direction
  EXPECT_EQ(f.at_offset(3, 4), 152);    // 0.25 m along a 3-4-5 diagonal
  EXPECT_EQ(f.at_offset(-6, 0), 92);    // 0.30 m
  EXPECT_EQ(f.at_offset(3, 3), 223);    // 0.212 m, just outside the inscribed radius
  EXPECT_EQ(f.at_offset(7, 7), 13);     // 0.495 m
  EXPECT_EQ(f.at_offset(0, 10), 12);    // 0.50 m
  EXPECT_EQ(f.at_offset(11, 0), 7);     // 0.55 m = inflation_radius: still inflated
}

TEST(InflationLayer, InscribedBandIs253) {
  Fixture f;
  f.master.set(kCentre, kCentre, cost::kLethal);
  f.inflate();
  for (int dy = -4; dy <= 4; ++dy) {
    for (int dx = -4; dx <= 4; ++dx) {
      if (dx == 0 && dy == 0) continue;
      const double d = 0.05 * std::hypot(dx, dy);
      if (d <= 0.2 + 1e-9) {
        EXPECT_EQ(f.at_offset(dx, dy), 253) << dx << ", " << dy;
      } else {
        EXPECT_LT(f.at_offset(dx, dy), 253) << dx << ", " << dy;
      }
    }
  }
  EXPECT_EQ(f.at_offset(4, 0), 253);  // exactly 0.2 m
  EXPECT_EQ(f.at_offset(2, 3), 253);  // 0.180 m
}

TEST(InflationLayer, NothingBeyondTheInflationRadius) {
  Fixture f;
  f.master.set(kCentre, kCentre, cost::kLethal);
  f.inflate();
  EXPECT_EQ(f.at_offset(12, 0), 0);  // 0.60 m
  EXPECT_EQ(f.at_offset(8, 8), 0);   // 0.566 m
  EXPECT_EQ(f.at_offset(-20, 20), 0);
  int inflated = 0;
  for (unsigned y = 0; y < f.master.size_y(); ++y)
    for (unsigned x = 0; x < f.master.size_x(); ++x) {
      const int dx = static_cast<int>(x) - kCentre;
      const int dy = static_cast<int>(y) - kCentre;
      if (0.05 * std::hypot(dx, dy) > 0.55 + 1e-9) {
        EXPECT_EQ(f.master.at(x, y), 0) << dx << ", " << dy;
      } else {
        ++inflated;
      }
    }
  EXPECT_GT(inflated, 300);  // the disc of radius 11 cells holds 377 cells
}

TEST(InflationLayer, NeverLowersACost) {
  Fixture f;
  f.master.set(kCentre, kCentre, cost::kLethal);
  f.master.set(kCentre + 10, kCentre, 200);  // would get 12
  f.master.set(kCentre + 5, kCentre, 100);   // gets 152, higher
  f.master.set(kCentre - 15, kCentre, 42);   // out of reach: untouched
  f.inflate();
  EXPECT_EQ(f.at_offset(10, 0), 200);
  EXPECT_EQ(f.at_offset(5, 0), 152);
  EXPECT_EQ(f.at_offset(-15, 0), 42);
}

TEST(InflationLayer, NearestLethalCellWins) {
  Fixture f;
  f.master.set(kCentre, kCentre, cost::kLethal);
  f.master.set(kCentre + 10, kCentre, cost::kLethal);
  f.inflate();
  EXPECT_EQ(f.at_offset(5, 0), 152);  // 0.25 m from both
  EXPECT_EQ(f.at_offset(7, 0), 253);  // 0.15 m from the second
  EXPECT_EQ(f.at_offset(3, 0), 253);
}

TEST(InflationLayer, WritesOnlyInsideTheWindowButSeesObstaclesOutsideIt) {
  Fixture f;
  f.master.set(kCentre, kCentre, cost::kLethal);
  // The window starts 3 cells right of the obstacle: the obstacle itself is outside.
  const CellBounds window{kCentre + 3, kCentre - 2, kCentre + 8, kCentre + 3};
  f.inflate(window);
  for (unsigned y = 0; y < f.master.size_y(); ++y)
    for (unsigned x = 0; x < f.master.size_x(); ++x) {
      const int ix = static_cast<int>(x);
      const int iy = static_cast<int>(y);
      const bool inside = ix >= window.min_x && ix < window.max_x && iy >= window.min_y && iy < window.max_y;
      if (!inside && !(ix == kCentre && iy == kCentre)) {
        EXPECT_EQ(f.master.at(x, y), 0) << ix << ", " << iy;
      }
    }
  EXPECT_EQ(f.at_offset(3, 0), 253);
  EXPECT_EQ(f.at_offset(5, 0), 152);
  EXPECT_EQ(f.at_offset(6, 0), 92);
  EXPECT_EQ(f.at_offset(3, 4), 0);  // row kCentre + 4 is outside the window
}

TEST(InflationLayer, UnknownCellsFollowNav2) {
  Fixture f;
  f.master.fill(cost::kUnknown);
  f.master.set(kCentre, kCentre, cost::kLethal);
  f.inflate();
  EXPECT_EQ(f.at_offset(2, 0), 253);             // inscribed overwrites unknown
  EXPECT_EQ(f.at_offset(5, 0), cost::kUnknown);  // 152 does not
  EXPECT_EQ(f.at_offset(12, 0), cost::kUnknown);

  Fixture g({{"inflate_unknown", true}});
  g.master.fill(cost::kUnknown);
  g.master.set(kCentre, kCentre, cost::kLethal);
  g.inflate();
  EXPECT_EQ(g.at_offset(2, 0), 253);
  EXPECT_EQ(g.at_offset(5, 0), 152);
  EXPECT_EQ(g.at_offset(12, 0), cost::kUnknown);  // nothing to write beyond the radius
}

TEST(InflationLayer, InscribedRadiusParameterOverridesTheFootprint) {
  Fixture f({{"inscribed_radius", 0.1}});
  EXPECT_DOUBLE_EQ(f.layer.inscribed_radius(), 0.1);
  f.master.set(kCentre, kCentre, cost::kLethal);
  f.inflate();
  EXPECT_EQ(f.at_offset(2, 0), 253);  // 0.10 m
  EXPECT_EQ(f.at_offset(3, 0), 152);  // 0.15 m: floor(252 exp(-10 (0.15 - 0.1))); 253 with the 0.2 m robot
  Fixture g;
  EXPECT_DOUBLE_EQ(g.layer.inscribed_radius(), 0.2);  // from host.robot().footprint_radius
}

TEST(InflationLayer, WarnsWhenInflationRadiusIsSmallerThanTheRobot) {
  Fixture f({{"inflation_radius", 0.1}});
  EXPECT_TRUE(f.host.logged(hanav::LogLevel::kWarn, "smaller than the inscribed radius"));
  Fixture g;
  EXPECT_FALSE(g.host.logged(hanav::LogLevel::kWarn, "smaller than the inscribed radius"));
}

TEST(InflationLayer, BoundsGrowByTheInflationRadius) {
  Fixture f;
  hanav::WorldBounds bounds;
  f.layer.update_bounds(hanav::LayerContext{}, bounds);
  EXPECT_TRUE(bounds.empty());  // nothing asked, nothing to redraw
  bounds.include(1.0, 2.0);
  bounds.include(3.0, 2.5);
  f.layer.update_bounds(hanav::LayerContext{}, bounds);
  EXPECT_DOUBLE_EQ(bounds.min_x, 0.45);
  EXPECT_DOUBLE_EQ(bounds.min_y, 1.45);
  EXPECT_DOUBLE_EQ(bounds.max_x, 3.55);
  EXPECT_DOUBLE_EQ(bounds.max_y, 3.05);
}

TEST(InflationLayer, MatchesBruteForceNearestObstacleOnARandomMap) {
  const GridGeometry geometry = grid_geometry(60, 45);
  Fixture f({}, geometry);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, 99);
  for (unsigned y = 0; y < geometry.size_y; ++y)
    for (unsigned x = 0; x < geometry.size_x; ++x) {
      const int p = pick(rng);
      f.master.set(x, y, p < 8 ? cost::kLethal : (p < 12 ? std::uint8_t{30} : cost::kFree));
    }
  // A solid block, so interior (non-boundary) lethal cells are present.
  for (unsigned y = 10; y < 20; ++y)
    for (unsigned x = 30; x < 42; ++x) f.master.set(x, y, cost::kLethal);
  const Costmap before = f.master;
  f.inflate();
  for (unsigned y = 0; y < geometry.size_y; ++y)
    for (unsigned x = 0; x < geometry.size_x; ++x) {
      double nearest = std::numeric_limits<double>::infinity();
      for (unsigned oy = 0; oy < geometry.size_y; ++oy)
        for (unsigned ox = 0; ox < geometry.size_x; ++ox)
          if (before.at(ox, oy) == cost::kLethal)
            nearest = std::min(nearest, 0.05 * std::hypot(double(ox) - double(x), double(oy) - double(y)));
      const int expected = std::max<int>(before.at(x, y), f.layer.cost_at_distance(nearest));
      ASSERT_EQ(f.master.at(x, y), expected) << "cell (" << x << ", " << y << ")";
    }
}

TEST(InflationLayer, OnGeometryBeforeConfigureFails) {
  InflationLayer layer;
  EXPECT_EQ(layer.on_geometry(grid_geometry()).code(), hanav::StatusCode::kFailedPrecondition);
}

}  // namespace
