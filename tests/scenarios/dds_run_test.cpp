// `hanav run` publishing on DDS (issue #11): a separate `hanav run` process with a `dds_publisher`
// sink added to the cohan pipeline (`--set pipeline.nodes.publish...`) drives the narrow corridor,
// and this process reads rt/cmd_vel and rt/hanav/status as a ROS 2 node would: the types match, the
// commands received are the commands the run logged (steps.csv), and the status carries the modes.
// Loopback only, domain 108 (tests/README.md).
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
  ASSERT_TRUE(cmd.open(viewer, "rt/cmd_vel", qos));
  ASSERT_TRUE(status.open(viewer, "rt/hanav/status", qos));

  const fs::path out = fs::path(::testing::TempDir()) / "dds_run";
  fs::remove_all(out);
  std::atomic<bool> done{false};
  hanav::testing::CliResult result;
  std::thread run([&] {
    result = run_hanav("run " + kSource + "/configs/scenarios/narrow_corridor.yaml --pipeline " + kSource +
                       "/configs/pipelines/cohan.yaml --set pipeline.nodes.publish.kind=sink"
                       " --set pipeline.nodes.publish.plugin=dds_publisher --set pipeline.nodes.publish.params.domain=108"
                       " --out " + out.string());
    done = true;
  });
  std::vector<Command> commands;
  std::set<std::string> modes;
  int statuses = 0, matched = 0;
  const auto take_all = [&] {
    while (cmd.take([&](const geometry_msgs_msg_dds__Twist_& t) { commands.push_back({t.linear_.x_, t.linear_.y_, t.angular_.z_}); }) > 0) {
    }
    while (status.take([&](const hanav_msgs_msg_dds__PlannerStatus_& s) {
      modes.insert(s.mode_);
      ++statuses;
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
  ASSERT_GT(commands.size(), 100u) << "of " << logged.size() << " steps";
  std::size_t at = 0;
  for (const Command& c : commands) {
    while (at < logged.size() && !(std::abs(logged[at].vx - c.vx) < 2e-6 && std::abs(logged[at].vy - c.vy) < 2e-6 &&
                                   std::abs(logged[at].omega - c.omega) < 2e-6)) {
      ++at;
    }
    ASSERT_LT(at, logged.size()) << "command (" << c.vx << ", " << c.vy << ", " << c.omega << ") not in steps.csv order";
  }
  EXPECT_GT(statuses, 100);
  EXPECT_TRUE(modes.contains("DualBand")) << "the run bands the human";
  for (const std::string& m : modes) EXPECT_TRUE(m == "SingleBand" || m == "DualBand" || m == "VelObs" || m == "Backoff") << m;
}

}  // namespace
