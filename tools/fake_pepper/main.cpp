// fake_pepper: what naoqi_driver2 and Pepper's base look like on DDS (ecosystem.md §5.2, §5.4).
// Subscribes `rt/cmd_vel` (geometry_msgs/Twist; the latest command holds, as ALMotion.move: no
// command timeout unless --command-timeout), moves an omnidirectional base toward it within
// Pepper's move-config limits at 50 Hz (ALMotion's rate), and publishes `rt/naoqi_driver/odom`
// (nav_msgs/Odometry, frame odom, child base_link) at 15 Hz. Loopback only unless --config says
// otherwise. Stops on SIGINT/SIGTERM or after --duration, and prints its end state as one JSON line
// on standard output: {"x":..,"y":..,"yaw":..,"command":[vx,vy,wz],"commands":N}.
//
//   fake_pepper --domain 42 --start 1.0 2.0 0.0
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include "hanav/dds/dds.hpp"
#include "hanav/dds/ros_conversions.hpp"
#include "hanav/sdk/kinematics.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int /*signal*/) { g_stop = true; }


}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fake_pepper: Pepper's base and naoqi_driver2 on DDS (cmd_vel in, odometry out), for tests without a robot",
               "fake_pepper"};
  std::uint32_t domain = 0;
  std::string config;
  std::vector<double> start{0.0, 0.0, 0.0};
  std::string cmd_topic = "rt/cmd_vel";
  std::string odom_topic = "rt/naoqi_driver/odom";
  double odom_rate = 15.0;
  double command_timeout = 0.0;
  double duration = 0.0;
  hanav::sdk::PlanarLimits limits;
  app.add_option("--domain", domain, "DDS domain id")->check(CLI::Range(0u, hanav::dds::kMaxDomainId));
  app.add_option("--config", config, "Cyclone DDS configuration (XML or file://); default loopback only");
  app.add_option("--start", start, "initial odometry pose x y yaw (m, m, rad)")->expected(3);
  app.add_option("--cmd-topic", cmd_topic, "command topic")->capture_default_str();
  app.add_option("--odom-topic", odom_topic, "odometry topic")->capture_default_str();
  app.add_option("--odom-rate", odom_rate, "odometry rate (Hz)")->check(CLI::Range(1.0, 200.0))->capture_default_str();
  app.add_option("--max-vel-xy", limits.max_speed, "m/s")->check(CLI::Range(0.01, 10.0))->capture_default_str();
  app.add_option("--max-vel-theta", limits.max_turn_rate, "rad/s")->check(CLI::Range(0.01, 10.0))->capture_default_str();
  app.add_option("--max-acc-xy", limits.max_accel, "m/s^2")->check(CLI::Range(0.01, 10.0))->capture_default_str();
  app.add_option("--max-acc-theta", limits.max_turn_accel, "rad/s^2")->check(CLI::Range(0.01, 50.0))->capture_default_str();
  app.add_option("--command-timeout", command_timeout,
                 "stop when no command came for this long (s); 0: never, as naoqi_driver2")
      ->check(CLI::Range(0.0, 60.0));
  app.add_option("--duration", duration, "exit after this long (s); 0: run until SIGINT/SIGTERM")->check(CLI::Range(0.0, 1e6));
  CLI11_PARSE(app, argc, argv);

  hanav::dds::Participant participant;
  hanav::dds::Reader<geometry_msgs_msg_dds__Twist_> cmd;
  hanav::dds::Writer<nav_msgs_msg_dds__Odometry_> odom;
  hanav::Status s = participant.open(domain, config.empty() ? hanav::dds::kLoopbackConfig : std::string_view(config));
  if (s) s = cmd.open(participant, cmd_topic);
  if (s) s = odom.open(participant, odom_topic);
  if (!s) {
    fmt::print(stderr, "fake_pepper: {}\n", s.message());
    return 1;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  fmt::print(stderr, "fake_pepper: domain {}, {} -> {} at {} Hz\n", domain, cmd_topic, odom_topic, odom_rate);

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const auto tick = std::chrono::milliseconds(20);  // ALMotion runs at 50 Hz
  const double dt = 0.02;
  hanav::Pose2D pose{start[0], start[1], hanav::normalize_angle(start[2])};
  hanav::Twist2D velocity, command;
  long commands = 0;
  double last_command_at = 0.0;
  double next_odom = 0.0;
  auto next = t0;
  while (!g_stop) {
    next += tick;
    std::this_thread::sleep_until(next);
    const double t = std::chrono::duration<double>(Clock::now() - t0).count();
    if (duration > 0.0 && t >= duration) break;
    cmd.take_all([&](const geometry_msgs_msg_dds__Twist_& m) {
      const hanav::Twist2D c{m.linear_.x_, m.linear_.y_, m.angular_.z_};
      command = hanav::sdk::finite(c) ? c : hanav::Twist2D{};  // ALMotion ignores what it cannot use
      last_command_at = t;
      ++commands;
    });
    if (command_timeout > 0.0 && t - last_command_at > command_timeout) command = {};
    velocity = hanav::sdk::approach_twist(velocity, command, limits, dt);
    pose = hanav::sdk::integrate_twist(pose, velocity, dt);
    if (t + 1e-9 >= next_odom) {
      next_odom += 1.0 / odom_rate;
      nav_msgs_msg_dds__Odometry_ msg{};
      const double wall = hanav::dds::wall_seconds();
      msg.header_.stamp_ = hanav::dds::to_time(wall);
      msg.header_.frame_id_ = const_cast<char*>("odom");
      msg.child_frame_id_ = const_cast<char*>("base_link");
      msg.pose_.pose_ = hanav::dds::to_pose(pose);
      msg.twist_.twist_ = hanav::dds::to_twist(velocity);
      (void)odom.write(msg);
    }
  }
  // The last command received is what the base would go on doing (naoqi_driver2 has no timeout).
  fmt::print("{{\"x\":{:.6f},\"y\":{:.6f},\"yaw\":{:.6f},\"command\":[{},{},{}],\"commands\":{}}}\n", pose.x, pose.y, pose.theta,
             command.vx, command.vy, command.omega, commands);
  std::fflush(stdout);
  return 0;
}
