// Unit tests of the `ideal` human model. Times and lengths are binary fractions so that expected
// positions are exact.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "ideal_human.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

using hanav::HumanAgent;
using hanav::HumanPrediction;
using hanav::HumanTrack;
using hanav::HumanWorldView;
using hanav::Pose2D;
using hanav::TimedPath;
using hanav::TimedPose;
using hanav::plugins::IdealHuman;
constexpr double kPi = std::numbers::pi;

TimedPose at(double x, double y, double t) {
  TimedPose p;
  p.pose = {x, y, 0.0};
  p.t = t;
  return p;
}

// 1 m/s along x for 2 s, then 2 m/s up for 1 s.
TimedPath corner_path() { return {at(0, 0, 0), at(1, 0, 1), at(2, 0, 2), at(2, 2, 3)}; }

struct Human {
  explicit Human(const HumanAgent& agent, double goal_tolerance = 0.2) {
    const hanav::Status c = model.configure(
        hanav::testing::params_from_schema(IdealHuman::schema(), {{"goal_tolerance", goal_tolerance}}), host);
    EXPECT_TRUE(c) << c.message();
    const hanav::Status r = model.reset(agent, 1);
    EXPECT_TRUE(r) << r.message();
    self.id = agent.id;
    self.pose = agent.start;
  }
  void step(double dt) {
    HumanWorldView world;
    world.planner_predictions = predictions;
    EXPECT_TRUE(model.step(world, dt, self));
  }
  hanav::testing::FakeHost host;
  IdealHuman model;
  HumanTrack self;
  std::vector<HumanPrediction> predictions;
};

HumanAgent agent_at(double x, double y, int id = 7) {
  HumanAgent agent;
  agent.id = id;
  agent.start = {x, y, 0.0};
  return agent;
}

TEST(IdealHuman, MovesFromTheNearestPointAtThePredictedSpeed) {
  Human h(agent_at(0.5, 0.125));  // off the path: nearest point (0.5, 0), time 0.5
  h.predictions = {{3, {at(9, 9, 0), at(9, 8, 1)}}, {7, corner_path()}};  // someone else's first
  h.step(0.25);
  EXPECT_DOUBLE_EQ(h.self.pose.x, 0.75);
  EXPECT_DOUBLE_EQ(h.self.pose.y, 0.0);
  EXPECT_DOUBLE_EQ(h.self.pose.theta, 0.0);
  EXPECT_DOUBLE_EQ(h.self.velocity.vx, 1.0);
  EXPECT_DOUBLE_EQ(h.self.velocity.vy, 0.0);
  EXPECT_EQ(h.self.id, 7);
}

TEST(IdealHuman, CrossesIntoTheNextSegmentAtItsSpeed) {
  Human h(agent_at(1.75, 0.0));
  h.predictions = {{7, corner_path()}};
  h.step(0.5);  // time 1.75 -> 2.25: a quarter up the 2 m/s segment
  EXPECT_DOUBLE_EQ(h.self.pose.x, 2.0);
  EXPECT_DOUBLE_EQ(h.self.pose.y, 0.5);
  EXPECT_DOUBLE_EQ(h.self.pose.theta, kPi / 2.0);
  EXPECT_DOUBLE_EQ(h.self.velocity.vx, 0.0);
  EXPECT_DOUBLE_EQ(h.self.velocity.vy, 2.0);
  EXPECT_DOUBLE_EQ(h.self.velocity.omega, (kPi / 2.0) / 0.5);
  h.step(0.25);  // the prediction is re-read every step: now at time 2.25 -> 2.5
  EXPECT_DOUBLE_EQ(h.self.pose.y, 1.0);
}

TEST(IdealHuman, StandsAtTheEndOfThePrediction) {
  Human h(agent_at(2.0, 1.5));
  h.predictions = {{7, corner_path()}};
  h.step(1.0);
  EXPECT_DOUBLE_EQ(h.self.pose.x, 2.0);
  EXPECT_DOUBLE_EQ(h.self.pose.y, 2.0);
  EXPECT_DOUBLE_EQ(h.self.pose.theta, kPi / 2.0);
  EXPECT_EQ(h.self.velocity.vx, 0.0);
  EXPECT_EQ(h.self.velocity.vy, 0.0);
  EXPECT_FALSE(h.model.finished());  // no goal
}

TEST(IdealHuman, UsesOnlyThePrefixWithIncreasingTimes) {
  Human h(agent_at(0.0, 0.0));
  h.predictions = {{7, {at(0, 0, 0), at(1, 0, 1), at(5, 5, 1), at(6, 6, 2)}}};
  h.step(3.0);
  EXPECT_DOUBLE_EQ(h.self.pose.x, 1.0);
  EXPECT_DOUBLE_EQ(h.self.pose.y, 0.0);
}

TEST(IdealHuman, APredictionOfOnePoseMeansStay) {
  HumanAgent agent = agent_at(0.0, 0.0);
  agent.goal = Pose2D{4.0, 0.0, 0.0};
  Human h(agent);
  h.predictions = {{7, {at(3, 3, 0)}}};
  h.step(0.5);
  EXPECT_DOUBLE_EQ(h.self.pose.x, 0.0);
  EXPECT_DOUBLE_EQ(h.self.pose.y, 0.0);
  EXPECT_EQ(h.self.velocity.vx, 0.0);
}

TEST(IdealHuman, WithoutPredictionWalksToItsGoalAndFinishesWithinTolerance) {
  HumanAgent agent = agent_at(0.0, 0.0);
  agent.goal = Pose2D{0.0, -1.0, 0.0};
  agent.speed = 1.0;
  Human h(agent, /*goal_tolerance=*/0.3);
  h.predictions = {{2, corner_path()}};  // someone else's
  h.step(0.25);
  EXPECT_DOUBLE_EQ(h.self.pose.y, -0.25);
  EXPECT_DOUBLE_EQ(h.self.pose.theta, -kPi / 2.0);
  EXPECT_DOUBLE_EQ(h.self.velocity.vy, -1.0);
  h.step(0.25);
  EXPECT_FALSE(h.model.finished());  // 0.5 m away
  h.step(0.25);
  EXPECT_TRUE(h.model.finished());  // 0.25 m <= 0.3 m
  EXPECT_EQ(h.self.velocity.vy, 0.0);
  h.predictions = {{7, {at(0, -0.75, 0), at(5, -0.75, 1)}}};
  h.step(0.25);  // finished: stays even when a prediction says otherwise
  EXPECT_DOUBLE_EQ(h.self.pose.x, 0.0);
  EXPECT_DOUBLE_EQ(h.self.pose.y, -0.75);
}

TEST(IdealHuman, GoalWalkArrivesExactly) {
  HumanAgent agent = agent_at(0.0, 0.0);
  agent.goal = Pose2D{1.0, 0.0, 0.0};
  agent.speed = 1.0;
  Human h(agent, /*goal_tolerance=*/0.0);
  h.step(0.75);
  EXPECT_FALSE(h.model.finished());
  h.step(0.75);  // would pass the goal: stops on it
  EXPECT_TRUE(h.model.finished());
  EXPECT_DOUBLE_EQ(h.self.pose.x, 1.0);
  EXPECT_EQ(h.self.velocity.vx, 0.0);
}

TEST(IdealHuman, NoGoalAndNoPredictionStands) {
  HumanAgent agent = agent_at(1.0, 2.0);
  agent.start.theta = 1.0;
  Human h(agent);
  for (int i = 0; i < 5; ++i) h.step(0.1);
  EXPECT_DOUBLE_EQ(h.self.pose.x, 1.0);
  EXPECT_DOUBLE_EQ(h.self.pose.y, 2.0);
  EXPECT_DOUBLE_EQ(h.self.pose.theta, 1.0);
  EXPECT_FALSE(h.model.finished());
}

TEST(IdealHuman, BadAgentsAreClearErrors) {
  hanav::testing::FakeHost host;
  IdealHuman model;
  EXPECT_EQ(model.reset(agent_at(0, 0), 1).code(), hanav::StatusCode::kFailedPrecondition);
  ASSERT_TRUE(model.configure(hanav::testing::params_from_schema(IdealHuman::schema()), host));
  HumanAgent slow = agent_at(0.0, 0.0, 12);
  slow.goal = Pose2D{1.0, 0.0, 0.0};
  slow.speed = -1.0;
  const hanav::Status s = model.reset(slow, 1);
  EXPECT_EQ(s.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("human 12"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("speed > 0"), std::string::npos) << s.message();
  HumanTrack self;
  EXPECT_FALSE(model.step(HumanWorldView{}, 0.1, self));  // never reset successfully
}

}  // namespace
