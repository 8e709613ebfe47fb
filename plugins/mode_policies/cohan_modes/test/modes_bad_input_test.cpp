// `cohan_modes` on bad input: no goal, a human on the goal, a human inside the footprint, a tracker
// that stops reporting, NaN tracks, a backoff blocked on every side, no costmap, no world, a clock
// that goes back.
#include <gtest/gtest.h>

#include <limits>

#include "modes_fixture.hpp"

namespace {

using namespace cohan_modes_test;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void to_backoff(Scene& s) {
  s.human_stops_in_front();
  ASSERT_GT(s.run_until(PlanningMode::kBackoff, 40), 0) << s.decision.reason;
}

TEST(CohanModesBadInput, WithoutAGoalTheStillRobotIsNotStuck) {
  Scene s;
  s.world.goal.reset();
  s.human_stops_in_front();
  for (int k = 0; k < 60; ++k) {
    s.step();
    ASSERT_EQ(s.decision.mode, PlanningMode::kDualBand) << s.decision.reason;
  }
  EXPECT_TRUE(s.reason_has("no navigation goal")) << s.decision.reason;
  s.world.goal = hanav::Pose2D{8.0, 0.0, 0.0};  // a goal arrives: the 2 s start now
  EXPECT_EQ(s.run_until(PlanningMode::kVelObs, 30), 21);
}

TEST(CohanModesBadInput, AHumanStandingOnTheGoalMakesTheRobotBackOffWithoutReportingArrival) {
  Scene s;
  s.world.goal = hanav::Pose2D{1.0, 0.0, 0.0};
  s.human(1, 1.0, 0.0);
  s.step();
  EXPECT_EQ(s.state(1), HumanState::kStatic);
  EXPECT_EQ(s.run_until(PlanningMode::kVelObs, 30), 20);
  EXPECT_TRUE(s.decision.banded_humans.empty());  // static: the human layers' business
  EXPECT_EQ(s.run_until(PlanningMode::kBackoff, 30), 20);
  ASSERT_TRUE(s.decision.goal_override.has_value());
  EXPECT_GT(hanav::distance(*s.decision.goal_override, *s.world.goal), 1.0);
  EXPECT_FALSE(s.decision.goal_reached_reportable);
  s.human(1, -0.5, 1.5, -0.5, 0.0);  // it leaves, behind the robot
  s.step();
  EXPECT_NE(s.decision.mode, PlanningMode::kBackoff);
  EXPECT_TRUE(s.decision.goal_reached_reportable);
  EXPECT_FALSE(s.decision.goal_override.has_value());
}

TEST(CohanModesBadInput, AHumanInsideTheFootprintIsIgnored) {
  Scene s;
  s.human(9, 0.1, 0.05, 0.5, 0.0);
  s.human(2, 2.0, 1.0, -0.5, 0.0);
  s.step();
  EXPECT_EQ(s.decision.banded_humans, (std::vector<int>{2}));
  EXPECT_FALSE(s.assessment(9)->candidate);
  EXPECT_EQ(s.state(9), HumanState::kMoving);
  EXPECT_TRUE(s.reason_has("human 9 inside the robot footprint: ignored")) << s.decision.reason;
}

TEST(CohanModesBadInput, ATrackerThatStopsReportingIsForgottenAfterFiveSeconds) {
  Scene s;
  s.human_stops_in_front();
  s.steps(10);
  ASSERT_EQ(s.state(1), HumanState::kStopped);
  s.remove(1);
  s.steps(10);  // 1 s unseen: remembered
  EXPECT_TRUE(s.decision.humans.empty());
  EXPECT_EQ(s.decision.mode, PlanningMode::kSingleBand);
  s.human(1, 1.0, 0.0);
  s.step();
  EXPECT_EQ(s.state(1), HumanState::kStopped);
  s.remove(1);
  s.steps(60);  // 6 s unseen: forgotten
  s.human(1, 1.0, 0.0);
  s.step();
  EXPECT_EQ(s.state(1), HumanState::kStatic);  // first sight again
}

TEST(CohanModesBadInput, TheStuckHumanVanishingEndsTheBackoff) {
  Scene s;
  to_backoff(s);
  s.remove(1);
  EXPECT_EQ(s.run_while(PlanningMode::kBackoff, 20), 10) << "after stuck_lost_after (1 s)";
  EXPECT_FALSE(s.decision.goal_override.has_value());
  EXPECT_TRUE(s.reason_has("backoff ended: human 1 passed or left")) << s.decision.reason;
}

TEST(CohanModesBadInput, NaNTracksAreSkipped) {
  Scene s;
  s.human(1, kNaN, 1.0, -0.5, 0.0);
  s.human(2, 2.0, 1.0, -0.5, 0.0);
  s.human(3, 3.0, -1.0, kNaN, 0.0);
  s.step();
  EXPECT_TRUE(s.status);
  EXPECT_EQ(s.decision.banded_humans, (std::vector<int>{2}));
  for (const int id : {1, 3}) {
    EXPECT_EQ(s.state(id), HumanState::kUnknown);
    EXPECT_FALSE(s.assessment(id)->candidate);
    EXPECT_FALSE(s.assessment(id)->visible);
  }
  EXPECT_EQ(s.decision.reason.find("nan"), std::string::npos) << s.decision.reason;
}

TEST(CohanModesBadInput, ABackoffBlockedOnEverySideWaitsInPlaceAndTimesOut) {
  Scene s;
  s.wall(-2.8, 0.2, 0.8, 1.2);     // left, as far back as the search goes (2 m + the footprint)
  s.wall(-2.8, 0.2, -1.2, -0.8);   // right
  s.wall(-0.7, -0.45, -0.2, 0.2);  // behind
  to_backoff(s);
  // Waiting in place: the goal is where the robot stood (planning on to the real goal would drive it
  // into the human, whom Backoff does not plan around).
  ASSERT_TRUE(s.decision.goal_override.has_value());
  EXPECT_LT(hanav::distance(*s.decision.goal_override, s.world.robot.pose), 1e-9);
  EXPECT_FALSE(s.decision.goal_reached_reportable);
  EXPECT_TRUE(s.reason_has("left, right and behind are blocked, waiting in place for human 1")) << s.decision.reason;
  EXPECT_EQ(s.run_while(PlanningMode::kBackoff, 400), 300);  // 30 s
  EXPECT_TRUE(s.reason_has("timeout")) << s.decision.reason;
}

TEST(CohanModesBadInput, WithoutACostmapEveryCandidateIsVisibleAndNoBackoffPoseIsTrusted) {
  Scene s;
  s.use_map = false;
  s.wall(1.5, 1.6, -1.0, 1.0);  // not given to the policy
  s.human(2, 3.0, 0.0, 0.0, 0.5);
  s.step();
  EXPECT_TRUE(s.assessment(2)->visible);
  EXPECT_TRUE(s.banded(2));
  s.remove(2);
  to_backoff(s);
  ASSERT_TRUE(s.decision.goal_override.has_value());  // waits where it stands
  EXPECT_LT(hanav::distance(*s.decision.goal_override, s.world.robot.pose), 1e-9);
  EXPECT_TRUE(s.reason_has("no costmap")) << s.decision.reason;
}

TEST(CohanModesBadInput, NoWorldOrANaNRobotIsRefusedWithAWrittenDecision) {
  Scene s;
  s.human(1, 2.0, 1.0, -0.5, 0.0);
  s.step();
  ASSERT_FALSE(s.decision.banded_humans.empty());
  s.input.world = nullptr;
  EXPECT_FALSE(s.policy.assess(s.input, s.decision));
  EXPECT_EQ(s.decision.mode, PlanningMode::kSingleBand);
  EXPECT_TRUE(s.decision.banded_humans.empty());
  EXPECT_TRUE(s.decision.predictors.empty());
  EXPECT_TRUE(s.decision.humans.empty());
  s.world.robot.pose.x = kNaN;
  EXPECT_FALSE(s.step());
  EXPECT_TRUE(s.decision.banded_humans.empty());
  ASSERT_EQ(s.decision.humans.size(), 1u);
  EXPECT_EQ(s.decision.humans[0].state, HumanState::kUnknown);
  EXPECT_FALSE(s.decision.reason.empty());
}

TEST(CohanModesBadInput, AClockThatGoesBackStartsANewEpisode) {
  Scene s;
  s.human_stops_in_front();
  ASSERT_GT(s.run_until(PlanningMode::kVelObs, 40), 0);
  s.cycle = 0;
  s.step();
  EXPECT_EQ(s.state(1), HumanState::kStatic);  // seen for the first time in this episode
  EXPECT_EQ(s.decision.mode, PlanningMode::kSingleBand);
}

}  // namespace
