// Unit tests of the mode policy helpers: candidates (radius, in front, sorted, invalid and
// inside-footprint tracks), CoHAN's ray trace (walls, off-map samples, the bodies' own cells),
// robot-frame offsets and the decision buffers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "mode_policies/common/decision_buffers.hpp"
#include "mode_policies/common/human_candidates.hpp"
#include "mode_policies/common/line_of_sight.hpp"

namespace {

namespace mp = hanav::mode_policies;

hanav::HumanTrack human(int id, double x, double y) {
  hanav::HumanTrack h;
  h.id = id;
  h.pose = {x, y, 0.0};
  return h;
}

TEST(Candidates, AreTheHumansInFrontWithinTheRadiusNearestFirst) {
  hanav::WorldSnapshot world;
  world.robot.pose = {0.0, 0.0, std::numbers::pi / 2.0};  // facing +y
  world.humans = {human(1, 0.0, 5.0),  human(2, 0.5, 1.0), human(3, 0.0, -1.0),
                  human(4, 0.0, 10.5), human(5, 0.1, 0.1), human(6, std::numeric_limits<double>::quiet_NaN(), 1.0)};
  std::vector<mp::Placement> placements;
  std::vector<mp::Candidate> candidates;
  mp::collect_candidates(world, 10.0, 0.34, placements, candidates);
  ASSERT_EQ(candidates.size(), 2u);
  EXPECT_EQ(candidates[0].index, 1u);
  EXPECT_NEAR(candidates[0].distance, std::hypot(0.5, 1.0), 1e-12);
  EXPECT_EQ(candidates[1].index, 0u);
  EXPECT_EQ(placements[2], mp::Placement::kBehind);
  EXPECT_EQ(placements[3], mp::Placement::kTooFar);
  EXPECT_EQ(placements[4], mp::Placement::kInsideFootprint);
  EXPECT_EQ(placements[5], mp::Placement::kInvalid);
}

TEST(Candidates, AHumanBesideTheRobotIsInFront) {  // ahead = 0 counts (ahead >= 0)
  hanav::WorldSnapshot world;
  world.humans = {human(1, 0.0, 2.0)};
  std::vector<mp::Placement> placements;
  std::vector<mp::Candidate> candidates;
  mp::collect_candidates(world, 10.0, 0.34, placements, candidates);
  EXPECT_EQ(candidates.size(), 1u);
}

// 4 m x 4 m at 0.05 m, origin (-2, -2); a lethal wall at x in [0.9, 1.0), y in [-0.5, 0.5).
hanav::Costmap walled_map() {
  hanav::Costmap map({80, 80, 0.05, -2.0, -2.0});
  for (unsigned my = 30; my < 50; ++my)
    for (unsigned mx = 58; mx < 60; ++mx) map.set(mx, my, hanav::cost::kLethal);
  return map;
}

TEST(LineOfSight, IsBlockedByALethalWallOnly) {
  hanav::Costmap map = walled_map();
  EXPECT_FALSE(mp::line_of_sight(map, {0.0, 0.0}, {1.8, 0.0}, 500, 0.34, 0.3));
  EXPECT_TRUE(mp::line_of_sight(map, {0.0, 0.0}, {1.8, 1.0}, 500, 0.34, 0.3));  // passes above the wall
  for (unsigned my = 30; my < 50; ++my)
    for (unsigned mx = 58; mx < 60; ++mx) map.set(mx, my, hanav::cost::kInscribed);
  EXPECT_TRUE(mp::line_of_sight(map, {0.0, 0.0}, {1.8, 0.0}, 500, 0.34, 0.3));  // 253 does not hide
}

TEST(LineOfSight, SamplesOffTheMapDoNotBlockButTheInMapPartDoes) {
  const hanav::Costmap map = walled_map();
  EXPECT_TRUE(mp::line_of_sight(map, {0.0, 1.0}, {6.0, 1.0}, 500, 0.34, 0.3));
  EXPECT_FALSE(mp::line_of_sight(map, {0.0, 0.0}, {6.0, 0.0}, 500, 0.34, 0.3));
}

TEST(LineOfSight, AHumanOnItsOwnLethalCellIsNotHiddenByIt) {
  hanav::Costmap map({80, 80, 0.05, -2.0, -2.0});
  int mx = 0;
  int my = 0;
  ASSERT_TRUE(map.world_to_map(1.5, 0.0, mx, my));
  map.set(static_cast<unsigned>(mx), static_cast<unsigned>(my), hanav::cost::kLethal);
  EXPECT_TRUE(mp::line_of_sight(map, {0.0, 0.0}, {1.5, 0.0}, 500, 0.34, 0.3));
  EXPECT_FALSE(mp::line_of_sight(map, {0.0, 0.0}, {1.5, 0.0}, 500, 0.34, 0.0));  // CoHAN's own rule
}

TEST(RobotFrame, KeepsTheHeadingAndRotatesTheOffset) {
  const hanav::Pose2D robot{1.0, 2.0, std::numbers::pi / 2.0};
  const hanav::Pose2D left = mp::robot_frame_to_map(robot, -0.2, 1.0);  // facing +y: left is -x
  EXPECT_NEAR(left.x, 0.0, 1e-12);
  EXPECT_NEAR(left.y, 1.8, 1e-12);
  EXPECT_DOUBLE_EQ(left.theta, robot.theta);
}

TEST(DecisionBuffers, ResetEveryFieldAndReuseThePredictorStrings) {
  hanav::ModeDecision d;
  d.mode = hanav::PlanningMode::kBackoff;
  d.goal_override = hanav::Pose2D{1, 2, 3};
  d.goal_reached_reportable = false;
  d.humans.push_back({});
  mp::begin_decision(d, 3);
  EXPECT_EQ(d.mode, hanav::PlanningMode::kSingleBand);
  EXPECT_FALSE(d.goal_override.has_value());
  EXPECT_TRUE(d.goal_reached_reportable);
  EXPECT_TRUE(d.humans.empty());
  EXPECT_GE(d.humans.capacity(), mp::kReservedHumans);
  const std::string name = "a_predictor_with_a_long_instance_id";
  mp::add_band(d, 4, name);
  mp::add_band(d, 5, name);
  mp::end_bands(d);
  const char* storage = d.predictors[0].predictor.data();
  mp::begin_decision(d, 3);
  mp::add_band(d, 6, name);
  mp::end_bands(d);
  ASSERT_EQ(d.predictors.size(), 1u);
  EXPECT_EQ(d.predictors[0].human_id, 6);
  EXPECT_EQ(d.predictors[0].predictor.data(), storage);
}

TEST(ReasonText, FormatsIdsAndCutsLongText) {
  mp::ReasonText text;
  text.clear();
  text.append("DualBand: humans ");
  const int ids[] = {3, 5};
  text.append_ids(ids);
  EXPECT_EQ(text.view(), "DualBand: humans 3, 5");
  for (int k = 0; k < 100; ++k) text.append(" %d", k);
  EXPECT_EQ(text.view().size(), mp::ReasonText::kCapacity - 1);
}

}  // namespace
