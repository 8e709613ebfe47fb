// `cohan_modes` in a closed loop (HOUSE_STYLE.md §11): a stand-in robot drives to the policy's goal
// (the override while set) and stops short of humans; a human coming the other way in a corridor
// stops in front of it and walks on only once the robot has made room. The policy must take the
// robot through DualBand, VelObs and Backoff and then to its goal.
#include <gtest/gtest.h>

#include <set>

#include "modes_fixture.hpp"

namespace {

using namespace cohan_modes_test;

constexpr double kRobotSpeed = 0.7;  // m/s: 0.07 m per cycle, above CoHAN's 0.06 m progress step
constexpr double kClearance = 1.0;   // m: the stand-in planner does not come closer to a human

// One step of the stand-in robot towards `target`, unless that brings it within kClearance of a human.
void drive(hanav::WorldSnapshot& world, const hanav::Pose2D& target) {
  hanav::Pose2D& r = world.robot.pose;
  const double d = hanav::distance(r, target);
  const double step = std::min(d, kRobotSpeed * kDt);
  if (step <= 0.0) return;
  const hanav::Pose2D next{r.x + step * (target.x - r.x) / d, r.y + step * (target.y - r.y) / d, r.theta};
  for (const hanav::HumanTrack& h : world.humans)
    if (hanav::distance(next, h.pose) < kClearance && hanav::distance(next, h.pose) < hanav::distance(r, h.pose))
      return;
  r = next;
}

TEST(CohanModesClosedLoop, ABlockedRobotBacksOffLetsTheHumanPassAndReachesItsGoal) {
  Scene s;
  s.world.goal = hanav::Pose2D{6.0, 0.0, 0.0};
  s.human(1, 4.0, 0.0, -0.7, 0.0);
  std::set<PlanningMode> visited;
  bool human_passing = false;
  bool reached = false;
  bool reported_in_backoff = false;
  for (int k = 0; k < 600 && !reached; ++k) {
    ASSERT_TRUE(s.step()) << s.status.message();
    visited.insert(s.decision.mode);
    if (s.decision.mode == PlanningMode::kBackoff && s.decision.goal_reached_reportable) reported_in_backoff = true;
    const hanav::Pose2D target = s.decision.goal_override.value_or(*s.world.goal);
    drive(s.world, target);
    // The human stops 1.2 m from the robot and walks on once the robot stands at its backoff pose.
    hanav::HumanTrack& h = *s.find(1);
    const double gap = hanav::distance(h.pose, s.world.robot.pose);
    if (!human_passing && s.decision.goal_override && hanav::distance(s.world.robot.pose, target) < 1e-9)
      human_passing = true;
    h.velocity.vx = (human_passing || gap > 1.2) ? -0.7 : 0.0;
    reached = s.decision.mode != PlanningMode::kBackoff && s.decision.goal_reached_reportable &&
              hanav::distance(s.world.robot.pose, *s.world.goal) < 0.05;
  }
  EXPECT_TRUE(reached) << "robot at (" << s.world.robot.pose.x << ", " << s.world.robot.pose.y << "), "
                       << s.decision.reason;
  EXPECT_TRUE(visited.count(PlanningMode::kDualBand));
  EXPECT_TRUE(visited.count(PlanningMode::kVelObs));
  EXPECT_TRUE(visited.count(PlanningMode::kBackoff));
  EXPECT_TRUE(human_passing);
  EXPECT_FALSE(reported_in_backoff);
  EXPECT_LT(s.world.time, 40.0);
}

}  // namespace
