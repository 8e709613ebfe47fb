// Unit tests of the `human_visibility` layer: the human Gaussian (mission_spec.md §5, radius 1.5,
// var = radius) on the half-plane behind the human only. A = 254 gives 254, 233.7, 182.0, 120.7 at
// d = 0, 0.5, 1.0, 1.25 m, truncated to 254, 233, 181 (or 182 by rounding of the cell centre), 120;
// the spec's table rounds them. The selection rules and the cut-off are shared code, tested in
// human_safety.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "human_visibility_layer.hpp"
#include "layers/human_common/test/human_layer_fixture.hpp"

namespace {

using hanav::CellBounds;
using hanav::HumanState;
using hanav::plugins::HumanVisibilityLayer;
using hanav::testing::kNaN;
using hanav::testing::make_human;
using Fixture = hanav::testing::HumanLayerFixture<HumanVisibilityLayer>;

TEST(HumanVisibilityLayer, HalfGaussianBehindTheHuman) {
  Fixture f;
  f.world.humans = {make_human(1, 0.0, 0.0, 0.0)};  // facing +x
  f.draw();
  EXPECT_EQ(f.at(0, 0), 254);
  EXPECT_EQ(f.at(-10, 0), 233);       // 0.5 m behind
  EXPECT_NEAR(f.at(-20, 0), 182, 1);  // 1.0 m
  EXPECT_EQ(f.at(-25, 0), 120);       // 1.25 m
  EXPECT_EQ(f.at(-26, 0), 0);         // beyond the cut-off
  EXPECT_NEAR(f.at(0, 20), 182, 1);   // beside: h · (p − p_h) = 0 counts as behind
  for (int dy = -50; dy <= 50; ++dy) {
    for (int dx = -50; dx <= 50; ++dx) {
      const double d = 0.05 * std::hypot(dx, dy);
      if (dx > 0) {
        EXPECT_EQ(f.at(dx, dy), 0) << dx << ", " << dy;  // in front
      } else if (d <= 1.25 + 1e-9) {
        EXPECT_GT(f.at(dx, dy), 0) << dx << ", " << dy;
      }
    }
  }
}

TEST(HumanVisibilityLayer, FollowsTheHeading) {
  Fixture f;
  f.world.humans = {make_human(1, 0.0, 0.0, std::numbers::pi / 2.0)};  // facing +y
  f.draw();
  EXPECT_EQ(f.at(0, 10), 0);
  EXPECT_EQ(f.at(0, -10), 233);
  EXPECT_GT(f.at(10, -1), 0);

  Fixture diagonal;
  diagonal.world.humans = {make_human(1, 0.0, 0.0, std::numbers::pi / 4.0)};
  diagonal.draw();
  EXPECT_GT(diagonal.at(-5, -5), 0);
  EXPECT_GT(diagonal.at(5, -6), 0);
  EXPECT_EQ(diagonal.at(6, -5), 0);
  EXPECT_EQ(diagonal.at(5, 5), 0);
}

TEST(HumanVisibilityLayer, UsesTheSharedSelection) {
  Fixture f({}, 201, 101);
  f.world.humans = {make_human(1, -3.5, 0.0, 0.0, HumanState::kStatic),
                    make_human(2, 0.0, 0.0, 0.0, HumanState::kMoving),
                    make_human(3, 3.5, 0.0, 0.0, HumanState::kStatic, {0.3, 0.0, 0.0})};
  f.draw();
  EXPECT_EQ(f.at(-70, 0), 254);
  EXPECT_EQ(f.at(0, 0), 0);
  EXPECT_EQ(f.at(70, 0), 254) << "marked static: drawn, whatever its tracked twist";
  Fixture twist({{"check_twist", true}}, 201, 101);
  twist.world.humans = f.world.humans;
  twist.draw();
  EXPECT_EQ(twist.at(-70, 0), 254);
  EXPECT_EQ(twist.at(70, 0), 0) << "check_twist: a static human with a twist is not drawn";

  Fixture unassessed({}, 201, 101);
  unassessed.world.humans = {make_human(1, -3.5, 0.0), make_human(2, 0.0, 0.0)};
  unassessed.draw();
  EXPECT_EQ(unassessed.at(-70, 0), 254);
  EXPECT_EQ(unassessed.at(0, 0), 254);
}

TEST(HumanVisibilityLayer, NonFiniteHeadingOrPositionIsSkipped) {
  Fixture f;
  f.world.humans = {make_human(1, 0.0, 0.0, kNaN), make_human(2, kNaN, 1.0, 0.0)};
  EXPECT_TRUE(f.bounds().empty());
  f.draw();
  EXPECT_EQ(f.written_cells(), 0);
}

TEST(HumanVisibilityLayer, BoundsCoverTheSquareAndLastCycles) {
  Fixture f;
  f.world.humans = {make_human(1, 0.0, 0.0, 0.0, HumanState::kStatic)};
  hanav::WorldBounds b = f.bounds();
  EXPECT_LE(b.min_x, -1.5);
  EXPECT_GE(b.max_x, 1.5);
  EXPECT_LE(b.min_y, -1.5);
  EXPECT_GE(b.max_y, 1.5);
  f.world.humans.clear();
  b = f.bounds();
  EXPECT_LE(b.min_x, -1.5);
  EXPECT_GE(b.max_y, 1.5);
  EXPECT_TRUE(f.bounds().empty());
}

TEST(HumanVisibilityLayer, WritesOnlyInsideTheWindowAndTheMap) {
  Fixture full;
  full.world.humans = {make_human(1, 0.0, 0.0, 0.0)};
  full.draw();
  Fixture f;
  f.world.humans = full.world.humans;
  const CellBounds window{30, 30, 52, 45};
  f.draw(window);
  for (unsigned y = 0; y < f.master.size_y(); ++y) {
    for (unsigned x = 0; x < f.master.size_x(); ++x) {
      const bool inside = static_cast<int>(x) >= window.min_x && static_cast<int>(x) < window.max_x &&
                          static_cast<int>(y) >= window.min_y && static_cast<int>(y) < window.max_y;
      EXPECT_EQ(f.master.at(x, y), inside ? full.master.at(x, y) : 0) << x << ", " << y;
    }
  }

  Fixture edge;
  edge.world.humans = {make_human(1, 2.8, 0.0, std::numbers::pi)};  // off the right edge, facing in
  edge.draw();
  EXPECT_EQ(edge.written_cells(), 0);  // everything behind him is off the map
  edge.world.humans[0].pose.theta = 0.0;
  edge.draw();
  EXPECT_GT(edge.master.at(100, 50), 0);
}

// With `body` the disc where the robot's footprint would touch the human (0.3 + 0.34 m) is
// inscribed all round, in front too; the half Gaussian stays behind only.
TEST(HumanVisibilityLayer, BodyIsMarkedAllRoundTheGaussianOnlyBehind) {
  Fixture f({{"body", true}});
  f.world.robot.pose = {20.0, 20.0, 0.0};
  f.world.humans = {make_human(1, 0.0, 0.0, 0.0)};  // facing +x
  f.draw();
  EXPECT_EQ(f.at(10, 0), hanav::cost::kInscribed);   // 0.5 m in front
  EXPECT_EQ(f.at(-10, 0), hanav::cost::kInscribed);  // 0.5 m behind
  EXPECT_EQ(f.at(14, 0), 0);                         // 0.7 m in front: no Gaussian there
  EXPECT_GT(f.at(-14, 0), 0);                        // 0.7 m behind
  EXPECT_LT(f.at(-14, 0), hanav::cost::kInscribed);
}

}  // namespace
