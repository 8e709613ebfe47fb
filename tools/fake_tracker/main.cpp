// fake_tracker: N people walking back and forth on parallel lines, published as
// hanav_msgs/TrackedHumans on rt/tracked_humans at --rate Hz (the paper's OptiTrack ran at 10 Hz),
// frame `map`, ids 1..N. Person i walks along x from --x0 to --x1 at y = --y0 + i * --spacing with
// speed --speed, turning at the ends. Loopback only unless --config. Stops on SIGINT/SIGTERM or
// after --duration.
//
//   fake_tracker --domain 42 --humans 10 --x0 0 --x1 8 --y0 10 --spacing 0.8
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <thread>
#include <vector>

#include "hanav/dds/dds.hpp"
#include "hanav/dds/ros_conversions.hpp"

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int /*signal*/) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fake_tracker: walking people on rt/tracked_humans, for hanav live without a tracker", "fake_tracker"};
  std::uint32_t domain = 0;
  std::string config;
  std::string topic = "rt/tracked_humans";
  int humans = 1;
  double rate = 10.0, x0 = 0.0, x1 = 5.0, y0 = 0.0, spacing = 1.0, speed = 1.0, duration = 0.0, radius = 0.3;
  app.add_option("--domain", domain, "DDS domain id")->check(CLI::Range(0u, hanav::dds::kMaxDomainId));
  app.add_option("--config", config, "Cyclone DDS configuration (XML or file://); default loopback only");
  app.add_option("--topic", topic, "topic")->capture_default_str();
  app.add_option("--humans", humans, "how many people")->check(CLI::Range(0, 256))->capture_default_str();
  app.add_option("--rate", rate, "messages per second")->check(CLI::Range(0.5, 200.0))->capture_default_str();
  app.add_option("--x0", x0, "start of each walk (m)")->capture_default_str();
  app.add_option("--x1", x1, "end of each walk (m)")->capture_default_str();
  app.add_option("--y0", y0, "y of person 1 (m)")->capture_default_str();
  app.add_option("--spacing", spacing, "y between people (m)")->capture_default_str();
  app.add_option("--speed", speed, "walking speed (m/s); 0: standing")->check(CLI::Range(0.0, 3.0))->capture_default_str();
  app.add_option("--radius", radius, "body radius (m)")->check(CLI::Range(0.05, 1.0))->capture_default_str();
  app.add_option("--duration", duration, "exit after this long (s); 0: until SIGINT/SIGTERM")->check(CLI::Range(0.0, 1e6));
  CLI11_PARSE(app, argc, argv);

  hanav::dds::Participant participant;
  hanav::dds::Writer<hanav_msgs_msg_dds__TrackedHumans_> writer;
  hanav::Status s = participant.open(domain, config.empty() ? hanav::dds::kLoopbackConfig : std::string_view(config));
  if (s) s = writer.open(participant, topic);
  if (!s) {
    fmt::print(stderr, "fake_tracker: {}\n", s.message());
    return 1;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  fmt::print(stderr, "fake_tracker: {} people on {} (domain {}) at {} Hz\n", humans, topic, domain, rate);
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
  std::vector<hanav_msgs_msg_dds__TrackedHuman_> people(static_cast<std::size_t>(humans));
  const double length = std::abs(x1 - x0);
  char frame[] = "map";
  for (long k = 0; !g_stop; ++k) {
    std::this_thread::sleep_until(t0 + period * k);
    const double t = std::chrono::duration<double>(Clock::now() - t0).count();
    if (duration > 0.0 && t >= duration) break;
    for (int i = 0; i < humans; ++i) {
      // Back and forth: the distance walked folded into [0, length]; people start staggered.
      const double walked = speed * t + 0.37 * i * length;
      const double lap = length > 0.0 ? std::fmod(walked, 2.0 * length) : 0.0;
      const bool forth = lap <= length;
      const double along = forth ? lap : 2.0 * length - lap;
      const double dir = (x1 >= x0 ? 1.0 : -1.0) * (forth ? 1.0 : -1.0);
      hanav_msgs_msg_dds__TrackedHuman_& h = people[static_cast<std::size_t>(i)];
      h = {};
      h.id_ = i + 1;
      h.pose_ = hanav::dds::to_pose({x0 + (x1 >= x0 ? along : -along), y0 + i * spacing, dir > 0 ? 0.0 : 3.141592653589793});
      h.velocity_.linear_.x_ = speed * dir;
      h.radius_ = radius;
      h.state_ = speed > 0.0 ? 2 : 1;
    }
    hanav_msgs_msg_dds__TrackedHumans_ msg{};
    msg.header_.stamp_ = hanav::dds::to_time(hanav::dds::wall_seconds());
    msg.header_.frame_id_ = frame;
    msg.humans_._buffer = people.data();
    msg.humans_._length = msg.humans_._maximum = static_cast<std::uint32_t>(people.size());
    (void)writer.write(msg);
  }
  return 0;
}
