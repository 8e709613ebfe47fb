// Unit tests of the `scripted` human model. Time steps are binary fractions (0.25 s, 0.125 s) so
// that the expected positions are exact sums.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "scripted_human.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

using hanav::HumanAgent;
using hanav::HumanTrack;
using hanav::HumanWorldView;
using hanav::Point2D;
using hanav::Pose2D;
using hanav::plugins::ScriptedHuman;
constexpr double kPi = std::numbers::pi;

struct Walker {
  explicit Walker(const HumanAgent& agent, bool loop = false) {
    const hanav::Status c =
        model.configure(hanav::testing::params_from_schema(ScriptedHuman::schema(), {{"loop", loop}}), host);
    EXPECT_TRUE(c) << c.message();
    const hanav::Status r = model.reset(agent, 1);
    EXPECT_TRUE(r) << r.message();
    self.id = agent.id;
    self.radius = agent.radius;
    self.pose = agent.start;
    time = agent.start_time;
  }
  // Steps `n` times by `dt`, starting at the current time.
  void run(int n, double dt) {
    for (int i = 0; i < n; ++i) {
      HumanWorldView world;
      world.time = time;
      EXPECT_TRUE(model.step(world, dt, self));
      time += dt;
    }
  }
  hanav::testing::FakeHost host;
  ScriptedHuman model;
  HumanTrack self;
  double time = 0.0;
};

HumanAgent l_route() {
  HumanAgent agent;
  agent.id = 5;
  agent.radius = 0.25;
  agent.start = {0.0, 0.0, 0.0};
  agent.waypoints = {{1.0, 0.0}, {1.0, 1.0}};
  agent.speed = 1.0;
  return agent;
}

TEST(ScriptedHuman, CornersWithoutOvershootWithinOneStep) {
  Walker w(l_route());
  w.run(3, 0.25);  // 0.75 m along x
  EXPECT_DOUBLE_EQ(w.self.pose.x, 0.75);
  EXPECT_DOUBLE_EQ(w.self.pose.y, 0.0);
  EXPECT_DOUBLE_EQ(w.self.pose.theta, 0.0);
  EXPECT_DOUBLE_EQ(w.self.velocity.vx, 1.0);
  EXPECT_DOUBLE_EQ(w.self.velocity.vy, 0.0);
  w.run(1, 0.5);  // passes the corner: 0.25 m to it, 0.25 m up the next segment
  EXPECT_DOUBLE_EQ(w.self.pose.x, 1.0);
  EXPECT_DOUBLE_EQ(w.self.pose.y, 0.25);
  EXPECT_DOUBLE_EQ(w.self.pose.theta, kPi / 2.0);
  EXPECT_NEAR(w.self.velocity.vx, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(w.self.velocity.vy, 1.0);
  EXPECT_DOUBLE_EQ(w.self.velocity.omega, (kPi / 2.0) / 0.5);
  EXPECT_FALSE(w.model.finished());
  EXPECT_EQ(w.self.id, 5);
  EXPECT_EQ(w.self.radius, 0.25);
}

TEST(ScriptedHuman, StopsExactlyAtTheLastWaypointAndFinishes) {
  Walker w(l_route());
  w.run(7, 0.25);  // 1.75 m of 2 m
  EXPECT_FALSE(w.model.finished());
  EXPECT_DOUBLE_EQ(w.self.pose.y, 0.75);
  w.run(1, 0.5);  // would reach 2.25 m: stops at the end
  EXPECT_TRUE(w.model.finished());
  EXPECT_DOUBLE_EQ(w.self.pose.x, 1.0);
  EXPECT_DOUBLE_EQ(w.self.pose.y, 1.0);
  EXPECT_DOUBLE_EQ(w.self.pose.theta, kPi / 2.0);  // last walking direction kept
  EXPECT_EQ(w.self.velocity.vx, 0.0);
  EXPECT_EQ(w.self.velocity.vy, 0.0);
  w.run(10, 0.25);
  EXPECT_DOUBLE_EQ(w.self.pose.x, 1.0);
  EXPECT_DOUBLE_EQ(w.self.pose.y, 1.0);
  EXPECT_DOUBLE_EQ(w.self.pose.theta, kPi / 2.0);
  EXPECT_EQ(w.self.velocity.omega, 0.0);
}

TEST(ScriptedHuman, GoalOnlyIsWalkedStraight) {
  HumanAgent agent;
  agent.start = {0.0, 0.0, 0.0};
  agent.goal = Pose2D{-3.0, 4.0, 0.0};  // 5 m away
  agent.speed = 1.25;
  Walker w(agent);
  w.run(2, 1.0);  // 2.5 m: half way
  EXPECT_DOUBLE_EQ(w.self.pose.x, -1.5);
  EXPECT_DOUBLE_EQ(w.self.pose.y, 2.0);
  EXPECT_DOUBLE_EQ(w.self.pose.theta, std::atan2(4.0, -3.0));
  EXPECT_DOUBLE_EQ(w.self.velocity.vx, -0.75);
  EXPECT_DOUBLE_EQ(w.self.velocity.vy, 1.0);
  w.run(3, 1.0);
  EXPECT_TRUE(w.model.finished());
  EXPECT_DOUBLE_EQ(w.self.pose.x, -3.0);
  EXPECT_DOUBLE_EQ(w.self.pose.y, 4.0);
}

TEST(ScriptedHuman, GoalAfterTheWaypointsIsTheLastTarget) {
  HumanAgent agent = l_route();
  agent.goal = Pose2D{0.0, 1.0, kPi};
  Walker w(agent);
  w.run(2, 1.0);  // at the last waypoint (1, 1): not finished, the goal is next
  EXPECT_FALSE(w.model.finished());
  EXPECT_DOUBLE_EQ(w.self.pose.x, 1.0);
  EXPECT_DOUBLE_EQ(w.self.pose.y, 1.0);
  w.run(1, 1.0);
  EXPECT_TRUE(w.model.finished());
  EXPECT_DOUBLE_EQ(w.self.pose.x, 0.0);
  EXPECT_DOUBLE_EQ(w.self.pose.y, 1.0);

  HumanAgent same = l_route();
  same.goal = Pose2D{1.0, 1.0, 0.0};  // equal to the last waypoint: not walked twice
  Walker v(same);
  v.run(2, 1.0);
  EXPECT_TRUE(v.model.finished());
}

TEST(ScriptedHuman, PausesStopItForTheirDurationAtAbsoluteTimes) {
  HumanAgent agent;
  agent.start = {0.0, 0.0, 0.0};
  agent.waypoints = {{10.0, 0.0}};
  agent.speed = 1.0;
  agent.pauses = {{1.0, 2.0}};  // stands during [1, 3)
  Walker w(agent);
  w.run(4, 0.25);  // t = 1: the pause begins
  EXPECT_DOUBLE_EQ(w.self.pose.x, 1.0);
  EXPECT_EQ(w.self.velocity.vx, 0.0);  // paused at the end of the step
  w.run(7, 0.25);                      // t = 2.75
  EXPECT_DOUBLE_EQ(w.self.pose.x, 1.0);
  EXPECT_EQ(w.self.velocity.vx, 0.0);
  w.run(1, 0.25);  // t = 3: the pause is over
  EXPECT_DOUBLE_EQ(w.self.pose.x, 1.0);
  EXPECT_DOUBLE_EQ(w.self.velocity.vx, 1.0);
  w.run(1, 0.25);
  EXPECT_DOUBLE_EQ(w.self.pose.x, 1.25);
}

TEST(ScriptedHuman, PauseInsideAStepCountsOnlyTheMovingPart) {
  HumanAgent agent;
  agent.start = {0.0, 0.0, 0.0};
  agent.start_time = 2.0;  // absolute times: steps run from t = 2
  agent.waypoints = {{10.0, 0.0}};
  agent.speed = 1.0;
  agent.pauses = {{2.125, 0.5}, {2.5, 0.375}, {0.5, 0.25}};  // merged: [2.125, 2.875); the last is before start
  Walker w(agent);
  w.run(1, 1.0);  // [2, 3]: moves 1 - 0.75 = 0.25 m
  EXPECT_DOUBLE_EQ(w.self.pose.x, 0.25);
  EXPECT_DOUBLE_EQ(w.self.velocity.vx, 1.0);
}

TEST(ScriptedHuman, LoopGoesRoundAgainAndNeverFinishes) {
  HumanAgent agent;
  agent.start = {0.0, 0.0, 0.0};
  agent.waypoints = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};  // a 4 m square
  agent.speed = 1.0;
  Walker w(agent, /*loop=*/true);
  w.run(18, 0.25);  // 4.5 m: once round and half a side
  EXPECT_FALSE(w.model.finished());
  EXPECT_DOUBLE_EQ(w.self.pose.x, 0.5);
  EXPECT_DOUBLE_EQ(w.self.pose.y, 0.0);
  w.run(1, 41.0);  // ten cycles and 1 m more in one step: (1, 0.5)
  EXPECT_NEAR(w.self.pose.x, 1.0, 1e-12);
  EXPECT_NEAR(w.self.pose.y, 0.5, 1e-12);
  EXPECT_NEAR(w.self.velocity.vy, 1.0, 1e-12);
  EXPECT_FALSE(w.model.finished());

  HumanAgent single;  // a closed route of no length cannot loop
  single.goal = Pose2D{1.0, 0.0, 0.0};
  Walker s(single, /*loop=*/true);
  s.run(1, 2.0);
  EXPECT_TRUE(s.model.finished());
}

TEST(ScriptedHuman, ResetStartsTheRouteAgain) {
  Walker w(l_route());
  w.run(1, 1.5);
  ASSERT_TRUE(w.model.reset(l_route(), 2));
  w.time = 0.0;
  w.run(1, 0.5);
  EXPECT_DOUBLE_EQ(w.self.pose.x, 0.5);
  EXPECT_DOUBLE_EQ(w.self.pose.y, 0.0);
}

hanav::Status reset_error(const HumanAgent& agent) {
  hanav::testing::FakeHost host;
  ScriptedHuman model;
  EXPECT_TRUE(model.configure(hanav::testing::params_from_schema(ScriptedHuman::schema()), host));
  return model.reset(agent, 1);
}

void expect_error(const hanav::Status& s, const std::string& fragment) {
  EXPECT_EQ(s.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find(fragment), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("human 9"), std::string::npos) << s.message();
}

TEST(ScriptedHuman, BadAgentsAreClearErrors) {
  HumanAgent nothing;
  nothing.id = 9;
  expect_error(reset_error(nothing), "neither waypoints nor a goal");

  HumanAgent slow = l_route();
  slow.id = 9;
  slow.speed = 0.0;
  expect_error(reset_error(slow), "speed > 0");

  HumanAgent bad_pause = l_route();
  bad_pause.id = 9;
  bad_pause.pauses = {{1.0, -2.0}};
  expect_error(reset_error(bad_pause), "pause 0");

  HumanAgent bad_point = l_route();
  bad_point.id = 9;
  bad_point.waypoints[1].y = std::nan("");
  expect_error(reset_error(bad_point), "waypoint 1");
}

TEST(ScriptedHuman, StepBeforeResetOrWithNegativeDtFails) {
  hanav::testing::FakeHost host;
  ScriptedHuman model;
  ASSERT_TRUE(model.configure(hanav::testing::params_from_schema(ScriptedHuman::schema()), host));
  HumanTrack self;
  EXPECT_FALSE(model.step(HumanWorldView{}, 0.1, self));
  ASSERT_TRUE(model.reset(l_route(), 1));
  EXPECT_FALSE(model.step(HumanWorldView{}, -0.1, self));
}

}  // namespace
