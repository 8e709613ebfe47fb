// `dds_odometry`: Odometry on rt/odom becomes the world's robot: the pose composed with the odometry
// frame's origin in the map frame, the body-frame twist copied as it is, stamped with the host time
// of the poll that received it; samples in another frame, with a NaN position, a zero quaternion, a
// NaN or too fast velocity are refused and counted, the previous state holding; no valid sample for
// stale_after_s (or none yet) leaves the caller's robot and gives kDeadlineExceeded; stamps from the
// future or the far past and a second publisher are refused, and a silent first one is replaced.
// Loopback only, domains 118-119 and 123 (tests/README.md).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "dds_odometry_source.hpp"
#include "hanav/dds/ros_conversions.hpp"
#include "testing/dds_wait.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

namespace hd = hanav::dds;
using hanav::plugins::DdsOdometrySource;
constexpr double kPi = std::numbers::pi;

nav_msgs_msg_dds__Odometry_ odometry(char* frame, double x, double y, double yaw, double vx, double vy, double omega) {
  nav_msgs_msg_dds__Odometry_ o{};
  o.header_.frame_id_ = frame;
  static char base[] = "base_link";
  o.child_frame_id_ = base;
  o.pose_.pose_.position_ = {x, y, 0.0};
  o.pose_.pose_.orientation_ = {0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)};
  o.twist_.twist_.linear_ = {vx, vy, 0.0};
  o.twist_.twist_.angular_ = {0.0, 0.0, omega};
  return o;
}

// What the caller (the driver, in a run) put in the world before the source's poll.
hanav::RobotState callers_robot() {
  hanav::RobotState r;
  r.pose = {-7.0, -8.0, 0.3};
  r.velocity = {0.01, 0.02, 0.03};
  r.stamp = -1.0;
  return r;
}

void expect_callers_robot(const hanav::RobotState& r) {
  const hanav::RobotState c = callers_robot();
  EXPECT_EQ(r.pose.x, c.pose.x);
  EXPECT_EQ(r.pose.y, c.pose.y);
  EXPECT_EQ(r.pose.theta, c.pose.theta);
  EXPECT_EQ(r.velocity.vx, c.velocity.vx);
  EXPECT_EQ(r.velocity.vy, c.velocity.vy);
  EXPECT_EQ(r.velocity.omega, c.velocity.omega);
  EXPECT_EQ(r.stamp, c.stamp);
}

TEST(DdsOdometry, OdometryBecomesTheRobotInTheMapFrameAndBadSamplesAreRefused) {
  hanav::testing::FakeHost host;
  DdsOdometrySource source;
  ASSERT_TRUE(source.configure(hanav::testing::params_from_schema(DdsOdometrySource::schema(),
                                                                  {{"domain", std::int64_t{118}},
                                                                   {"origin_x", 1.0},
                                                                   {"origin_y", 2.0},
                                                                   {"origin_yaw", kPi / 2.0},
                                                                   {"max_speed", 2.0},
                                                                   {"max_turn_rate", 3.0}}),
                               host));
  hd::Participant base;
  ASSERT_TRUE(base.open(118));
  hd::Writer<nav_msgs_msg_dds__Odometry_> writer;
  ASSERT_TRUE(writer.open(base, "rt/odom"));
  ASSERT_TRUE(hanav::testing::within_5s([&] { return writer.matched_readers() > 0; }));

  hanav::WorldSnapshot world;
  world.robot = callers_robot();
  const hanav::Status none = source.poll(0.0, world);
  EXPECT_EQ(none.code(), hanav::StatusCode::kDeadlineExceeded);
  EXPECT_EQ(none.message(), "test.instance: no odometry yet");
  expect_callers_robot(world.robot);

  // odom (1, 0, 0) with origin (1, 2, pi/2) is map (1, 3, pi/2); the body twist is not rotated.
  char odom[] = "odom", map[] = "map";
  ASSERT_TRUE(writer.write(odometry(odom, 1.0, 0.0, 0.0, 0.4, 0.1, 0.2)));
  hanav::Status status;
  ASSERT_TRUE(hanav::testing::within_5s([&] {
    world.robot = callers_robot();
    status = source.poll(1.0, world);
    return source.accepted() == 1;
  }));
  EXPECT_TRUE(status) << status.message();
  EXPECT_NEAR(world.robot.pose.x, 1.0, 1e-12);
  EXPECT_NEAR(world.robot.pose.y, 3.0, 1e-12);
  EXPECT_NEAR(world.robot.pose.theta, kPi / 2.0, 1e-12);
  EXPECT_EQ(world.robot.velocity.vx, 0.4);
  EXPECT_EQ(world.robot.velocity.vy, 0.1);
  EXPECT_EQ(world.robot.velocity.omega, 0.2);
  EXPECT_EQ(world.robot.stamp, 1.0) << "the host time of the poll that received it";

  // Refused and counted; the state stays the last valid one (received at 1.0).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(writer.write(odometry(map, 5.0, 5.0, 0.0, 0.0, 0.0, 0.0)));
  ASSERT_TRUE(writer.write(odometry(odom, nan, 0.0, 0.0, 0.0, 0.0, 0.0)));
  auto zero_q = odometry(odom, 5.0, 5.0, 0.0, 0.0, 0.0, 0.0);
  zero_q.pose_.pose_.orientation_ = {0.0, 0.0, 0.0, 0.0};
  ASSERT_TRUE(writer.write(zero_q));
  ASSERT_TRUE(writer.write(odometry(odom, 5.0, 5.0, 0.0, 0.0, nan, 0.0)));
  ASSERT_TRUE(writer.write(odometry(odom, 5.0, 5.0, 0.0, 0.0, 0.0, 3.5)));
  ASSERT_TRUE(writer.write(odometry(odom, 5.0, 5.0, 0.0, 1.5, 1.5, 0.0)));  // 2.12 m/s > 2
  ASSERT_TRUE(writer.write(odometry(odom, 5.0, 5.0, 0.0, 1e6, 0.0, 0.0)));
  hanav::Status last;
  ASSERT_TRUE(hanav::testing::within_5s([&] {
    world.robot = callers_robot();
    const hanav::Status s = source.poll(1.1, world);
    if (!s) last = s;
    return source.rejected() == 7;
  }));
  EXPECT_EQ(last.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_EQ(last.message().rfind("test.instance: refused ", 0), 0u) << last.message();
  EXPECT_NE(last.message().find("a speed above the limit"), std::string::npos) << last.message();
  EXPECT_NE(last.message().find("(7 in all)"), std::string::npos) << "the run's count: " << last.message();
  EXPECT_EQ(source.accepted(), 1);
  EXPECT_NEAR(world.robot.pose.x, 1.0, 1e-12) << "the last valid state, not a refused one";
  EXPECT_NEAR(world.robot.pose.y, 3.0, 1e-12);
  EXPECT_EQ(world.robot.velocity.vx, 0.4);
  EXPECT_EQ(world.robot.stamp, 1.0);

  // Kept until stale_after_s (0.5 s) of host time has passed, then the caller's robot stays.
  world.robot = callers_robot();
  EXPECT_TRUE(source.poll(1.45, world));
  EXPECT_NEAR(world.robot.pose.y, 3.0, 1e-12);
  EXPECT_EQ(world.robot.stamp, 1.0);
  world.robot = callers_robot();
  const hanav::Status stale = source.poll(1.8, world);
  EXPECT_EQ(stale.code(), hanav::StatusCode::kDeadlineExceeded);
  EXPECT_EQ(stale.message(), "test.instance: stale odometry (last 0.8 s ago)");
  expect_callers_robot(world.robot);
  EXPECT_EQ(source.poll(0.5, world).code(), hanav::StatusCode::kDeadlineExceeded) << "a clock going back is no fresher";
  expect_callers_robot(world.robot);

  // A fresh sample with a heading (a quaternion of length 2): odom (0, 1, 0.5) is map (0, 2, pi/2 + 0.5).
  auto turned = odometry(odom, 0.0, 1.0, 0.0, -0.3, 0.0, -0.5);
  turned.pose_.pose_.orientation_ = {0.0, 0.0, 2.0 * std::sin(0.25), 2.0 * std::cos(0.25)};
  ASSERT_TRUE(writer.write(turned));
  ASSERT_TRUE(hanav::testing::within_5s([&] {
    world.robot = callers_robot();
    status = source.poll(2.0, world);
    return source.accepted() == 2;
  }));
  EXPECT_TRUE(status) << status.message();
  EXPECT_NEAR(world.robot.pose.x, 0.0, 1e-12);
  EXPECT_NEAR(world.robot.pose.y, 2.0, 1e-12);
  EXPECT_NEAR(world.robot.pose.theta, kPi / 2.0 + 0.5, 1e-12);
  EXPECT_EQ(world.robot.velocity.vx, -0.3);
  EXPECT_EQ(world.robot.velocity.omega, -0.5);
  EXPECT_EQ(world.robot.stamp, 2.0);

  // A refused sample among valid ones: the last valid one is used, the poll says what was refused.
  ASSERT_TRUE(writer.write(odometry(odom, 2.0, 0.0, 0.0, 0.0, 0.0, 0.0)));
  ASSERT_TRUE(writer.write(odometry(map, 9.0, 9.0, 0.0, 0.0, 0.0, 0.0)));
  ASSERT_TRUE(writer.write(odometry(odom, 3.0, 0.0, kPi, 0.0, 0.0, 0.0)));
  bool told = false;
  ASSERT_TRUE(hanav::testing::within_5s([&] {
    const hanav::Status s = source.poll(3.0, world);
    if (s.code() == hanav::StatusCode::kInvalidArgument && s.message().find("another frame") != std::string::npos) told = true;
    return source.accepted() == 4 && source.rejected() == 8;
  }));
  EXPECT_TRUE(told);
  EXPECT_NEAR(world.robot.pose.x, 1.0, 1e-12);
  EXPECT_NEAR(world.robot.pose.y, 5.0, 1e-12);
  EXPECT_NEAR(std::cos(world.robot.pose.theta), std::cos(1.5 * kPi), 1e-12);
  EXPECT_NEAR(std::sin(world.robot.pose.theta), std::sin(1.5 * kPi), 1e-12);
  EXPECT_GT(world.robot.pose.theta, -kPi);
  EXPECT_LE(world.robot.pose.theta, kPi) << "normalised";
}

nav_msgs_msg_dds__Odometry_ stamped(char* frame, double x, double stamp) {
  nav_msgs_msg_dds__Odometry_ o = odometry(frame, x, 0.0, 0.0, 0.0, 0.0, 0.0);
  o.header_.stamp_ = hd::to_time(stamp);
  return o;
}

TEST(DdsOdometry, StampsFromTheFutureOrFarPastAndASecondPublisherAreRefused) {
  hanav::testing::FakeHost host;
  DdsOdometrySource source;
  ASSERT_TRUE(source.configure(hanav::testing::params_from_schema(DdsOdometrySource::schema(), {{"domain", std::int64_t{123}}}),
                               host));
  hd::Participant base, other;
  ASSERT_TRUE(base.open(123));
  ASSERT_TRUE(other.open(123));
  hd::Writer<nav_msgs_msg_dds__Odometry_> first, second;
  ASSERT_TRUE(first.open(base, "rt/odom"));
  ASSERT_TRUE(second.open(other, "rt/odom"));
  ASSERT_TRUE(hanav::testing::within_5s([&] { return first.matched_readers() > 0 && second.matched_readers() > 0; }));
  hanav::WorldSnapshot world;
  hanav::Status status;
  const auto poll_until = [&](double now, auto done) {
    return hanav::testing::within_5s([&] {
      world.robot = callers_robot();
      status = source.poll(now, world);  // the last poll is the one that took the sample
      return done();
    });
  };
  char odom[] = "odom";
  // A minute ahead of this clock, an hour behind it (max_future_s 0.5, max_age_s 10): refused.
  ASSERT_TRUE(first.write(stamped(odom, 1.0, hanav::dds::wall_seconds() + 60.0)));
  ASSERT_TRUE(poll_until(1.0, [&] { return source.rejected() == 1; }));
  EXPECT_NE(status.message().find("future"), std::string::npos) << status.message();
  expect_callers_robot(world.robot);
  ASSERT_TRUE(first.write(stamped(odom, 1.0, hanav::dds::wall_seconds() - 3600.0)));
  ASSERT_TRUE(poll_until(1.0, [&] { return source.rejected() == 2; }));
  EXPECT_NE(status.message().find("far past"), std::string::npos) << status.message();
  expect_callers_robot(world.robot);
  // Stamped now: used; a zero stamp (unstamped) too.
  ASSERT_TRUE(first.write(stamped(odom, 1.0, hanav::dds::wall_seconds())));
  ASSERT_TRUE(poll_until(1.0, [&] { return source.accepted() == 1; }));
  EXPECT_EQ(world.robot.pose.x, 1.0);
  ASSERT_TRUE(first.write(stamped(odom, 1.5, 0.0)));
  ASSERT_TRUE(poll_until(1.1, [&] { return source.accepted() == 2; }));
  EXPECT_EQ(world.robot.pose.x, 1.5);
  // A second base on the topic while the first talks: refused, the first one's pose holds.
  ASSERT_TRUE(second.write(stamped(odom, 9.0, hanav::dds::wall_seconds())));
  ASSERT_TRUE(poll_until(1.2, [&] { return source.rejected() == 3; }));
  EXPECT_NE(status.message().find("second publisher"), std::string::npos) << status.message();
  EXPECT_EQ(world.robot.pose.x, 1.5);
  // The first silent for longer than stale_after_s (0.5 s): the second is followed.
  ASSERT_TRUE(second.write(stamped(odom, 9.0, hanav::dds::wall_seconds())));
  ASSERT_TRUE(poll_until(2.0, [&] { return source.accepted() == 3; }));
  EXPECT_EQ(world.robot.pose.x, 9.0);
  EXPECT_EQ(world.robot.stamp, 2.0);
}

TEST(DdsOdometry, BadParametersAndPollBeforeConfigure) {
  hanav::testing::FakeHost host;
  DdsOdometrySource unconfigured;
  hanav::WorldSnapshot world;
  EXPECT_EQ(unconfigured.poll(0.0, world).code(), hanav::StatusCode::kFailedPrecondition);
  const auto configure = [&](std::initializer_list<hanav::testing::ParamOverride> extra) {
    DdsOdometrySource source;
    hanav::Params params = hanav::testing::params_from_schema(DdsOdometrySource::schema(), {{"domain", std::int64_t{119}}});
    for (const auto& [key, value] : extra) params.set(key, value);
    return source.configure(params, host);
  };
  EXPECT_EQ(configure({{"stale_after_s", 0.0}}).code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_EQ(configure({{"stale_after_s", 61.0}}).code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_EQ(configure({{"origin_yaw", std::numeric_limits<double>::infinity()}}).code(),
            hanav::StatusCode::kInvalidArgument);
  EXPECT_EQ(configure({{"max_turn_rate", -1.0}}).code(), hanav::StatusCode::kInvalidArgument);
  const hanav::Status no_topic = configure({{"topic", std::string("")}});
  EXPECT_FALSE(no_topic);
  EXPECT_NE(no_topic.message().find("topic ''"), std::string::npos) << no_topic.message();
  EXPECT_TRUE(configure({{"frame_id", std::string("odom_ekf")}, {"stale_after_s", 60.0}}));
}

}  // namespace
