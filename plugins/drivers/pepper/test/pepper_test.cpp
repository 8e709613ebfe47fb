// `pepper`: commands on rt/cmd_vel limited to Pepper's move config (planar speed, turn rate and
// their accelerations); the watchdog sends zero when commands stop; stale odometry gives zero and
// kDeadlineExceeded; non-zero commands while odometry stands still are reported as a suspected
// safety-reflex stop; odometry becomes a map pose through the configured origin, bad samples are
// refused and counted (also a stamp from the future and a second base on the topic) and the next
// command says so. Loopback only, domains 116-117 and 125 (tests/README.md).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <string>
#include <thread>

#include "hanav/dds/ros_conversions.hpp"
#include "pepper_driver.hpp"
#include "testing/dds_wait.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

namespace hd = hanav::dds;
using hanav::StatusCode;
using hanav::Twist2D;
using hanav::plugins::PepperDriver;

hanav::Params params(std::initializer_list<hanav::testing::ParamOverride> overrides) {
  return hanav::testing::params_from_schema(PepperDriver::schema(), overrides);
}

// The base's side: once set() has given it a pose, publishes odometry at 50 Hz from a thread
// (frame, pose, velocity settable), reads the commands.
class FakeBase {
 public:
  explicit FakeBase(std::uint32_t domain) {
    EXPECT_TRUE(participant_.open(domain));
    EXPECT_TRUE(odom_.open(participant_, "rt/naoqi_driver/odom"));
    EXPECT_TRUE(cmd_.open(participant_, "rt/cmd_vel"));
    thread_ = std::thread([this] {
      while (!quit_) {
        if (publishing_ && has_pose_) publish();
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    });
  }
  ~FakeBase() {
    quit_ = true;
    thread_.join();
  }
  void set(double x, double y, double yaw, Twist2D v, const char* frame = "odom") {
    std::lock_guard<std::mutex> lock(mutex_);
    pose_ = {x, y, yaw};
    velocity_ = v;
    frame_ = frame;
    has_pose_ = true;
  }
  void pause(bool paused) { publishing_ = !paused; }
  // Header stamps this far ahead of the wall clock (NaN: unstamped, as by default).
  void stamp_ahead(double s) { stamp_ahead_ = s; }
  // The last command received within 5 s, or NaN.
  Twist2D last_command() {
    Twist2D out{std::nan(""), std::nan(""), std::nan("")};
    hanav::testing::within_5s([&] {
      cmd_.take_all([&](const geometry_msgs_msg_dds__Twist_& t) { out = {t.linear_.x_, t.linear_.y_, t.angular_.z_}; });
      return std::isfinite(out.vx);
    });
    return out;
  }
  void drain() {
    cmd_.take_all([](const geometry_msgs_msg_dds__Twist_&) {});
  }
  bool matched() {
    return hanav::testing::within_5s([&] { return odom_.matched_readers() > 0 && cmd_.matched_writers() > 0; });
  }

 private:
  void publish() {
    std::lock_guard<std::mutex> lock(mutex_);
    nav_msgs_msg_dds__Odometry_ msg{};
    msg.header_.frame_id_ = const_cast<char*>(frame_);
    msg.child_frame_id_ = const_cast<char*>("base_link");
    msg.pose_.pose_ = hd::to_pose(pose_);
    msg.twist_.twist_ = hd::to_twist(velocity_);
    if (const double ahead = stamp_ahead_; std::isfinite(ahead)) {
      msg.header_.stamp_ =
          hd::to_time(hanav::dds::wall_seconds() + ahead);
    }
    (void)odom_.write(msg);
  }

  hd::Participant participant_;
  hd::Writer<nav_msgs_msg_dds__Odometry_> odom_;
  hd::Reader<geometry_msgs_msg_dds__Twist_> cmd_;
  std::mutex mutex_;
  hanav::Pose2D pose_;
  Twist2D velocity_;
  const char* frame_ = "odom";
  std::atomic<bool> publishing_{true};
  std::atomic<bool> has_pose_{false};
  std::atomic<double> stamp_ahead_{std::numeric_limits<double>::quiet_NaN()};
  std::atomic<bool> quit_{false};
  std::thread thread_;
};

bool state_within_5s(PepperDriver& driver, hanav::RobotState& state) {
  return hanav::testing::within_5s([&] { return driver.read_state(state); });
}

TEST(Pepper, CommandsAreLimitedToTheMoveConfigAndOdometryIsAMapPose) {
  FakeBase base(116);
  hanav::testing::FakeHost host;
  PepperDriver driver;
  ASSERT_TRUE(driver.configure(params({{"domain", std::int64_t{116}}, {"origin_x", 1.0}, {"origin_y", 2.0}, {"origin_yaw", std::numbers::pi / 2}}), host));
  ASSERT_TRUE(base.matched());
  base.set(1.0, 0.0, 0.0, {0.1, 0.0, 0.0});
  hanav::RobotState state;
  ASSERT_TRUE(state_within_5s(driver, state));
  EXPECT_NEAR(state.pose.x, 1.0, 1e-12);  // odometry (1, 0, 0) seen from an origin at (1, 2, pi/2)
  EXPECT_NEAR(state.pose.y, 3.0, 1e-12);
  EXPECT_NEAR(state.pose.theta, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(state.velocity.vx, 0.1, 1e-12);  // body frame, unchanged

  // First command: at most max_acc * plan_timeout_s (0.55 * 0.5 m/s, 3.0 * 0.5 rad/s) from zero.
  ASSERT_TRUE(driver.send({3.0, 4.0, 5.0}, 0.0));
  Twist2D c = base.last_command();
  EXPECT_NEAR(std::hypot(c.vx, c.vy), 0.275, 1e-9);
  EXPECT_NEAR(c.vy / c.vx, 4.0 / 3.0, 1e-9);  // direction kept
  EXPECT_NEAR(c.omega, 1.5, 1e-9);
  // Held for a second: the move-config maxima, 0.55 m/s and 2.0 rad/s.
  for (int k = 0; k < 12; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ASSERT_TRUE(driver.send({3.0, 4.0, 5.0}, 0.0));
  }
  base.drain();
  ASSERT_TRUE(driver.send({3.0, 4.0, 5.0}, 0.0));
  c = base.last_command();
  EXPECT_NEAR(std::hypot(c.vx, c.vy), 0.55, 1e-9);
  EXPECT_NEAR(c.omega, 2.0, 1e-9);
  // A step to zero is limited too: 0.1 s later the speed fell by at most ~0.055 m/s (not to zero).
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  base.drain();
  ASSERT_TRUE(driver.send({0.0, 0.0, 0.0}, 0.0));
  c = base.last_command();
  EXPECT_GT(std::hypot(c.vx, c.vy), 0.0);  // not a jump to zero (at most 0.55 m/s² times the gap)
  EXPECT_LT(std::hypot(c.vx, c.vy), 0.55 - 0.05);

  // A non-finite command writes zero.
  base.drain();
  const hanav::Status bad = driver.send({std::nan(""), 0.0, 0.0}, 0.0);
  EXPECT_EQ(bad.code(), StatusCode::kInvalidArgument);
  c = base.last_command();
  EXPECT_EQ(c.vx, 0.0);
  EXPECT_EQ(c.omega, 0.0);
  EXPECT_EQ(driver.reset({}).code(), StatusCode::kNotImplemented);
}

TEST(Pepper, OdometryInAnotherFrameOrNaNIsRefusedAndCounted) {
  FakeBase base(117);
  hanav::testing::FakeHost host;
  PepperDriver driver;
  ASSERT_TRUE(driver.configure(params({{"domain", std::int64_t{117}}, {"odom_timeout_s", 0.3}}), host));
  ASSERT_TRUE(base.matched());
  base.set(2.0, 0.5, 0.0, {});
  hanav::RobotState state;
  ASSERT_TRUE(state_within_5s(driver, state));
  base.set(9.0, 9.0, 0.0, {}, "map");
  EXPECT_TRUE(hanav::testing::within_5s([&] { return driver.rejected_odometry() >= 3; }));
  base.set(std::nan(""), 0.0, 0.0, {});
  const std::int64_t before = driver.rejected_odometry();
  EXPECT_TRUE(hanav::testing::within_5s([&] { return driver.read_state(state), driver.rejected_odometry() >= before + 3; }));
  base.set(1.0, 1.0, 0.0, {9.0, 0.0, 0.0});  // faster than twice Pepper's limit
  // Nothing valid for longer than odom_timeout_s: stale, no state.
  EXPECT_TRUE(hanav::testing::within_5s([&] { return !driver.read_state(state); }));
  // send then writes zero and says so.
  base.drain();
  const hanav::Status s = driver.send({0.3, 0.0, 0.0}, 0.0);
  EXPECT_EQ(s.code(), StatusCode::kDeadlineExceeded) << s.message();
  EXPECT_NE(s.message().find("odometry stale"), std::string::npos) << s.message();
  EXPECT_EQ(base.last_command().vx, 0.0);
}

TEST(Pepper, AStampFromTheFutureAndASecondBaseAreRefusedAndTheNextCommandSaysSo) {
  FakeBase base(125);
  hanav::testing::FakeHost host;
  PepperDriver driver;
  // A generous odom_timeout_s (the writer lock's silence) so that a loaded machine's pause in the
  // first base's 50 Hz thread does not hand the topic to the second.
  ASSERT_TRUE(driver.configure(params({{"domain", std::int64_t{125}}, {"odom_timeout_s", 2.0}}), host));
  ASSERT_TRUE(base.matched());
  base.set(2.0, 0.5, 0.0, {});
  base.stamp_ahead(0.0);  // stamped now: fine
  hanav::RobotState state;
  ASSERT_TRUE(state_within_5s(driver, state));
  // Zero commands: a standing robot told to stand is healthy (no reflex suspicion in the way).
  EXPECT_TRUE(driver.send({}, 0.0));
  EXPECT_EQ(driver.rejected_odometry(), 0);

  base.stamp_ahead(60.0);  // a minute ahead (max_future_s 0.5)
  hanav::Status s;
  ASSERT_TRUE(hanav::testing::within_5s([&] {
    s = driver.send({}, 0.0);
    return s.code() == StatusCode::kInvalidArgument;
  })) << s.message();
  EXPECT_NE(s.message().find("refused"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("future"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("in all)"), std::string::npos) << s.message();
  const double restamped = hanav::dds::wall_seconds();
  base.stamp_ahead(0.0);
  // The first base is followed again (a sample stamped after the future ones was taken): only
  // then does a second base appear.
  ASSERT_TRUE(hanav::testing::within_5s([&] { return driver.read_state(state) && state.stamp >= restamped; }));
  EXPECT_NEAR(state.pose.x, 2.0, 1e-9);

  {
    FakeBase second(125);  // another base publishing on the same topic, elsewhere
    second.set(9.0, 9.0, 0.0, {});
    ASSERT_TRUE(second.matched());
    ASSERT_TRUE(hanav::testing::within_5s([&] {
      s = driver.send({}, 0.0);
      return s.code() == StatusCode::kInvalidArgument && s.message().find("second publisher") != std::string::npos;
    })) << s.message();
    ASSERT_TRUE(driver.read_state(state));
    EXPECT_NEAR(state.pose.x, 2.0, 1e-9) << "the first base is followed while it talks";
  }
}

TEST(Pepper, TheWatchdogSendsZeroWhenCommandsStop) {
  FakeBase base(116);
  hanav::testing::FakeHost host;
  PepperDriver driver;
  ASSERT_TRUE(driver.configure(params({{"domain", std::int64_t{116}}, {"plan_timeout_s", 0.3}}), host));
  ASSERT_TRUE(base.matched());
  base.set(0.0, 0.0, 0.0, {0.2, 0.0, 0.0});  // moving: no reflex suspicion
  hanav::RobotState state;
  ASSERT_TRUE(state_within_5s(driver, state));
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(driver.send({0.3, 0.0, 0.0}, 0.0));
  EXPECT_NEAR(base.last_command().vx, 0.165, 1e-9);  // 0.55 m/s² over plan_timeout_s
  EXPECT_EQ(driver.watchdog_stops(), 0);
  // The planner goes quiet: within plan_timeout_s (+ a watchdog period) a zero arrives.
  EXPECT_TRUE(hanav::testing::within_5s([&] { return driver.watchdog_stops() == 1; }));
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(waited, 0.25);
  const Twist2D c = base.last_command();
  EXPECT_EQ(c.vx, 0.0);
  EXPECT_EQ(driver.last_sent().vx, 0.0);
  // A later command resumes and reports the stop once.
  const hanav::Status resumed = driver.send({0.3, 0.0, 0.0}, 0.0);
  EXPECT_EQ(resumed.code(), StatusCode::kDeadlineExceeded) << resumed.message();
  EXPECT_NE(resumed.message().find("watchdog"), std::string::npos) << resumed.message();
  EXPECT_GT(base.last_command().vx, 0.0);
  EXPECT_TRUE(driver.send({0.3, 0.0, 0.0}, 0.0));
}

TEST(Pepper, CommandsWhileTheBaseStandsStillAreASuspectedReflexStop) {
  FakeBase base(117);
  hanav::testing::FakeHost host;
  PepperDriver driver;
  ASSERT_TRUE(driver.configure(params({{"domain", std::int64_t{117}}, {"reflex_time_s", 0.5}}), host));
  ASSERT_TRUE(base.matched());
  base.set(0.0, 0.0, 0.0, {});  // reports standing still whatever it is told
  hanav::RobotState state;
  ASSERT_TRUE(state_within_5s(driver, state));
  hanav::Status last;
  for (int k = 0; k < 10; ++k) {
    last = driver.send({0.3, 0.0, 0.0}, 0.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_EQ(last.code(), StatusCode::kStalled) << last.message();
  EXPECT_NE(last.message().find("safety-reflex"), std::string::npos) << last.message();
  EXPECT_EQ(driver.reflex_suspicions(), 1);  // one episode, however many cycles
  // The base moves again: the suspicion ends; a zero command never raises it.
  base.set(0.0, 0.0, 0.0, {0.3, 0.0, 0.0});
  EXPECT_TRUE(hanav::testing::within_5s([&] { return driver.send({0.3, 0.0, 0.0}, 0.0).is_ok(); }));
  base.set(0.0, 0.0, 0.0, {});
  for (int k = 0; k < 8; ++k) {
    EXPECT_TRUE(driver.send({}, 0.0));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

TEST(Pepper, NothingMovesBeforeTheFirstOdometry) {
  FakeBase base(117);
  base.pause(true);
  hanav::testing::FakeHost host;
  PepperDriver driver;
  ASSERT_TRUE(driver.configure(params({{"domain", std::int64_t{117}}}), host));
  ASSERT_TRUE(base.matched());
  const hanav::Status s = driver.send({0.3, 0.0, 0.0}, 0.0);
  EXPECT_EQ(s.code(), StatusCode::kDeadlineExceeded) << s.message();
  EXPECT_NE(s.message().find("no odometry yet"), std::string::npos) << s.message();
  EXPECT_EQ(base.last_command().vx, 0.0);
  hanav::RobotState state;
  EXPECT_FALSE(driver.read_state(state));
}

TEST(Pepper, BadConfigurationIsRefused) {
  hanav::testing::FakeHost host;
  PepperDriver driver;
  const hanav::Status s = driver.configure(params({{"domain", std::int64_t{116}}, {"origin_x", std::numeric_limits<double>::infinity()}}), host);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("origin_x"), std::string::npos);
  PepperDriver other;
  EXPECT_FALSE(other.configure(params({{"domain", std::int64_t{116}}, {"cmd_topic", std::string("rt/bad name*")}}), host));
  EXPECT_EQ(other.send({0.1, 0.0, 0.0}, 0.0).code(), StatusCode::kFailedPrecondition);
}

}  // namespace
