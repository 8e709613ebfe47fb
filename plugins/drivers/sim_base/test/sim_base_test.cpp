// Unit tests of the `sim_base` driver. Steps are binary fractions (0.125 s) where clock values
// matter, so that sums of dt are exact.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "hanav/sdk/kinematics.hpp"
#include "sim_base_driver.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

using hanav::Pose2D;
using hanav::RobotLimits;
using hanav::RobotState;
using hanav::Status;
using hanav::StatusCode;
using hanav::Twist2D;
using hanav::sdk::integrate_twist;
using hanav::plugins::SimBaseDriver;
using hanav::testing::ParamOverride;
constexpr double kPi = std::numbers::pi;

RobotLimits diff_drive() {
  RobotLimits l;  // max_vel_x 0.7, backwards 0.2, theta 0.6, acc x 0.5, acc theta 0.5
  return l;
}

RobotLimits holonomic() {
  RobotLimits l;
  l.max_vel_y = 0.5;
  l.acc_lim_y = 0.25;
  return l;
}

struct Base {
  explicit Base(const RobotLimits& limits = diff_drive(), std::initializer_list<ParamOverride> overrides = {},
                const RobotState& initial = {}) {
    host.robot_limits = limits;
    const Status c = driver.configure(hanav::testing::params_from_schema(SimBaseDriver::schema(), overrides), host);
    EXPECT_TRUE(c) << c.message();
    const Status r = driver.reset(initial);
    EXPECT_TRUE(r) << r.message();
  }
  RobotState state() {
    RobotState s;
    EXPECT_TRUE(driver.read_state(s));
    return s;
  }
  hanav::testing::FakeHost host;
  SimBaseDriver driver;
};

RobotState moving(double vx, double vy, double omega) {
  RobotState s;
  s.velocity = {vx, vy, omega};
  return s;
}

TEST(SimBase, CommandsAreClampedToTheVelocityLimits) {
  Base b;
  ASSERT_TRUE(b.driver.send({5.0, 1.0, 10.0}, 0.0));
  EXPECT_DOUBLE_EQ(b.driver.command().vx, 0.7);
  EXPECT_EQ(b.driver.command().vy, 0.0);  // differential drive: vy ignored
  EXPECT_DOUBLE_EQ(b.driver.command().omega, 0.6);
  ASSERT_TRUE(b.driver.send({-5.0, 0.0, -10.0}, 0.0));
  EXPECT_DOUBLE_EQ(b.driver.command().vx, -0.2);
  EXPECT_DOUBLE_EQ(b.driver.command().omega, -0.6);

  Base h(holonomic());
  ASSERT_TRUE(h.driver.send({0.0, -3.0, 0.0}, 0.0));
  EXPECT_DOUBLE_EQ(h.driver.command().vy, -0.5);
}

TEST(SimBase, VelocityChangesAtMostByTheAccelerationLimitPerStep) {
  Base b;
  constexpr double dt = 0.125;
  ASSERT_TRUE(b.driver.send({0.7, 0.0, -0.6}, 0.0));
  double previous_vx = 0.0;
  double previous_omega = 0.0;
  for (int i = 1; i <= 12; ++i) {
    b.driver.step(dt);
    ASSERT_TRUE(b.driver.send({0.7, 0.0, -0.6}, b.state().stamp));  // keep the watchdog fed
    const Twist2D v = b.state().velocity;
    EXPECT_LE(std::abs(v.vx - previous_vx), 0.5 * dt + 1e-15);
    EXPECT_LE(std::abs(v.omega - previous_omega), 0.5 * dt + 1e-15);
    EXPECT_NEAR(v.vx, std::min(0.7, 0.0625 * i), 1e-12) << "step " << i;
    EXPECT_NEAR(v.omega, std::max(-0.6, -0.0625 * i), 1e-12) << "step " << i;
    previous_vx = v.vx;
    previous_omega = v.omega;
  }
  EXPECT_DOUBLE_EQ(b.state().velocity.vx, 0.7);
  // Braking to reverse is limited the same way.
  ASSERT_TRUE(b.driver.send({-0.2, 0.0, 0.0}, b.state().stamp));
  b.driver.step(dt);
  EXPECT_NEAR(b.state().velocity.vx, 0.7 - 0.0625, 1e-12);
}

TEST(SimBase, ConstantTwistFollowsTheExactCircle) {
  // 0.5 m/s, 0.5 rad/s: a circle of radius 1 centred at (0, 1). Starting at that velocity, no
  // acceleration happens and the pose is on the circle after every step, whatever dt.
  Base b(diff_drive(), {{"command_timeout", 1e6}}, moving(0.5, 0.0, 0.5));
  ASSERT_TRUE(b.driver.send({0.5, 0.0, 0.5}, 0.0));
  double t = 0.0;
  for (double dt : {0.5, 0.05, 1.7, 0.001, 3.0, 2.0 * kPi}) {
    b.driver.step(dt);
    t += dt;
    const Pose2D p = b.state().pose;
    EXPECT_NEAR(p.x, std::sin(0.5 * t), 1e-12) << "t = " << t;
    EXPECT_NEAR(p.y, 1.0 - std::cos(0.5 * t), 1e-12) << "t = " << t;
    EXPECT_NEAR(p.theta, hanav::normalize_angle(0.5 * t), 1e-12) << "t = " << t;
  }
  Base full(diff_drive(), {{"command_timeout", 1e6}}, moving(0.5, 0.0, 0.5));
  ASSERT_TRUE(full.driver.send({0.5, 0.0, 0.5}, 0.0));
  full.driver.step(4.0 * kPi);  // one whole turn in one step: back at the start
  EXPECT_NEAR(full.state().pose.x, 0.0, 1e-12);
  EXPECT_NEAR(full.state().pose.y, 0.0, 1e-12);
}

TEST(SimBase, IntegrationMatchesFineNumericalIntegrationWithSidewaysVelocity) {
  const Pose2D start{1.0, -2.0, 0.7};
  const Twist2D twist{0.3, -0.4, 0.9};
  constexpr double dt = 1.5;
  constexpr int n = 200000;
  Pose2D numeric = start;
  for (int i = 0; i < n; ++i) {  // midpoint rule, error O(h^2)
    const double h = dt / n;
    const double mid = numeric.theta + 0.5 * twist.omega * h;
    numeric.x += h * (std::cos(mid) * twist.vx - std::sin(mid) * twist.vy);
    numeric.y += h * (std::sin(mid) * twist.vx + std::cos(mid) * twist.vy);
    numeric.theta += twist.omega * h;
  }
  const Pose2D exact = integrate_twist(start, twist, dt);
  EXPECT_NEAR(exact.x, numeric.x, 1e-9);
  EXPECT_NEAR(exact.y, numeric.y, 1e-9);
  EXPECT_NEAR(exact.theta, hanav::normalize_angle(numeric.theta), 1e-9);
  // omega -> 0 joins the straight line continuously.
  const Pose2D line = integrate_twist(start, {0.3, -0.4, 0.0}, dt);
  const Pose2D almost = integrate_twist(start, {0.3, -0.4, 1e-9}, dt);
  EXPECT_NEAR(line.x, 1.0 + dt * (0.3 * std::cos(0.7) + 0.4 * std::sin(0.7)), 1e-15);
  EXPECT_NEAR(almost.x, line.x, 1e-9);
  EXPECT_NEAR(almost.y, line.y, 1e-9);
}

TEST(SimBase, HolonomicUsesVyDiffDriveIgnoresIt) {
  Base h(holonomic(), {{"command_timeout", 1e6}});
  ASSERT_TRUE(h.driver.send({0.0, 0.5, 0.0}, 0.0));
  h.driver.step(1.0);  // vy reaches 0.25 (acc_lim_y 0.25)
  EXPECT_DOUBLE_EQ(h.state().velocity.vy, 0.25);
  EXPECT_DOUBLE_EQ(h.state().pose.y, 0.25);
  EXPECT_DOUBLE_EQ(h.state().pose.x, 0.0);

  Base d(diff_drive(), {{"command_timeout", 1e6}}, moving(0.0, 0.5, 0.0));  // vy of the state too
  ASSERT_TRUE(d.driver.send({0.0, 0.5, 0.0}, 0.0));
  d.driver.step(1.0);
  EXPECT_EQ(d.state().velocity.vy, 0.0);
  EXPECT_EQ(d.state().pose.x, 0.0);
  EXPECT_EQ(d.state().pose.y, 0.0);
}

TEST(SimBase, WatchdogZeroesAStaleCommand) {
  Base b(diff_drive(), {{"command_timeout", 0.5}}, moving(0.5, 0.0, 0.0));
  ASSERT_TRUE(b.driver.send({0.5, 0.0, 0.0}, 0.0));
  for (int i = 0; i < 5; ++i) b.driver.step(0.125);  // clock 0.625; the last step began at 0.5
  EXPECT_DOUBLE_EQ(b.driver.command().vx, 0.5);
  EXPECT_DOUBLE_EQ(b.state().velocity.vx, 0.5);
  b.driver.step(0.125);  // began at 0.625 > 0.5 after the command: zero, decelerating
  EXPECT_EQ(b.driver.command().vx, 0.0);
  EXPECT_DOUBLE_EQ(b.state().velocity.vx, 0.5 - 0.0625);
  ASSERT_TRUE(b.driver.send({0.5, 0.0, 0.0}, b.state().stamp));  // a fresh command resumes
  b.driver.step(0.125);
  EXPECT_DOUBLE_EQ(b.state().velocity.vx, 0.5);
}

TEST(SimBase, StopDeceleratesWithinLimitsOrAtOnce) {
  Base b(diff_drive(), {}, moving(0.5, 0.0, 0.25));
  ASSERT_TRUE(b.driver.send({0.5, 0.0, 0.25}, 0.0));
  b.driver.stop();
  EXPECT_EQ(b.driver.command().vx, 0.0);
  b.driver.step(0.125);
  EXPECT_DOUBLE_EQ(b.state().velocity.vx, 0.4375);
  EXPECT_DOUBLE_EQ(b.state().velocity.omega, 0.1875);

  Base now(diff_drive(), {{"stop_immediately", true}}, moving(0.5, 0.0, 0.25));
  now.driver.stop();
  EXPECT_EQ(now.state().velocity.vx, 0.0);
  EXPECT_EQ(now.state().velocity.omega, 0.0);
  now.driver.step(0.125);
  EXPECT_EQ(now.state().pose.x, 0.0);
}

TEST(SimBase, ClockStartsAtTheResetStampAndSumsSteps) {
  RobotState initial;
  initial.stamp = 10.0;
  initial.pose = {1.0, 2.0, 7.0};  // heading normalised
  Base b(diff_drive(), {}, initial);
  EXPECT_DOUBLE_EQ(b.state().stamp, 10.0);
  EXPECT_NEAR(b.state().pose.theta, 7.0 - 2.0 * kPi, 1e-12);
  for (int i = 0; i < 8; ++i) b.driver.step(0.125);
  EXPECT_DOUBLE_EQ(b.state().stamp, 11.0);
  b.driver.step(0.0);  // no time, no change
  b.driver.step(-1.0);
  EXPECT_DOUBLE_EQ(b.state().stamp, 11.0);
}

TEST(SimBase, BadInputIsAClearError) {
  hanav::testing::FakeHost host;
  host.robot_limits = holonomic();
  host.robot_limits.acc_lim_y = 0.0;
  host.robot_limits.max_vel_x = -1.0;
  SimBaseDriver driver;
  const Status s = driver.configure(hanav::testing::params_from_schema(SimBaseDriver::schema()), host);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("max_vel_x = -1"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("acc_lim_y"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("holonomic"), std::string::npos) << s.message();
  RobotState state;
  EXPECT_FALSE(driver.read_state(state));
  EXPECT_EQ(driver.reset(RobotState{}).code(), StatusCode::kFailedPrecondition);

  Base b(diff_drive(), {}, moving(0.5, 0.0, 0.0));
  const Status nan = b.driver.send({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}, 0.0);
  EXPECT_EQ(nan.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(nan.message().find("non-finite"), std::string::npos);
  EXPECT_EQ(b.driver.command().vx, 0.0);
  RobotState bad;
  bad.pose.x = std::numeric_limits<double>::infinity();
  EXPECT_EQ(b.driver.reset(bad).code(), StatusCode::kInvalidArgument);
}

}  // namespace
