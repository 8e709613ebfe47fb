// The live chain without a robot (issue #11): three processes on loopback DDS - `fake_pepper` (the
// base and naoqi_driver2), `hanav live configs/pipelines/pepper.yaml` (pepper driver, dds_humans,
// dds_goal, dds_publisher) and this test, which plays the tracker and RViz2. A goal sent on
// rt/goal_pose takes the robot there (its costmaps are published before the goal); when the tracker stops, the planner reports stale humans
// within the stale timeout; SIGTERM while the base moves ends `hanav live` with a zero command as
// the last message on rt/cmd_vel and the base's command at zero. And when `hanav live` is killed outright (no chance
// to send anything), a base with a command timeout stops by itself.
// The time from the goal to the first non-zero command is printed (a measurement, not asserted).
// Loopback only, domains 120-121 (tests/README.md).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "hanav/dds/dds.hpp"
#include "hanav/dds/ros_conversions.hpp"

namespace fs = std::filesystem;
namespace hd = hanav::dds;

namespace {

const std::string kSource = HANAV_SOURCE_DIR;
using Clock = std::chrono::steady_clock;

// A child process with stdout and stderr in files.
struct Child {
  pid_t pid = -1;
  fs::path out, err;

  static Child start(const std::vector<std::string>& argv, const fs::path& stem) {
    Child c;
    c.out = stem.string() + ".out";
    c.err = stem.string() + ".err";
    // Everything the child needs is ready before fork: this process has DDS threads, so the child
    // may only make async-signal-safe calls (open, dup2, execv, _exit) until it execs.
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const std::string out = c.out.string(), err = c.err.string();
    c.pid = fork();
    if (c.pid == 0) {
      const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (o < 0 || e < 0 || dup2(o, STDOUT_FILENO) < 0 || dup2(e, STDERR_FILENO) < 0) _exit(126);
      execv(args[0], args.data());
      _exit(127);
    }
    return c;
  }
  // Exit code after `sig` (0: none sent), waiting at most `timeout_s`; -1 when it did not exit
  // (then it is killed).
  int stop(int sig, double timeout_s = 15.0) {
    if (pid <= 0) return -1;
    if (sig != 0) kill(pid, sig);
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    int status = 0;
    while (Clock::now() < end) {
      if (waitpid(pid, &status, WNOHANG) == pid) {
        pid = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    pid = -1;
    return -1;
  }
  [[nodiscard]] std::string text() const {
    std::stringstream s;
    s << std::ifstream(out).rdbuf() << std::ifstream(err).rdbuf();
    return s.str();
  }
  ~Child() { stop(SIGKILL, 5.0); }
};

std::vector<std::string> live_command(int domain) {
  const std::string d = std::to_string(domain);
  return {HANAV_BINARY, "live", kSource + "/configs/pipelines/pepper.yaml", "--json",
          "--set", "nodes.driver.params.domain=" + d, "--set", "nodes.humans_in.params.domain=" + d,
          "--set", "nodes.goal_in.params.domain=" + d, "--set", "nodes.publish.params.domain=" + d};
}

// The tracker: one person standing at (x, y), published at 10 Hz until stopped.
class Tracker {
 public:
  Tracker(const hd::Participant& p, double x, double y) : x_(x), y_(y) {
    EXPECT_TRUE(writer_.open(p, "rt/tracked_humans"));
    thread_ = std::thread([this] {
      char frame[] = "map";
      while (running_) {
        hanav_msgs_msg_dds__TrackedHuman_ h{};
        h.id_ = 7;
        h.pose_ = hd::to_pose({x_, y_, 3.14159});
        h.radius_ = 0.3;
        hanav_msgs_msg_dds__TrackedHumans_ msg{};
        msg.header_.frame_id_ = frame;
        msg.humans_._buffer = &h;
        msg.humans_._length = msg.humans_._maximum = 1;
        (void)writer_.write(msg);
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });
  }
  void stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  ~Tracker() { stop(); }

 private:
  hd::Writer<hanav_msgs_msg_dds__TrackedHumans_> writer_;
  double x_, y_;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

template <class F>
bool within(double seconds, F&& ready) {
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return ready();
}

TEST(Live, FakePepperReachesAGoalFromGoalPoseAndStopsAtZero) {
  constexpr int kDomain = 120;
  const fs::path dir = fs::path(::testing::TempDir()) / "live_chain";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // The base starts at CoHAN's ADREAM goal (1.5, 2.0); odometry = map (origin 0).
  Child base = Child::start({FAKE_PEPPER_BINARY, "--domain", std::to_string(kDomain), "--start", "1.5", "2.0", "0.0"}, dir / "fake_pepper");
  Child live = Child::start(live_command(kDomain), dir / "live");

  hd::Participant rviz;
  ASSERT_TRUE(rviz.open(kDomain));
  hd::Writer<geometry_msgs_msg_dds__PoseStamped_> goal_writer;
  hd::Reader<geometry_msgs_msg_dds__Twist_> cmd;
  hd::Reader<nav_msgs_msg_dds__Odometry_> odom;
  hd::Reader<hanav_msgs_msg_dds__PlannerStatus_> status;
  ASSERT_TRUE(goal_writer.open(rviz, "rt/goal_pose"));
  ASSERT_TRUE(cmd.open(rviz, "rt/cmd_vel", {true, 1000, false}));
  ASSERT_TRUE(odom.open(rviz, "rt/naoqi_driver/odom"));
  ASSERT_TRUE(status.open(rviz, "rt/hanav/status", {true, 1000, false}));
  hd::Reader<nav_msgs_msg_dds__OccupancyGrid_> global_costmap;
  ASSERT_TRUE(global_costmap.open(rviz, "rt/hanav/global_costmap", hd::QosProfile::latched()));
  Tracker tracker(rviz, 3.5, 3.5);  // standing aside of the way

  // hanav live is up when its goal reader and its status writer are matched.
  ASSERT_TRUE(within(30.0, [&] { return goal_writer.matched_readers() > 0 && status.matched_writers() > 0; })) << live.text();
  std::string last_message;
  bool saw_human_band_or_status = false;
  const auto take_status = [&] {
    status.take_all([&](const hanav_msgs_msg_dds__PlannerStatus_& s) {
      last_message = s.message_ != nullptr ? s.message_ : "";
      saw_human_band_or_status = true;
    });
  };
  // First it holds still (no odometry yet), then, with odometry, it waits for a goal.
  ASSERT_TRUE(within(10.0, [&] {
    take_status();
    return saw_human_band_or_status && last_message.find("no goal") != std::string::npos;
  })) << last_message;
  // Waiting for a goal, it already publishes its costmaps (a viewer sees the map first, as with Nav2).
  std::uint32_t grid_cells = 0;
  ASSERT_TRUE(within(10.0, [&] {
    global_costmap.take_all([&](const nav_msgs_msg_dds__OccupancyGrid_& g) { grid_cells = g.data_._length; });
    return grid_cells > 0;
  })) << "no global costmap before the goal";

  // RViz2's "2D Goal Pose": 3 m along +x.
  char map[] = "map";
  geometry_msgs_msg_dds__PoseStamped_ goal{};
  goal.header_.frame_id_ = map;
  goal.pose_.position_ = {4.5, 2.0, 0.0};
  goal.pose_.orientation_ = hd::to_quaternion(0.0);
  cmd.take_all([](const geometry_msgs_msg_dds__Twist_&) {});
  const auto sent = Clock::now();
  ASSERT_TRUE(goal_writer.write(goal));
  double first_command_ms = -1.0;
  ASSERT_TRUE(within(10.0, [&] {
    cmd.take_all([&](const geometry_msgs_msg_dds__Twist_& t) {
      if (first_command_ms < 0.0 && std::hypot(t.linear_.x_, t.linear_.y_) > 1e-3)
        first_command_ms = std::chrono::duration<double, std::milli>(Clock::now() - sent).count();
    });
    return first_command_ms >= 0.0;
  })) << live.text();
  std::printf("goal on rt/goal_pose -> first non-zero rt/cmd_vel: %.1f ms\n", first_command_ms);
  RecordProperty("goal_to_first_command_ms", std::to_string(first_command_ms));

  // The base gets there.
  double x = 0.0, y = 0.0, speed = 1.0;
  const bool arrived = within(60.0, [&] {
    odom.take_all([&](const nav_msgs_msg_dds__Odometry_& o) {
      x = o.pose_.pose_.position_.x_;
      y = o.pose_.pose_.position_.y_;
      speed = std::hypot(o.twist_.twist_.linear_.x_, o.twist_.twist_.linear_.y_);
    });
    return std::hypot(x - 4.5, y - 2.0) < 0.25 && speed < 0.05;
  });
  ASSERT_TRUE(arrived) << "at (" << x << ", " << y << ")\n" << live.text();

  // The tracker stops: within stale_after_s (0.5 s) the planner reports stale humans.
  take_status();
  tracker.stop();
  const auto stopped = Clock::now();
  ASSERT_TRUE(within(5.0, [&] {
    take_status();
    return last_message.find("stale humans") != std::string::npos;
  })) << last_message;
  const double stale_after = std::chrono::duration<double>(Clock::now() - stopped).count();
  EXPECT_GE(stale_after, 0.3);  // not before the stale timeout (0.5 s after the last message, sent up to 0.1 s before the stop)
  std::printf("tracker stopped -> 'stale humans' in the status after %.2f s\n", stale_after);

  // A new goal; while the base is moving, SIGTERM: hanav live exits 0, the last command on
  // rt/cmd_vel is zero, and so is the base's (fake_pepper, like naoqi_driver2, keeps its last one).
  goal.pose_.position_ = {7.0, 2.0, 0.0};
  ASSERT_TRUE(goal_writer.write(goal));
  ASSERT_TRUE(within(20.0, [&] {
    odom.take_all([&](const nav_msgs_msg_dds__Odometry_& o) {
      speed = std::hypot(o.twist_.twist_.linear_.x_, o.twist_.twist_.linear_.y_);
    });
    return speed > 0.2;
  })) << live.text();
  ASSERT_EQ(live.stop(SIGTERM), 0) << live.text();
  geometry_msgs_msg_dds__Twist_ last{};
  last.linear_.x_ = std::nan("");
  within(1.0, [&] {
    cmd.take_all([&](const geometry_msgs_msg_dds__Twist_& t) { last = t; });
    return false;
  });
  EXPECT_EQ(last.linear_.x_, 0.0);
  EXPECT_EQ(last.linear_.y_, 0.0);
  EXPECT_EQ(last.angular_.z_, 0.0);
  const std::string report = live.text();
  EXPECT_NE(report.find("\"end\":\"SIGTERM\""), std::string::npos) << report;
  EXPECT_NE(report.find("\"overruns\":"), std::string::npos) << report;
  take_status();
  EXPECT_NE(last_message.find("hanav live stopped (SIGTERM)"), std::string::npos) << last_message;
  ASSERT_EQ(base.stop(SIGTERM), 0);
  EXPECT_NE(base.text().find("\"command\":[0,0,0]"), std::string::npos) << base.text();
}

TEST(Live, AKilledPlannerLeavesABaseWithACommandTimeoutStopped) {
  constexpr int kDomain = 121;
  const fs::path dir = fs::path(::testing::TempDir()) / "live_kill";
  fs::remove_all(dir);
  fs::create_directories(dir);
  Child base = Child::start({FAKE_PEPPER_BINARY, "--domain", std::to_string(kDomain), "--start", "1.5", "2.0", "0.0",
                             "--command-timeout", "0.5"},
                            dir / "fake_pepper");
  std::vector<std::string> args = live_command(kDomain);
  args.insert(args.end(), {"--goal", "7.0", "2.0", "0.0"});
  Child live = Child::start(args, dir / "live");
  hd::Participant viewer;
  ASSERT_TRUE(viewer.open(kDomain));
  hd::Reader<nav_msgs_msg_dds__Odometry_> odom;
  ASSERT_TRUE(odom.open(viewer, "rt/naoqi_driver/odom"));
  double speed = 0.0;
  const auto take = [&] {
    odom.take_all([&](const nav_msgs_msg_dds__Odometry_& o) { speed = std::hypot(o.twist_.twist_.linear_.x_, o.twist_.twist_.linear_.y_); });
  };
  ASSERT_TRUE(within(30.0, [&] {
    take();
    return speed > 0.2;
  })) << live.text();
  // SIGKILL: nothing is sent any more; the base's own timeout stops it.
  EXPECT_EQ(live.stop(SIGKILL), 128 + SIGKILL);
  EXPECT_TRUE(within(5.0, [&] {
    take();
    return speed < 1e-9;
  })) << speed;
  ASSERT_EQ(base.stop(SIGTERM), 0);
  EXPECT_NE(base.text().find("\"command\":[0,0,0]"), std::string::npos) << base.text();
}

}  // namespace
