// Unit tests of the conflict_aware model's path tracking, corridor test, perception helpers and
// clearance map.
#include "path_tracking.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "clearance_map.hpp"
#include "human_models/common/test/human_sim_harness.hpp"

namespace {

using hanav::plugins::human_models::PathTracking;
using hanav::plugins::human_models::Vector2;

// An L: (0, 0) -> (4, 0) -> (4, 4).
PathTracking l_path() {
  PathTracking t;
  t.path() = {{0, 0, 0}, {2, 0, 0}, {4, 0, 0}, {4, 2, 0}, {4, 4, 0}};
  t.restart();
  return t;
}

TEST(PathTracking, ProgressCarrotAndRemaining) {
  PathTracking t = l_path();
  EXPECT_NEAR(t.remaining(), 8.0, 1e-12);
  t.update({1.0, 0.3}, 2.0);
  EXPECT_NEAR(t.progress_point().x, 1.0, 1e-12);
  EXPECT_NEAR(t.progress_point().y, 0.0, 1e-12);
  EXPECT_NEAR(t.remaining(), 7.0, 1e-12);
  const Vector2 c = t.carrot(4.0);  // 3 m along x, then 1 m up
  EXPECT_NEAR(c.x, 4.0, 1e-12);
  EXPECT_NEAR(c.y, 1.0, 1e-12);
  EXPECT_NEAR(t.carrot(100.0).y, 4.0, 1e-12) << "past the end: the end";
  EXPECT_NEAR(t.direction().x, 1.0, 1e-12);
}

TEST(PathTracking, ProgressNeverGoesBackNorJumpsBeyondTheSearch) {
  PathTracking t = l_path();
  t.update({3.0, 0.0}, 5.0);
  t.update({1.0, 0.0}, 5.0);  // walked back: progress stays
  EXPECT_NEAR(t.progress_point().x, 3.0, 1e-12);
  PathTracking u = l_path();
  u.update({4.0, 3.5}, 1.0);  // nearest is far along, beyond the 1 m search window
  EXPECT_LT(u.progress_point().x, 2.5);
  u.update({4.0, 3.5}, 10.0);
  EXPECT_NEAR(u.progress_point().y, 3.5, 1e-12);
  EXPECT_NEAR(u.direction().y, 1.0, 1e-12);
}

TEST(PathTracking, FirstContactAheadWithinTheCorridor) {
  PathTracking t = l_path();
  t.update({1.0, 0.0}, 2.0);
  EXPECT_NEAR(t.first_contact({2.5, 0.5}, 0.8, 3.0), 1.0, 1e-12) << "nearest point of the first segment in reach";
  EXPECT_LT(t.first_contact({2.5, 1.0}, 0.8, 3.0), 0.0) << "outside the corridor";
  EXPECT_NEAR(t.first_contact({4.5, 1.0}, 0.8, 4.0), 4.0, 1e-12) << "around the corner";
  EXPECT_LT(t.first_contact({4.5, 1.5}, 0.8, 3.0), 0.0) << "beyond the look-ahead";
  EXPECT_NEAR(t.first_contact({4.3, 0.0}, 0.8, 2.8), 2.8, 1e-12) << "disc reaches into the clipped end";
  EXPECT_LT(t.first_contact({0.5, 0.0}, 0.8, 3.0), 0.0) << "behind the human";
  EXPECT_LT(t.first_contact({1.0, 0.5}, 0.8, 3.0), 0.0) << "beside the human";
}

TEST(PathTracking, StraightPath) {
  PathTracking t;
  t.reserve(2);
  t.straight({1, 1}, {1, 3});
  ASSERT_EQ(t.path().size(), 2u);
  EXPECT_NEAR(t.path().front().theta, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(t.remaining(), 2.0, 1e-12);
}

TEST(Perception, FieldOfViewAndRange) {
  using hanav::plugins::human_models::in_field_of_view;
  const double half_circle = std::numbers::pi;
  EXPECT_TRUE(in_field_of_view({0, 0}, 0.0, {3, 2.9}, half_circle, 10.0));
  EXPECT_TRUE(in_field_of_view({0, 0}, 0.0, {0, 2}, half_circle, 10.0)) << "exactly at 90 deg";
  EXPECT_FALSE(in_field_of_view({0, 0}, 0.0, {-1, 2}, half_circle, 10.0));
  EXPECT_FALSE(in_field_of_view({0, 0}, 0.0, {11, 0}, half_circle, 10.0));
  EXPECT_TRUE(in_field_of_view({0, 0}, std::numbers::pi, {-1, 0.2}, half_circle, 10.0));
}

TEST(Perception, WallsHideAgents) {
  using hanav::plugins::human_models::line_of_sight;
  hanav::Costmap map = hanav::testing::open_map(10, 10);
  hanav::testing::add_wall(map, 5.0, 0.0, 5.2, 6.0);
  EXPECT_FALSE(line_of_sight(&map, {2, 3}, {8, 3}, hanav::cost::kLethal));
  EXPECT_TRUE(line_of_sight(&map, {2, 8}, {8, 8}, hanav::cost::kLethal));
  EXPECT_TRUE(line_of_sight(nullptr, {2, 3}, {8, 3}, hanav::cost::kLethal));
}

}  // namespace

namespace {

using hanav::plugins::human_models::ClearanceMap;

TEST(ClearanceMap, InflatesWallsByTheRadiusThenACostBand) {
  hanav::Costmap map = hanav::testing::open_map(4, 2, 0.1);
  map.set(10, 10, hanav::cost::kLethal);  // the square [1.0, 1.1] x [1.0, 1.1]
  ClearanceMap clearance;
  clearance.update(map, 0.3, 0.5, hanav::cost::kLethal);
  const hanav::Costmap& c = clearance.costmap();
  EXPECT_EQ(c.at(10, 10), hanav::cost::kLethal);
  EXPECT_EQ(c.at(13, 10), hanav::cost::kInscribed);  // centre 0.25 m from the wall's edge
  EXPECT_GT(c.at(14, 10), 0);                        // 0.35 m: in the band
  EXPECT_LT(c.at(14, 10), hanav::cost::kInscribed);
  EXPECT_GT(c.at(14, 10), c.at(16, 10)) << "cost falls with distance";
  EXPECT_EQ(c.at(19, 10), 0) << "0.85 m: beyond radius + clearance";
  EXPECT_EQ(c.at(10, 13), hanav::cost::kInscribed) << "in every direction";
  EXPECT_EQ(map.at(13, 10), 0) << "the static map itself is untouched";
}

TEST(ClearanceMap, RebuiltForAnotherMap) {
  hanav::Costmap a = hanav::testing::open_map(2, 2, 0.1);
  hanav::Costmap b = a;
  b.set(0, 0, hanav::cost::kLethal);
  ClearanceMap clearance;
  clearance.update(a, 0.3, 0.5, hanav::cost::kLethal);
  EXPECT_EQ(clearance.costmap().at(1, 1), 0);
  clearance.update(b, 0.3, 0.5, hanav::cost::kLethal);
  EXPECT_EQ(clearance.costmap().at(1, 1), hanav::cost::kInscribed);
}

// Issue #12: humans with the same map and body share one clearance map; a stamp (a detour's
// blocker) is seen only by the human that made it and is gone after restore().
TEST(ClearanceMap, HumansShareOneMapAndStampOnlyTheirOwnView) {
  hanav::Costmap map = hanav::testing::open_map(4, 2, 0.1);
  ClearanceMap a;
  ClearanceMap b;
  a.update(map, 0.3, 0.5, hanav::cost::kLethal);
  b.update(map, 0.3, 0.5, hanav::cost::kLethal);
  EXPECT_EQ(&a.costmap(), &b.costmap()) << "one map for both";
  ClearanceMap wider;
  wider.update(map, 0.4, 0.5, hanav::cost::kLethal);
  EXPECT_NE(&wider.costmap(), &a.costmap()) << "another radius, another map";
  a.stamp_disc(2.0, 1.0, 0.2);
  EXPECT_EQ(a.costmap().at(20, 10), hanav::cost::kLethal);
  EXPECT_EQ(b.costmap().at(20, 10), 0) << "the stamp is a's alone";
  a.restore();
  EXPECT_EQ(&a.costmap(), &b.costmap());
  EXPECT_EQ(a.costmap().at(20, 10), 0);
  a.stamp_disc(2.0, 1.0, 0.2);  // the thread's scratch copy is reused, and equals the map again
  EXPECT_EQ(a.costmap().at(20, 10), hanav::cost::kLethal);
  EXPECT_EQ(a.costmap().at(30, 10), 0);
  a.restore();
}

// A planner that throws between stamp and restore must not leave its disc for anyone else.
TEST(ClearanceMap, StampsLeftBehindReachNobodyElse) {
  hanav::Costmap map = hanav::testing::open_map(4, 2, 0.1);
  ClearanceMap b;
  b.update(map, 0.3, 0.5, hanav::cost::kLethal);
  {
    ClearanceMap a;
    a.update(map, 0.3, 0.5, hanav::cost::kLethal);
    a.stamp_disc(2.0, 1.0, 0.2);  // ... and no restore()
    a.update(map, 0.3, 0.5, hanav::cost::kLethal);  // its next plan starts from the plain map
    EXPECT_EQ(a.costmap().at(20, 10), 0);
    a.stamp_disc(2.0, 1.0, 0.2);
  }  // destroyed with its stamp in: put back
  b.stamp_disc(1.0, 1.0, 0.1);
  EXPECT_EQ(b.costmap().at(20, 10), 0) << "a's disc is not in b's view";
  EXPECT_EQ(b.costmap().at(10, 10), hanav::cost::kLethal);
  b.restore();
  ClearanceMap c;
  c.update(map, 0.3, 0.5, hanav::cost::kLethal);
  c.stamp_disc(3.0, 1.0, 0.1);
  b.stamp_disc(1.0, 1.0, 0.1);  // takes the scratch over: c's stamp is dropped from it
  EXPECT_EQ(b.costmap().at(30, 10), 0);
  EXPECT_EQ(c.costmap().at(30, 10), 0) << "c's view is the shared map again";
  c.restore();  // does not write into b's copy
  EXPECT_EQ(b.costmap().at(10, 10), hanav::cost::kLethal);
  b.restore();
}

TEST(ClearanceMap, AMapMadeAfterAnotherIsNeverTakenForIt) {
  // Maps made one after another (scenarios in one process) may get the same address.
  for (int round = 0; round < 4; ++round) {
    hanav::Costmap map = hanav::testing::open_map(2, 2, 0.1);
    if (round % 2 == 1) map.set(0, 0, hanav::cost::kLethal);
    ClearanceMap clearance;
    clearance.update(map, 0.3, 0.5, hanav::cost::kLethal);
    EXPECT_EQ(clearance.costmap().at(1, 1), round % 2 == 1 ? hanav::cost::kInscribed : 0) << "round " << round;
  }
}

}  // namespace
