// Unit tests of the `static` human model.
#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include "static_human.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

using hanav::HumanAgent;
using hanav::HumanTrack;
using hanav::HumanWorldView;
using hanav::plugins::StaticHuman;

TEST(StaticHuman, StandsAtStartFacingItsYawWithZeroVelocity) {
  hanav::testing::FakeHost host;
  StaticHuman model;
  ASSERT_TRUE(model.configure(hanav::testing::params_from_schema(StaticHuman::schema()), host));
  HumanAgent agent;
  agent.id = 4;
  agent.start = {2.0, -1.5, 3.0 * std::numbers::pi / 2.0};  // normalised to -pi/2
  agent.goal = hanav::Pose2D{9.0, 9.0, 0.0};                // ignored
  agent.waypoints = {{5.0, 5.0}};                           // ignored
  ASSERT_TRUE(model.reset(agent, 7));

  HumanTrack self;
  self.id = 4;
  self.radius = 0.25;
  self.pose = agent.start;
  self.velocity = {0.3, 0.2, 0.1};  // whatever the caller left there is overwritten
  HumanWorldView world;
  for (int i = 0; i < 100; ++i) {
    world.time = 0.05 * i;
    ASSERT_TRUE(model.step(world, 0.05, self));
    EXPECT_DOUBLE_EQ(self.pose.x, 2.0);
    EXPECT_DOUBLE_EQ(self.pose.y, -1.5);
    EXPECT_NEAR(self.pose.theta, -std::numbers::pi / 2.0, 1e-12);
    EXPECT_EQ(self.velocity.vx, 0.0);
    EXPECT_EQ(self.velocity.vy, 0.0);
    EXPECT_EQ(self.velocity.omega, 0.0);
  }
  EXPECT_EQ(self.id, 4);
  EXPECT_EQ(self.radius, 0.25);
  EXPECT_TRUE(model.finished());
}

TEST(StaticHuman, RejectsNonFiniteStart) {
  hanav::testing::FakeHost host;
  StaticHuman model;
  ASSERT_TRUE(model.configure(hanav::testing::params_from_schema(StaticHuman::schema()), host));
  HumanAgent agent;
  agent.id = 3;
  agent.start.x = std::numeric_limits<double>::quiet_NaN();
  const hanav::Status s = model.reset(agent, 1);
  EXPECT_EQ(s.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("human 3"), std::string::npos) << s.message();
}

}  // namespace
