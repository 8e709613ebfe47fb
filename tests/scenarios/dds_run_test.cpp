// `hanav run` publishing on DDS (issue #11): a separate `hanav run` process with a `dds_publisher`
// sink added to the cohan pipeline (`--set pipeline.nodes.publish...`, waiting for this process's
// readers before the first cycle) drives the narrow corridor, and this process reads every topic as
// a ROS 2 node would: the types match, nearly every cycle arrives, the commands are the commands the
// run logged (steps.csv) in order, the plans lead from the robot to the goal, the human's band is a
// coloured line, and the status carries the modes.
// And a goal sent on rt/goal_pose (as RViz2's "2D Goal Pose") to a `hanav run` with a `dds_goal`
// source node (waiting for this process's writer) replaces the scenario's goal: the robot ends there.
// Loopback only, domains 108 and 115 (tests/README.md).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../unit/cli_support.hpp"
#include "hanav/dds/dds.hpp"

namespace fs = std::filesystem;
using hanav::testing::run_hanav;

namespace {

const std::string kSource = HANAV_SOURCE_DIR;

struct Command {
  double vx, vy, omega;
};

TEST(DdsRun, AnotherProcessReadsTheCommandsAndModesOfARun) {
  namespace hd = hanav::dds;
  hd::Participant viewer;
  ASSERT_TRUE(viewer.open(108));
  const hd::QosProfile qos{true, 1000, false};  // reliable as the writer; a deep local history
  hd::Reader<geometry_msgs_msg_dds__Twist_> cmd;
  hd::Reader<hanav_msgs_msg_dds__PlannerStatus_> status;
  hd::Reader<nav_msgs_msg_dds__Path_> local, global;
  hd::Reader<visualization_msgs_msg_dds__MarkerArray_> humans;
  ASSERT_TRUE(cmd.open(viewer, "rt/hanav/cmd_vel", qos));
  ASSERT_TRUE(status.open(viewer, "rt/hanav/status", qos));
  ASSERT_TRUE(local.open(viewer, "rt/hanav/local_plan", qos));
  ASSERT_TRUE(global.open(viewer, "rt/hanav/global_plan", qos));
  ASSERT_TRUE(humans.open(viewer, "rt/hanav/human_plans", qos));

  const fs::path out = fs::path(::testing::TempDir()) / "dds_run";
  fs::remove_all(out);
  std::atomic<bool> done{false};
  hanav::testing::CliResult result;
  std::thread run([&] {
    result = run_hanav("run " + kSource + "/configs/scenarios/narrow_corridor.yaml --pipeline " + kSource +
                       "/configs/pipelines/cohan.yaml --set pipeline.nodes.publish.kind=sink"
                       " --set pipeline.nodes.publish.plugin=dds_publisher --set pipeline.nodes.publish.params.domain=108"
                       " --set pipeline.nodes.publish.params.wait_for_readers_s=20"
                       " --out " + out.string());
    done = true;
  });
  std::vector<Command> commands;
  std::set<std::string> modes;
  int statuses = 0, matched = 0, local_plans = 0, global_plans = 0, human_lines = 0, coloured_lines = 0;
  double first_local_x = std::nan(""), last_global_x = std::nan("");
  const auto take_all = [&] {
    while (cmd.take([&](const geometry_msgs_msg_dds__Twist_& t) { commands.push_back({t.linear_.x_, t.linear_.y_, t.angular_.z_}); }) > 0) {
    }
    while (status.take([&](const hanav_msgs_msg_dds__PlannerStatus_& s) {
      modes.insert(s.mode_);
      ++statuses;
    }) > 0) {
    }
    while (local.take([&](const nav_msgs_msg_dds__Path_& p) {
      if (p.poses_._length > 0 && std::isnan(first_local_x)) first_local_x = p.poses_._buffer[0].pose_.position_.x_;
      ++local_plans;
    }) > 0) {
    }
    while (global.take([&](const nav_msgs_msg_dds__Path_& p) {
      if (p.poses_._length > 0) last_global_x = p.poses_._buffer[p.poses_._length - 1].pose_.position_.x_;
      ++global_plans;
    }) > 0) {
    }
    while (humans.take([&](const visualization_msgs_msg_dds__MarkerArray_& a) {
      for (std::uint32_t i = 1; i < a.markers_._length; ++i) {
        const auto& m = a.markers_._buffer[i];
        ++human_lines;
        if (m.id_ == 1 && m.colors_._length == m.points_._length && m.points_._length >= 2 &&
            m.colors_._buffer[0].r_ != m.colors_._buffer[m.colors_._length - 1].r_) {
          ++coloured_lines;
        }
      }
    }) > 0) {
    }
  };
  while (!done) {
    matched = std::max(matched, cmd.matched_writers());
    take_all();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  run.join();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  take_all();
  ASSERT_EQ(result.exit_code, 0) << result.out;
  EXPECT_EQ(matched, 1) << "one writer of rt/cmd_vel (geometry_msgs::msg::dds_::Twist_) matched";

  // Every command received is one the run logged (steps.csv prints %.6f), in the run's order.
  std::ifstream steps(out / "steps.csv");
  std::string line;
  std::getline(steps, line);  // t,x,y,theta,vx,vy,omega,cmd_vx,cmd_vy,cmd_omega,mode
  std::vector<Command> logged;
  while (std::getline(steps, line)) {
    std::stringstream row(line);
    std::string cell[10];
    for (std::string& c : cell) std::getline(row, c, ',');
    logged.push_back({std::stod(cell[7]), std::stod(cell[8]), std::stod(cell[9])});
  }
  // timing.csv has one row per cycle: nearly all of them arrive (the writer waited for us).
  std::ifstream timing(out / "timing.csv");
  std::size_t cycles = 0;
  for (std::getline(timing, line); std::getline(timing, line);) ++cycles;
  ASSERT_GT(cycles, 300u);
  EXPECT_GE(commands.size(), cycles * 9 / 10) << "of " << cycles << " cycles";
  std::size_t at = 0;
  for (const Command& c : commands) {
    while (at < logged.size() && !(std::abs(logged[at].vx - c.vx) < 2e-6 && std::abs(logged[at].vy - c.vy) < 2e-6 &&
                                   std::abs(logged[at].omega - c.omega) < 2e-6)) {
      ++at;
    }
    ASSERT_LT(at, logged.size()) << "command (" << c.vx << ", " << c.vy << ", " << c.omega << ") not in steps.csv order";
  }
  EXPECT_GE(statuses, static_cast<int>(cycles * 9 / 10));
  EXPECT_GE(local_plans, static_cast<int>(cycles * 9 / 10));
  // The global path is published when it changed: every re-plan (2 s), not every cycle.
  EXPECT_GE(global_plans, 2);
  EXPECT_LT(global_plans, static_cast<int>(cycles / 2));
  EXPECT_NEAR(first_local_x, 2.0, 0.2) << "the first band starts at the robot (configs/scenarios/narrow_corridor.yaml)";
  EXPECT_NEAR(last_global_x, 18.0, 0.1) << "the global path ends at the goal";
  EXPECT_GT(human_lines, 0);
  EXPECT_GT(coloured_lines, 0) << "human 1's band, coloured by time";
  EXPECT_TRUE(modes.contains("DualBand")) << "the run bands the human";
  for (const std::string& m : modes) EXPECT_TRUE(m == "SingleBand" || m == "DualBand" || m == "VelObs" || m == "Backoff") << m;
}

TEST(DdsRun, AGoalOnGoalPoseTakesTheRobotThere) {
  namespace hd = hanav::dds;
  hd::Participant rviz;
  ASSERT_TRUE(rviz.open(115));
  hd::Writer<geometry_msgs_msg_dds__PoseStamped_> writer;
  ASSERT_TRUE(writer.open(rviz, "rt/goal_pose"));
  const fs::path out = fs::path(::testing::TempDir()) / "dds_goal_run";
  fs::remove_all(out);
  std::atomic<bool> done{false};
  hanav::testing::CliResult result;
  std::thread run([&] {
    result = run_hanav("run " + kSource + "/configs/scenarios/open_space.yaml --pipeline " + kSource +
                       "/configs/pipelines/cohan.yaml --set pipeline.nodes.goal_in.kind=source"
                       " --set pipeline.nodes.goal_in.plugin=dds_goal --set pipeline.nodes.goal_in.params.domain=115"
                       " --set pipeline.nodes.goal_in.params.wait_for_writers_s=20"
                       " --out " + out.string());
    done = true;
  });
  char map[] = "map";
  geometry_msgs_msg_dds__PoseStamped_ goal{};
  goal.header_.frame_id_ = map;
  goal.pose_.position_ = {6.0, 10.0, 0.0};  // the scenario's goal is (12, 6)
  goal.pose_.orientation_ = {0.0, 0.0, std::sin(0.25 * 3.141592653589793), std::cos(0.25 * 3.141592653589793)};
  bool written = true;
  while (!done) {  // volatile: repeat until the run has it, as a user clicking again would
    written = written && writer.write(goal).is_ok();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  run.join();
  EXPECT_TRUE(written);
  // The scenario's goal is never reached, so `expect: success` fails: exit 1, the run complete.
  EXPECT_EQ(result.exit_code, 1) << result.out;
  std::ifstream steps(out / "steps.csv");
  std::string line, last;
  while (std::getline(steps, line)) last = line;
  std::stringstream row(last);
  std::string cell[4];
  for (std::string& c : cell) std::getline(row, c, ',');
  EXPECT_NEAR(std::stod(cell[1]), 6.0, 0.25) << last;
  EXPECT_NEAR(std::stod(cell[2]), 10.0, 0.25) << last;
  EXPECT_NEAR(std::stod(cell[3]), 1.5707963267948966, 0.15) << last;  // the goal's heading, within the yaw tolerance
}

}  // namespace
