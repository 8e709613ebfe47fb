// `dds_goal`: a PoseStamped on rt/goal_pose becomes the world's goal (yaw from the quaternion) and
// stays until the next; goals in another frame, with a NaN position or a zero quaternion are
// refused and counted, the goal staying the last valid one; before any goal the world's is kept;
// goals stamped in the future or the far past are refused, stamped now or unstamped (zero) used.
// Loopback only, domains 111-112 and 124 (tests/README.md).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "dds_goal_source.hpp"
#include "hanav/dds/ros_conversions.hpp"
#include "testing/dds_wait.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

namespace hd = hanav::dds;
using hanav::plugins::DdsGoalSource;

geometry_msgs_msg_dds__PoseStamped_ goal(char* frame, double x, double y, double yaw) {
  geometry_msgs_msg_dds__PoseStamped_ g{};
  g.header_.frame_id_ = frame;
  g.pose_.position_ = {x, y, 0.0};
  g.pose_.orientation_ = {0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)};
  return g;
}

TEST(DdsGoal, AGoalPoseBecomesTheGoalAndBadOnesAreRefused) {
  hanav::testing::FakeHost host;
  DdsGoalSource source;
  ASSERT_TRUE(source.configure(hanav::testing::params_from_schema(DdsGoalSource::schema(), {{"domain", std::int64_t{111}}}), host));
  hd::Participant rviz;
  ASSERT_TRUE(rviz.open(111));
  hd::Writer<geometry_msgs_msg_dds__PoseStamped_> writer;
  ASSERT_TRUE(writer.open(rviz, "rt/goal_pose"));
  ASSERT_TRUE(hanav::testing::within_5s([&] { return writer.matched_readers() > 0; }));

  hanav::WorldSnapshot world;
  world.goal = hanav::Pose2D{1.0, 1.0, 0.0};  // the scenario's
  EXPECT_TRUE(source.poll(0.0, world));
  ASSERT_TRUE(world.goal);
  EXPECT_EQ(world.goal->x, 1.0) << "no goal received yet: the world's stays";

  char map[] = "map", odom[] = "odom";
  auto scaled = goal(map, 4.0, -2.0, 1.0);  // a quaternion of length 2: the same yaw
  scaled.pose_.orientation_ = {0.0, 0.0, 2.0 * std::sin(0.5), 2.0 * std::cos(0.5)};
  ASSERT_TRUE(writer.write(scaled));
  ASSERT_TRUE(hanav::testing::within_5s([&] { return source.poll(0.1, world) && source.accepted() == 1; }));
  ASSERT_TRUE(world.goal);
  EXPECT_EQ(world.goal->x, 4.0);
  EXPECT_EQ(world.goal->y, -2.0);
  EXPECT_NEAR(world.goal->theta, 1.0, 1e-12);

  ASSERT_TRUE(writer.write(goal(odom, 9.0, 9.0, 0.0)));
  auto nan_goal = goal(map, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  ASSERT_TRUE(writer.write(nan_goal));
  auto zero_q = goal(map, 3.0, 3.0, 0.0);
  zero_q.pose_.orientation_ = {0.0, 0.0, 0.0, 0.0};
  ASSERT_TRUE(writer.write(zero_q));
  hanav::Status last;
  ASSERT_TRUE(hanav::testing::within_5s([&] {
    const hanav::Status s = source.poll(0.2, world);
    if (!s) last = s;
    return source.rejected() == 3;
  }));
  EXPECT_EQ(last.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_NE(last.message().find("refused"), std::string::npos) << last.message();
  EXPECT_NE(last.message().find("(3 in all)"), std::string::npos) << last.message();
  EXPECT_EQ(world.goal->x, 4.0) << "the last valid goal holds";
  EXPECT_EQ(source.accepted(), 1);
  EXPECT_TRUE(source.poll(10.0, world)) << "a goal does not go stale";
  EXPECT_EQ(world.goal->x, 4.0);
}

TEST(DdsGoal, GoalsStampedInTheFutureOrFarPastAreRefused) {
  hanav::testing::FakeHost host;
  DdsGoalSource source;
  ASSERT_TRUE(source.configure(
      hanav::testing::params_from_schema(DdsGoalSource::schema(), {{"domain", std::int64_t{124}}, {"max_age_s", 30.0}}), host));
  hd::Participant rviz;
  ASSERT_TRUE(rviz.open(124));
  hd::Writer<geometry_msgs_msg_dds__PoseStamped_> writer;
  ASSERT_TRUE(writer.open(rviz, "rt/goal_pose"));
  ASSERT_TRUE(hanav::testing::within_5s([&] { return writer.matched_readers() > 0; }));
  const double now = hanav::dds::wall_seconds();
  char map[] = "map";
  const auto stamped = [&](double x, double stamp) {
    auto g = goal(map, x, 0.0, 0.0);
    g.header_.stamp_ = hd::to_time(stamp);
    return g;
  };
  hanav::WorldSnapshot world;
  std::string why;
  const auto poll_until = [&](auto done) {
    return hanav::testing::within_5s([&] {
      const hanav::Status s = source.poll(0.0, world);
      if (!s) why = s.message();  // the poll that refused
      return done();
    });
  };
  ASSERT_TRUE(writer.write(stamped(1.0, now + 60.0)));  // a minute ahead (max_future_s 0.5)
  ASSERT_TRUE(poll_until([&] { return source.rejected() == 1; }));
  EXPECT_NE(why.find("future"), std::string::npos) << why;
  EXPECT_FALSE(world.goal) << "a refused goal is not used";
  ASSERT_TRUE(writer.write(stamped(2.0, now - 60.0)));  // a minute old (max_age_s 30)
  ASSERT_TRUE(poll_until([&] { return source.rejected() == 2; }));
  EXPECT_NE(why.find("far past"), std::string::npos) << why;
  EXPECT_FALSE(world.goal);
  ASSERT_TRUE(writer.write(stamped(3.0, now - 20.0)));  // within max_age_s
  ASSERT_TRUE(poll_until([&] { return source.accepted() == 1; }));
  ASSERT_TRUE(world.goal);
  EXPECT_EQ(world.goal->x, 3.0);
  ASSERT_TRUE(writer.write(stamped(4.0, 0.0)));  // unstamped, as a script may send it
  ASSERT_TRUE(poll_until([&] { return source.accepted() == 2; }));
  EXPECT_EQ(world.goal->x, 4.0);
}

TEST(DdsGoal, BadParametersAndPollBeforeConfigure) {
  hanav::testing::FakeHost host;
  DdsGoalSource unconfigured;
  hanav::WorldSnapshot world;
  EXPECT_EQ(unconfigured.poll(0.0, world).code(), hanav::StatusCode::kFailedPrecondition);
  DdsGoalSource bad;
  const hanav::Status s =
      bad.configure(hanav::testing::params_from_schema(DdsGoalSource::schema(), {{"domain", std::int64_t{112}}, {"topic", std::string("")}}), host);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("topic ''"), std::string::npos) << s.message();
}

}  // namespace
