// `cohan_modes`: stuck detection (§3.3 A), backoff poses (§3.4) and the three ways out of a backoff.
#include <gtest/gtest.h>

#include "modes_fixture.hpp"

namespace {

using namespace cohan_modes_test;

// The robot stands still from cycle 0; human 1 stops 1 m ahead at cycle 10. Runs to the backoff
// and checks every stage on the way.
void stuck_until_backoff(Scene& s) {
  s.human_stops_in_front();
  ASSERT_EQ(s.decision.mode, PlanningMode::kDualBand);
  ASSERT_EQ(s.predictor(1), "behind");
  ASSERT_GT(s.run_until(PlanningMode::kVelObs, 40), 0);
  EXPECT_NEAR(s.world.time, 2.0, 1e-9);  // 2 s without progress
  EXPECT_EQ(s.state(1), HumanState::kStopped);
  EXPECT_TRUE(s.banded(1));
  EXPECT_EQ(s.predictor(1), "velocity");
  EXPECT_TRUE(s.reason_has("VelObs: stuck 2.0 s behind human 1 at 1.0 m")) << s.decision.reason;
  for (int k = 0; k < 19; ++k) {
    s.step();
    ASSERT_EQ(s.decision.mode, PlanningMode::kVelObs) << "cycle " << s.cycle;
  }
  s.step();  // the 20th more stuck cycle
  ASSERT_EQ(s.decision.mode, PlanningMode::kBackoff) << s.decision.reason;
  EXPECT_NEAR(s.world.time, 4.0, 1e-9);
  EXPECT_TRUE(s.decision.banded_humans.empty());
  EXPECT_TRUE(s.decision.predictors.empty());
  EXPECT_FALSE(s.decision.goal_reached_reportable);
  EXPECT_EQ(s.state(1), HumanState::kBlocked);
}

void expect_pose(const std::optional<hanav::Pose2D>& pose, double x, double y) {
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->x, x, 1e-9);
  EXPECT_NEAR(pose->y, y, 1e-9);
  EXPECT_NEAR(pose->theta, 0.0, 1e-12);  // the robot's heading is kept
}

TEST(CohanModesStuck, VelObsAfterTwoSecondsThenBackoffToTheLeftAfterTwentyCycles) {
  Scene s({{"backoff_slide", 0.0}});  // CoHAN's poses, not slid outwards
  stuck_until_backoff(s);
  expect_pose(s.decision.goal_override, -0.2, 1.0);
  EXPECT_TRUE(s.reason_has("Backoff: to (-0.20, 1.00) left, waiting for human 1")) << s.decision.reason;
  s.world.robot.pose = {-0.1, 0.5, 0.0};  // on its way: the pose was computed once
  s.steps(5);
  EXPECT_EQ(s.decision.mode, PlanningMode::kBackoff);
  expect_pose(s.decision.goal_override, -0.2, 1.0);
  EXPECT_FALSE(s.decision.goal_reached_reportable);
}

TEST(CohanModesStuck, WithTheLeftBlockedTheRobotBacksOffToTheRight) {
  Scene s({{"backoff_slide", 0.0}});  // CoHAN's poses, not slid outwards
  s.wall(-0.6, 0.2, 0.8, 1.2);
  stuck_until_backoff(s);
  expect_pose(s.decision.goal_override, -0.2, -1.0);
  EXPECT_TRUE(s.reason_has("right")) << s.decision.reason;
}

TEST(CohanModesStuck, AWallNearTheFullSideOffsetBringsThePoseNearerDownToLateralMin) {
  // A wall from y = 1.2 up: the footprint (0.34 m) at the full 1.0 m offset touches it, so the left
  // pose comes nearer, in 5 cm steps, until free; with lateral_min 1.0 the left is out and it goes right.
  Scene s({{"backoff_slide", 0.0}});
  s.wall(-1.0, 0.8, 1.2, 1.6);
  stuck_until_backoff(s);
  ASSERT_TRUE(s.decision.goal_override.has_value());
  EXPECT_NEAR(s.decision.goal_override->x, -0.2, 1e-9);
  EXPECT_GE(s.decision.goal_override->y, 0.7 - 1e-9);
  EXPECT_LE(s.decision.goal_override->y, 0.9 + 1e-9);
  EXPECT_TRUE(s.reason_has("left")) << s.decision.reason;

  Scene fixed({{"backoff_slide", 0.0}, {"backoff_lateral_min", 1.0}});
  fixed.wall(-1.0, 0.8, 1.2, 1.6);
  stuck_until_backoff(fixed);
  expect_pose(fixed.decision.goal_override, -0.2, -1.0);
}

TEST(CohanModesStuck, ALethalCellInTheFootprintDiscRulesAPoseOutUnlessDisabled) {
  for (const bool check : {true, false}) {
    Scene s({{"backoff_check_footprint", check}, {"backoff_slide", 0.0}, {"backoff_lateral_min", 1.0}});
    int mx = 0;
    int my = 0;
    ASSERT_TRUE(s.map.world_to_map(-0.2, 1.25, mx, my));  // 0.25 m from the left pose
    s.map.set(static_cast<unsigned>(mx), static_cast<unsigned>(my), hanav::cost::kLethal);
    stuck_until_backoff(s);
    expect_pose(s.decision.goal_override, -0.2, check ? -1.0 : 1.0);
  }
  // An inscribed cell only marks where the centre may not be: in the disc it does not rule the pose out.
  Scene inscribed({{"backoff_slide", 0.0}});
  int mx = 0;
  int my = 0;
  ASSERT_TRUE(inscribed.map.world_to_map(-0.2, 1.25, mx, my));
  inscribed.map.set(static_cast<unsigned>(mx), static_cast<unsigned>(my), hanav::cost::kInscribed);
  stuck_until_backoff(inscribed);
  expect_pose(inscribed.decision.goal_override, -0.2, 1.0);
}

TEST(CohanModesStuck, WithBothSidesWalledBesideTheRobotASideFartherBackIsChosen) {
  Scene s({{"backoff_slide", 0.0}});  // CoHAN's poses, not slid outwards
  s.wall(-1.0, 0.3, 0.5, 1.5);    // left of the robot, x -1.0 .. 0.3
  s.wall(-1.0, 0.3, -1.5, -0.5);  // right
  stuck_until_backoff(s);
  // Back 0.2, 0.45, ..., 1.45 m: the first whose footprint disc (0.34 m) clears the walls' end at x -1.0.
  expect_pose(s.decision.goal_override, -1.45, 1.0);
}

TEST(CohanModesStuck, WithNoSideFreeTheRobotStepsBackUntilASideIs) {
  Scene s({{"backoff_search_back", 0.0}, {"backoff_slide", 0.0}});  // CoHAN's candidates only: (-0.2, +-1.0), then behind
  s.wall(-1.0, 0.3, 0.5, 1.5);
  s.wall(-1.0, 0.3, -1.5, -0.5);
  stuck_until_backoff(s);
  expect_pose(s.decision.goal_override, -0.5, 0.0);
  EXPECT_TRUE(s.reason_has("behind")) << s.decision.reason;
  s.world.robot.pose = {-0.2, 0.0, 0.0};  // on its way: the step is kept
  s.step();
  expect_pose(s.decision.goal_override, -0.5, 0.0);
  s.world.robot.pose = {-0.45, 0.0, 0.0};  // reached: the sides are still walled, the next step
  s.step();
  expect_pose(s.decision.goal_override, -0.95, 0.0);
  s.world.robot.pose = {-1.4, 0.0, 0.0};  // past the walls: the left side is free at (-1.6, 1.0)
  s.step();
  expect_pose(s.decision.goal_override, -1.6, 1.0);
  EXPECT_TRUE(s.reason_has("left")) << s.decision.reason;
  s.world.robot.pose = {-1.5, 0.5, 0.0};  // a side pose is kept
  s.step();
  expect_pose(s.decision.goal_override, -1.6, 1.0);
}

TEST(CohanModesStuck, AFreeSidePoseSlidesOutwardsWhileItStaysFree) {
  Scene s;  // backoff_slide 0.5 m
  s.wall(-1.0, 0.5, 1.62, 2.5);  // a wall on the left, 1.62 m off the robot's line
  stuck_until_backoff(s);
  // (-0.2, 1.0) is free; out to 1.25 the footprint disc (0.34 m) still clears the wall's first cells.
  ASSERT_TRUE(s.decision.goal_override.has_value());
  EXPECT_NEAR(s.decision.goal_override->x, -0.2, 1e-9);
  EXPECT_GT(s.decision.goal_override->y, 1.0 + 0.1);
  EXPECT_LT(s.decision.goal_override->y, 1.62 - 0.34 + 1e-9) << "not into the wall";
  Scene open;
  stuck_until_backoff(open);
  expect_pose(open.decision.goal_override, -0.2, 1.5);  // nothing in the way: the full 0.5 m
}

TEST(CohanModesStuck, TheCounterIsNotResetWhenTheRobotMovesAgain) {
  Scene s;
  s.human_stops_in_front();
  ASSERT_GT(s.run_until(PlanningMode::kVelObs, 40), 0);
  s.steps(5);
  s.world.robot.pose.x = -0.1;  // progress: the stuck condition stops holding
  s.step();
  EXPECT_EQ(s.decision.mode, PlanningMode::kVelObs);  // bands stay VelObs (change_mode >= 1)
  EXPECT_EQ(s.predictor(1), "velocity");
  EXPECT_TRUE(s.reason_has("stuck detection fired")) << s.decision.reason;
}

TEST(CohanModesBackoffExit, TheHumanWalkingPastEndsTheBackoffAndResetsTheModes) {
  Scene s;
  stuck_until_backoff(s);
  s.human(1, -1.5, 0.5, -1.0, 0.0);  // now behind the robot, walking on
  s.step();
  EXPECT_NE(s.decision.mode, PlanningMode::kBackoff);
  EXPECT_FALSE(s.decision.goal_override.has_value());
  EXPECT_TRUE(s.decision.goal_reached_reportable);
  EXPECT_EQ(s.state(1), HumanState::kMoving);  // BLOCKED -> MOVING: it moves
  EXPECT_TRUE(s.reason_has("backoff ended: human 1 passed or left")) << s.decision.reason;
  s.human(2, 2.0, 1.0, -0.5, 0.0);
  s.step();
  EXPECT_EQ(s.decision.mode, PlanningMode::kDualBand);  // change counter back to 0
  EXPECT_EQ(s.predictor(2), "behind");
}

TEST(CohanModesBackoffExit, TheRobotTurningOnItsWayBackDoesNotEndTheBackoff) {
  Scene s;
  stuck_until_backoff(s);
  s.world.robot.pose = {-0.1, 0.4, 2.0};  // turned left by 2 rad: the standing human is behind its heading
  s.steps(3);
  EXPECT_EQ(s.decision.mode, PlanningMode::kBackoff) << s.decision.reason;
  EXPECT_EQ(s.state(1), HumanState::kBlocked);
  s.human(1, -1.5, 0.5, -1.0, 0.0);  // it passes: behind the heading the backoff began with
  s.step();
  EXPECT_TRUE(s.reason_has("backoff ended: human 1 passed or left")) << s.decision.reason;
}

TEST(CohanModesBackoffExit, AStuckHumanHiddenForAMomentHasNotLeft) {
  Scene s;
  stuck_until_backoff(s);
  const std::vector<hanav::HumanTrack> tracked = s.world.humans;
  s.world.humans.clear();  // occluded: the tracker reports nobody
  s.steps(9);              // 0.9 s < stuck_lost_after 1 s
  EXPECT_EQ(s.decision.mode, PlanningMode::kBackoff) << s.decision.reason;
  s.world.humans = tracked;  // seen again, still standing there
  s.step();
  EXPECT_EQ(s.decision.mode, PlanningMode::kBackoff) << s.decision.reason;
  s.world.humans.clear();
  EXPECT_EQ(s.run_while(PlanningMode::kBackoff, 20), 10) << "gone for stuck_lost_after (1 s): it left";
  EXPECT_TRUE(s.reason_has("human 1 passed or left")) << s.decision.reason;
}

TEST(CohanModesBackoffExit, ASecondHumanNearerThanTheStuckOneDoesNotEndItButTwoDo) {
  Scene s;
  stuck_until_backoff(s);
  s.human(2, 0.8, 0.5);
  s.step();
  EXPECT_EQ(s.decision.mode, PlanningMode::kBackoff);  // still among the 2 nearest candidates
  s.human(3, 0.7, -0.5);
  s.step();
  EXPECT_NE(s.decision.mode, PlanningMode::kBackoff);
  EXPECT_EQ(s.state(1), HumanState::kStatic);  // BLOCKED -> STATIC: it stands
}

TEST(CohanModesBackoffExit, TheBackoffTimesOutAfterThirtySeconds) {
  Scene s;
  stuck_until_backoff(s);
  const double start = s.world.time;
  ASSERT_GT(s.run_while(PlanningMode::kBackoff, 400), 0);
  EXPECT_NEAR(s.world.time - start, 30.0, 1e-6);
  EXPECT_FALSE(s.decision.goal_override.has_value());
  EXPECT_EQ(s.state(1), HumanState::kStatic);
  EXPECT_TRUE(s.reason_has("backoff ended: timeout (30 s)")) << s.decision.reason;
}

TEST(CohanModesBackoffExit, ANewGoalEndsTheBackoffButASmallJitterDoesNot) {
  Scene s;
  stuck_until_backoff(s);
  s.world.goal->x += 0.005;
  s.step();
  EXPECT_EQ(s.decision.mode, PlanningMode::kBackoff);
  s.world.goal = hanav::Pose2D{3.0, 3.0, 1.0};
  s.step();
  EXPECT_NE(s.decision.mode, PlanningMode::kBackoff);
  EXPECT_FALSE(s.decision.goal_override.has_value());
  EXPECT_TRUE(s.decision.goal_reached_reportable);
  EXPECT_TRUE(s.reason_has("backoff ended: new goal")) << s.decision.reason;
  Scene t;  // a cancelled goal also ends it
  stuck_until_backoff(t);
  t.world.goal.reset();
  t.step();
  EXPECT_NE(t.decision.mode, PlanningMode::kBackoff);
}

}  // namespace
