// `cohan_modes`: human states (§3.2 steps 1–2), candidates and visibility (§3.2 steps 3–5), the
// bands (§3.3 B5).
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include <cstdint>

#include "modes_fixture.hpp"

namespace {

using namespace cohan_modes_test;

TEST(CohanModesStates, AHumanFirstSeenStandingIsStaticAndGetsNoBand) {
  Scene s;
  s.human(1, 2.0, 0.0);
  s.step();
  EXPECT_EQ(s.state(1), HumanState::kStatic);
  EXPECT_EQ(s.decision.mode, PlanningMode::kSingleBand);
  EXPECT_TRUE(s.decision.banded_humans.empty());
  EXPECT_TRUE(s.reason_has("static")) << s.decision.reason;
}

TEST(CohanModesStates, AWalkingHumanIsMovingAndStoppedOnceItStands) {
  Scene s;
  s.human(1, 3.0, 1.0, 0.0, -0.5);
  s.step();
  EXPECT_EQ(s.state(1), HumanState::kMoving);  // first sight, moving
  s.steps(9);
  EXPECT_EQ(s.state(1), HumanState::kMoving);
  s.walk(1, 0.0, 0.0);
  s.steps(3);  // the 5-sample mean is still above 0.1 m/s
  EXPECT_EQ(s.state(1), HumanState::kMoving);
  s.step();
  EXPECT_EQ(s.state(1), HumanState::kStopped);
  s.steps(30);
  EXPECT_EQ(s.state(1), HumanState::kStopped);  // stays STOPPED (not STATIC) while it stands
  EXPECT_TRUE(s.banded(1));                     // a stopped human keeps its band
  s.walk(1, 0.8, 0.0);
  s.step();
  EXPECT_EQ(s.state(1), HumanState::kMoving);  // one fast sample lifts the mean again
}

TEST(CohanModesStates, TrackerNoiseOnAStandingHumanIsNotMotionButCoHANsThresholdSeesMotion) {
  for (const double moving_speed : {0.1, 1e-4}) {
    Scene s({{"moving_speed", moving_speed}});
    s.human(1, 2.0, 0.0);
    bool ever_moving = false;
    for (int k = 0; k < 50; ++k) {
      const double sign = k % 2 == 0 ? 1.0 : -1.0;  // ±0.06, ±0.04 m/s: 0.072 m/s of jitter
      s.walk(1, 0.06 * sign, -0.04 * sign);
      s.step();
      ever_moving = ever_moving || s.state(1) == HumanState::kMoving;
    }
    EXPECT_EQ(ever_moving, moving_speed < 0.01) << "moving_speed " << moving_speed;
  }
}

TEST(CohanModesStates, RepeatedObservationsDoNotCount) {
  Scene s;
  s.human(1, 3.0, 0.0, -0.5, 0.0);
  s.step();
  s.walk(1, 0.0, 0.0);
  s.find(1)->stamp = 0.0;  // the tracker repeats its last message (same stamp)
  s.world.time = 0.1;
  s.input.world = &s.world;
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(s.policy.assess(s.input, s.decision));
  EXPECT_EQ(s.state(1), HumanState::kMoving);
}

TEST(CohanModesCandidates, InFrontIsAlongTheGlobalPathByDefaultAndAlongTheHeadingWithHeading) {
  // The robot faces away (-x) from a walking human 3 m along its global path (+x): a holonomic
  // robot's heading need not point where it goes.
  const hanav::Path path{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, {8.0, 0.0, 0.0}};
  for (const bool along_path : {true, false}) {
    Scene s({{"front_reference", std::string(along_path ? "path" : "heading")}});
    s.world.robot.pose = {0.0, 0.0, std::numbers::pi};
    s.input.global_path = &path;
    s.human(1, 3.0, 0.0, -0.5, 0.0);
    s.steps(3);
    EXPECT_EQ(s.decision.mode, along_path ? PlanningMode::kDualBand : PlanningMode::kSingleBand) << s.decision.reason;
    EXPECT_EQ(s.banded(1), along_path);
  }
}

TEST(CohanModesVisibility, AHumanBehindAWallIsACandidateButNotVisibleNorBanded) {
  Scene s;
  s.wall(1.5, 1.6, -1.0, 0.3);
  s.human(1, 3.0, 0.0, 0.0, 0.5);  // behind the wall
  s.human(2, 3.0, 2.0, 0.0, 0.5);  // in sight
  s.step();
  ASSERT_NE(s.assessment(1), nullptr);
  EXPECT_TRUE(s.assessment(1)->candidate);
  EXPECT_FALSE(s.assessment(1)->visible);
  EXPECT_TRUE(s.assessment(2)->visible);
  EXPECT_FALSE(s.banded(1));
  EXPECT_TRUE(s.banded(2));
  EXPECT_EQ(s.decision.mode, PlanningMode::kDualBand);
}

TEST(CohanModesVisibility, OffTheMapAHumanIsVisibleUnlessTheInMapPartIsBlocked) {
  Scene s;
  s.human(1, 7.0, 0.0, -0.5, 0.0);  // the map ends at x = 5
  s.human(2, 7.0, 3.0, -0.5, 0.0);
  s.wall(4.0, 4.1, 1.2, 2.5);  // on the way to human 2, inside the map
  s.step();
  EXPECT_TRUE(s.assessment(1)->visible);
  EXPECT_FALSE(s.assessment(2)->visible);
  EXPECT_TRUE(s.assessment(2)->candidate);
}

TEST(CohanModesBands, TheTwoNearestVisibleMovingHumansGetTheBehindRobotPredictor) {
  Scene s;
  s.human(3, 4.0, 0.5, -0.5, 0.0);
  s.human(1, 2.0, 1.0, -0.5, 0.0);
  s.human(2, 3.0, -1.0, -0.5, 0.0);
  s.human(4, -2.0, 0.0, 0.5, 0.0);   // behind the robot
  s.human(5, 11.0, 0.0, -0.5, 0.0);  // beyond the planning radius
  s.step();
  EXPECT_EQ(s.decision.mode, PlanningMode::kDualBand);
  ASSERT_EQ(s.decision.banded_humans, (std::vector<int>{1, 2}));
  EXPECT_EQ(s.predictor(1), "behind");
  EXPECT_EQ(s.predictor(2), "behind");
  EXPECT_EQ(s.decision.reason, "DualBand: humans 1, 2 visible within 10 m");
  EXPECT_FALSE(s.assessment(4)->candidate);
  EXPECT_FALSE(s.assessment(5)->candidate);
  EXPECT_TRUE(s.decision.goal_reached_reportable);
  EXPECT_FALSE(s.decision.goal_override.has_value());
}

TEST(CohanModesBands, AStaticHumanTakesOneOfTheTwoSlotsAsInCoHAN) {
  Scene s;
  s.human(1, 1.5, 0.0);  // static, nearest
  s.human(2, 2.5, 1.0, -0.5, 0.0);
  s.human(3, 3.5, -1.0, -0.5, 0.0);  // third visible: no slot
  s.step();
  EXPECT_EQ(s.decision.banded_humans, (std::vector<int>{2}));
}

TEST(CohanModesBands, SingleBandWithoutHumansAndMaxBandsIsAParameter) {
  Scene s;
  s.step();
  EXPECT_EQ(s.decision.mode, PlanningMode::kSingleBand);
  EXPECT_EQ(s.decision.reason, "SingleBand: no human within 10 m in front");
  Scene one({{"max_bands", std::int64_t{1}}});
  one.human(1, 2.0, 1.0, -0.5, 0.0);
  one.human(2, 3.0, -1.0, -0.5, 0.0);
  one.step();
  EXPECT_EQ(one.decision.banded_humans, (std::vector<int>{1}));
}

TEST(CohanModesAssessment, OneEntryPerTrackedHumanInWorldOrder) {
  Scene s;
  s.human(7, -2.0, 0.0);
  s.human(3, 2.0, 0.0, 0.0, 0.5);
  s.human(5, 20.0, 0.0);
  s.step();
  ASSERT_EQ(s.decision.humans.size(), 3u);
  EXPECT_EQ(s.decision.humans[0].human_id, 7);
  EXPECT_EQ(s.decision.humans[1].human_id, 3);
  EXPECT_EQ(s.decision.humans[2].human_id, 5);
  EXPECT_EQ(s.decision.humans[1].state, HumanState::kMoving);
  EXPECT_TRUE(s.decision.humans[1].candidate && s.decision.humans[1].visible);
}

}  // namespace
