// Unit tests of the `human_safety` layer. Expected costs are mission_spec.md §5's table (radius 1.5,
// var = radius): trunc(150 · {1, 0.920, 0.716, 0.475}) at d = {0, 0.5, 1.0, 1.25} m.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "human_safety_layer.hpp"
#include "layers/human_common/test/human_layer_fixture.hpp"

namespace {

using hanav::CellBounds;
using hanav::HumanState;
using hanav::plugins::HumanSafetyLayer;
using hanav::testing::kNaN;
using hanav::testing::make_human;
using Fixture = hanav::testing::HumanLayerFixture<HumanSafetyLayer>;
namespace cost = hanav::cost;

double cell_distance(int dx, int dy) { return 0.05 * std::hypot(dx, dy); }

TEST(HumanSafetyLayer, CostsMatchTheTable) {
  Fixture f;
  f.world.humans = {make_human(1, 0.0, 0.0)};
  f.draw();
  EXPECT_NEAR(f.at(0, 0), 150, 1);
  EXPECT_NEAR(f.at(10, 0), 138, 1);   // 0.5 m
  EXPECT_NEAR(f.at(0, -20), 107, 1);  // 1.0 m
  EXPECT_NEAR(f.at(12, 16), 107, 1);  // 1.0 m on a 3-4-5 diagonal
  EXPECT_NEAR(f.at(-25, 0), 71, 1);   // 1.25 m
  EXPECT_NEAR(f.at(15, 20), 71, 1);   // 1.25 m
}

TEST(HumanSafetyLayer, CutOffNear1254MillimetresNotAtTheRadius) {
  Fixture f;
  f.world.humans = {make_human(1, 0.0, 0.0)};
  f.draw();
  int drawn = 0;
  for (int dy = -50; dy <= 50; ++dy) {
    for (int dx = -50; dx <= 50; ++dx) {
      const double d = cell_distance(dx, dy);
      if (d > 1.26) {
        EXPECT_EQ(f.at(dx, dy), 0) << dx << ", " << dy;
      } else if (d <= 1.25 + 1e-9) {
        EXPECT_GT(f.at(dx, dy), 0) << dx << ", " << dy;
        ++drawn;
      }
    }
  }
  EXPECT_EQ(f.at(26, 0), 0);  // 1.30 m < radius 1.5, but beyond the cut-off
  EXPECT_EQ(f.at(30, 0), 0);  // 1.50 m = radius
  EXPECT_GT(drawn, 1900);     // about π · 25² = 1963 cells
}

TEST(HumanSafetyLayer, VarianceRadiusSquaredOption) {
  Fixture f({{"variance_is_radius", false}});
  f.world.humans = {make_human(1, 0.0, 0.0)};
  f.draw();
  EXPECT_EQ(f.at(10, 0), 141);  // 150 · exp(−0.25 / 4.5)
  EXPECT_EQ(f.at(23, 0), 97);   // 1.15 m: 150 / 1.15 · exp(−1.3225 / 4.5)
  EXPECT_EQ(f.at(25, 0), 0);    // 1.25 m: beyond the cut-off (≈ 1.2 m for var = 2.25)
}

TEST(HumanSafetyLayer, KeepsTheMaximumAndNeverWritesUnknownCells) {
  Fixture f;
  f.set(10, 0, 200);           // would get 138
  f.set(-10, 0, 50);           // gets 138
  f.set(0, 0, cost::kLethal);  // stays lethal
  f.set(0, 20, cost::kUnknown);
  f.set(5, 5, cost::kUnknown);
  f.world.humans = {make_human(1, 0.0, 0.0)};
  f.draw();
  EXPECT_EQ(f.at(10, 0), 200);
  EXPECT_NEAR(f.at(-10, 0), 138, 1);
  EXPECT_EQ(f.at(0, 0), cost::kLethal);
  EXPECT_EQ(f.at(0, 20), cost::kUnknown);
  EXPECT_EQ(f.at(5, 5), cost::kUnknown);
  int unknown = 0;
  for (const std::uint8_t c : f.master.cells()) unknown += c == cost::kUnknown ? 1 : 0;
  EXPECT_EQ(unknown, 2);  // never written by the layer
}

TEST(HumanSafetyLayer, AmplitudeIsClampedToLethal) {
  Fixture f({{"amplitude", 254.0}});
  f.world.humans = {make_human(1, 0.0, 0.0)};
  f.draw();
  EXPECT_EQ(f.at(0, 0), 254);
  EXPECT_EQ(f.at(10, 0), 233);  // trunc(233.69)
}

TEST(HumanSafetyLayer, OnlyStaticStillHumansWhenSomeHumanIsAssessed) {
  Fixture f({}, 201, 101);  // humans at x = −3.5, −1.5, 1.5, 3.5 m
  f.world.humans = {
      make_human(1, -3.5, 0.0, 0.0, HumanState::kStatic), make_human(2, -1.5, 0.0, 0.0, HumanState::kMoving),
      make_human(3, 1.5, 0.0, 0.0, HumanState::kUnknown), make_human(4, 3.5, 0.0, 0.0, HumanState::kStopped)};
  f.draw();
  EXPECT_EQ(f.at(-70, 0), 150);
  EXPECT_EQ(f.at(-30, 0), 0);
  EXPECT_EQ(f.at(30, 0), 0);
  EXPECT_EQ(f.at(70, 0), 0);
}

TEST(HumanSafetyLayer, EveryHumanWhenNoneIsAssessed) {
  Fixture f({}, 201, 101);
  f.world.humans = {make_human(1, -3.5, 0.0), make_human(2, 0.0, 0.0, 0.0, HumanState::kUnknown, {1.0, 0.0, 0.0}),
                    make_human(3, 3.5, 0.0)};
  f.draw();
  EXPECT_EQ(f.at(-70, 0), 150);
  EXPECT_EQ(f.at(0, 0), 150);  // CoHAN's reset draws every human, moving or not
  EXPECT_EQ(f.at(70, 0), 150);

  Fixture off({{"draw_unassessed", false}}, 201, 101);
  off.world.humans = f.world.humans;
  off.draw();
  EXPECT_EQ(off.written_cells(), 0);
}

TEST(HumanSafetyLayer, TheStaticMarkDecidesByDefault) {
  Fixture f({}, 201, 101);
  f.world.humans = {make_human(1, -3.5, 0.0, 0.0, HumanState::kStatic, {0.04, 0.03, 0.0}),  // tracker noise
                    make_human(2, 0.0, 0.0, 0.0, HumanState::kMoving, {0.0, 0.0, 0.0})};
  f.draw();
  EXPECT_EQ(f.at(-70, 0), 150) << "marked static: drawn, whatever the noisy twist";
  EXPECT_EQ(f.at(0, 0), 0) << "not marked static: the planner's";
}

TEST(HumanSafetyLayer, WithCheckTwistAStaticStateWithTwistIsNotDrawn) {
  Fixture f({{"check_twist", true}}, 201, 101);
  f.world.humans = {make_human(1, -3.5, 0.0, 0.0, HumanState::kStatic, {0.01, 0.0, 0.0}),
                    make_human(2, 0.0, 0.0, 0.0, HumanState::kStatic, {0.0, 0.0, -0.001}),
                    make_human(3, 3.5, 0.0, 0.0, HumanState::kStatic, {2e-5, -2e-5, 5e-5})};
  f.draw();
  EXPECT_EQ(f.at(-70, 0), 0);
  EXPECT_EQ(f.at(0, 0), 0);
  EXPECT_EQ(f.at(70, 0), 150);  // |vx| + |vy| + |ω| = 9e-5 < 1e-4

  Fixture noisy({{"check_twist", true}, {"still_twist", 0.05}}, 201, 101);
  noisy.world.humans = f.world.humans;
  noisy.draw();
  EXPECT_EQ(noisy.at(-70, 0), 150);
  EXPECT_EQ(noisy.at(0, 0), 150);
}

TEST(HumanSafetyLayer, BoundsCoverThisAndLastCyclesSquares) {
  Fixture f;
  hanav::WorldBounds b = f.bounds();  // no humans
  EXPECT_TRUE(b.empty());

  f.world.humans = {make_human(1, 0.0, 0.0, 0.0, HumanState::kStatic)};
  b = f.bounds();
  EXPECT_LE(b.min_x, -1.5);
  EXPECT_LE(b.min_y, -1.5);
  EXPECT_GE(b.max_x, 1.5);
  EXPECT_GE(b.max_y, 1.5);

  f.world.humans = {make_human(1, 0.5, 0.25, 0.0, HumanState::kStatic)};
  b = f.bounds();
  EXPECT_LE(b.min_x, -1.5);  // last cycle's square
  EXPECT_LE(b.min_y, -1.5);
  EXPECT_GE(b.max_x, 2.0);  // this cycle's square
  EXPECT_GE(b.max_y, 1.75);

  f.world.humans[0].state = HumanState::kMoving;  // no longer drawn: its old area is redrawn once
  b = f.bounds();
  EXPECT_LE(b.min_x, -1.0);
  EXPECT_GE(b.max_x, 2.0);
  EXPECT_TRUE(f.bounds().empty());
}

TEST(HumanSafetyLayer, HostCyclesClearTheOldAreaOfAHumanWhoMoved) {
  Fixture f;
  f.world.humans = {make_human(1, -1.0, 0.0, 0.0, HumanState::kStatic)};
  f.cycle();
  EXPECT_EQ(f.at(-20, 0), 150);
  f.world.humans[0].pose.x = 1.0;
  f.cycle();
  EXPECT_EQ(f.at(-20, 0), 0);
  EXPECT_EQ(f.at(20, 0), 150);
  EXPECT_EQ(f.at(0, 0), 107);
  f.world.humans[0].state = HumanState::kMoving;
  f.cycle();
  EXPECT_EQ(f.written_cells(), 0);
}

TEST(HumanSafetyLayer, NonFinitePosesAreSkipped) {
  Fixture f;
  f.world.humans = {make_human(1, kNaN, 0.0), make_human(2, 0.0, kNaN),
                    make_human(3, std::numeric_limits<double>::infinity(), 0.0), make_human(4, 0.5, 0.0)};
  const hanav::WorldBounds b = f.bounds();
  EXPECT_TRUE(std::isfinite(b.min_x) && std::isfinite(b.max_x) && std::isfinite(b.min_y) && std::isfinite(b.max_y));
  EXPECT_NEAR(b.min_x, -1.0, 1e-9);
  f.draw();
  EXPECT_EQ(f.at(10, 0), 150);
  EXPECT_EQ(f.at(-10, 0), 107);
}

TEST(HumanSafetyLayer, HumanAtOrOffTheMapEdgeWritesOnlyMapCells) {
  Fixture f;
  const hanav::GridGeometry& g = f.geometry;
  const double left = g.origin_x + 0.5 * g.resolution;  // centre of column 0
  f.world.humans = {make_human(1, left, 0.0)};
  const hanav::WorldBounds b = f.bounds();
  EXPECT_GE(b.min_x, g.origin_x);  // clipped to the grid
  f.draw();
  EXPECT_EQ(f.master.at(0, 50), 150);
  EXPECT_NEAR(f.master.at(20, 50), 107, 1);
  EXPECT_EQ(f.master.cells().size(), 101u * 101u);

  Fixture corner;
  corner.world.humans = {make_human(1, 3.0, 3.0)};  // 0.475 m beyond both edges
  corner.draw();
  EXPECT_GT(corner.master.at(100, 100), 0);
  EXPECT_GT(corner.written_cells(), 0);

  Fixture far;
  far.world.humans = {make_human(1, 1e12, -1e12)};
  EXPECT_TRUE(far.bounds().empty());
  far.draw();
  EXPECT_EQ(far.written_cells(), 0);
}

TEST(HumanSafetyLayer, WritesOnlyInsideTheWindow) {
  Fixture full;
  full.world.humans = {make_human(1, 0.0, 0.0)};
  full.draw();
  Fixture f;
  f.world.humans = full.world.humans;
  const CellBounds window{40, 55, 60, 70};
  f.draw(window);
  for (unsigned y = 0; y < f.master.size_y(); ++y) {
    for (unsigned x = 0; x < f.master.size_x(); ++x) {
      const bool inside = static_cast<int>(x) >= window.min_x && static_cast<int>(x) < window.max_x &&
                          static_cast<int>(y) >= window.min_y && static_cast<int>(y) < window.max_y;
      EXPECT_EQ(f.master.at(x, y), inside ? full.master.at(x, y) : 0) << x << ", " << y;
    }
  }
  f.draw(CellBounds{-20, -20, 500, 0});  // empty after clipping: nothing happens
  f.draw(CellBounds{});
}

TEST(HumanSafetyLayer, ZeroRadiusOrAmplitudeDrawsNothing) {
  for (const auto& [key, value] : {std::pair{"radius", 0.0}, std::pair{"amplitude", 0.0}}) {
    Fixture f({{key, value}});
    f.world.humans = {make_human(1, 0.0, 0.0)};
    EXPECT_TRUE(f.bounds().empty()) << key;
    f.draw();
    EXPECT_EQ(f.written_cells(), 0) << key;
  }
}

// `body` (hanav, off by default as in CoHAN): cells within the human's radius (0.3 m) + the robot's
// footprint radius (0.34 m, the fake host's default) are inscribed (253), so no path puts the
// robot's centre where its footprint would touch the human; the Gaussian goes on beyond.
constexpr hanav::Pose2D kRobotFarAway{20.0, 20.0, 0.0};

TEST(HumanSafetyLayer, BodyMarksTheDiscWhereTheFootprintWouldTouchTheHumanInscribed) {
  Fixture off;
  off.world.robot.pose = kRobotFarAway;
  off.world.humans = {make_human(1, 0.0, 0.0)};
  off.draw();
  EXPECT_EQ(off.at(0, 0), 150) << "CoHAN: a global path may run through a standing person";

  Fixture f({{"body", true}});
  f.world.robot.pose = kRobotFarAway;
  f.world.humans = {make_human(1, 0.0, 0.0)};
  f.set(0, 2, cost::kLethal);    // stays lethal
  f.set(0, -2, cost::kUnknown);  // never written
  f.draw();
  EXPECT_EQ(f.at(0, 0), cost::kInscribed);
  EXPECT_EQ(f.at(12, 0), cost::kInscribed);  // 0.60 m
  EXPECT_EQ(f.at(-8, 9), cost::kInscribed);  // 0.602 m
  EXPECT_NEAR(f.at(13, 0), 150 * std::exp(-0.65 * 0.65 / 3.0), 1);  // 0.65 m: the Gaussian
  EXPECT_EQ(f.at(0, 2), cost::kLethal);
  EXPECT_EQ(f.at(0, -2), cost::kUnknown);
}

TEST(HumanSafetyLayer, BodyGrowsWithTheRobotAndTheSquareHoldsIt) {
  hanav::testing::FakeHost host;
  host.robot_limits.footprint_radius = 0.6;
  Fixture wide({{"body", true}, {"radius", 0.5}});
  ASSERT_TRUE(wide.layer.configure(
      hanav::testing::params_from_schema(HumanSafetyLayer::schema(), {{"body", true}, {"radius", 0.5}}), host));
  ASSERT_TRUE(wide.layer.on_geometry(wide.geometry));
  wide.world.robot.pose = kRobotFarAway;
  wide.world.humans = {make_human(1, 0.0, 0.0)};
  const hanav::WorldBounds b = wide.bounds();
  EXPECT_NEAR(b.max_x, 0.9, 1e-9);  // 0.3 + 0.6 > radius 0.5
  EXPECT_NEAR(b.min_y, -0.9, 1e-9);
  wide.draw();
  EXPECT_EQ(wide.at(17, 0), cost::kInscribed);  // 0.85 m < 0.3 + 0.6
  EXPECT_EQ(wide.at(19, 0), 0);                 // 0.95 m: beyond body and Gaussian
}

TEST(HumanSafetyLayer, BodyWithOddRadiiAndABadFootprint) {
  Fixture f({{"body", true}}, 201, 101);
  f.world.robot.pose = kRobotFarAway;
  f.world.humans = {make_human(1, -3.0, 0.0), make_human(2, 0.0, 0.0)};
  f.world.humans[0].radius = kNaN;  // counts as 0: the footprint's disc alone, 0.34 m
  f.world.humans[1].radius = -1.0;  // the same
  f.draw();
  EXPECT_EQ(f.at(-60 + 6, 0), cost::kInscribed);  // 0.30 m from human 1
  EXPECT_LT(f.at(-60 + 8, 0), cost::kInscribed);  // 0.40 m: the Gaussian only
  EXPECT_EQ(f.at(6, 0), cost::kInscribed);
  EXPECT_LT(f.at(8, 0), cost::kInscribed);

  Fixture huge({{"body", true}}, 201, 101);
  huge.world.robot.pose = kRobotFarAway;
  huge.world.humans = {make_human(1, 0.0, 0.0)};
  huge.world.humans[0].radius = 1e9;  // clamped to kMaxBodyRadius: the square stays bounded
  const hanav::WorldBounds b = huge.bounds();
  EXPECT_NEAR(b.min_y, -2.525, 1e-9);  // clipped to the grid
  EXPECT_NEAR(b.max_x, 5.025, 1e-9);
  huge.draw();
  EXPECT_EQ(huge.at(98, 0), cost::kInscribed);  // 4.9 m < 5 + 0.34

  hanav::testing::FakeHost host;
  host.robot_limits.footprint_radius = kNaN;
  HumanSafetyLayer layer;
  const hanav::Status s = layer.configure(hanav::testing::params_from_schema(HumanSafetyLayer::schema(), {{"body", true}}), host);
  EXPECT_EQ(s.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("footprint_radius"), std::string::npos) << s.message();
}

TEST(HumanSafetyLayer, NoBodyForAHumanTheRobotAlreadyTouches) {
  // Else the robot's own cell is inscribed and the global planner refuses to start from it.
  Fixture f({{"body", true}});
  f.world.robot.pose = {0.3, 0.0, 0.0};
  f.world.humans = {make_human(1, 0.0, 0.0)};
  f.draw();
  EXPECT_EQ(f.at(0, 0), 150);
  EXPECT_EQ(f.at(6, 0), 145);  // 0.3 m: the Gaussian, trunc(150 · exp(−0.09 / 3))
}

TEST(HumanSafetyLayer, BodyNeitherWithRadiusOrAmplitudeZero) {
  for (const char* key : {"radius", "amplitude"}) {
    Fixture f({{"body", true}, {key, 0.0}});
    f.world.robot.pose = kRobotFarAway;
    f.world.humans = {make_human(1, 0.0, 0.0)};
    f.draw();
    EXPECT_EQ(f.written_cells(), 0) << key;
    EXPECT_TRUE(f.bounds().empty()) << key;
  }
}

}  // namespace
