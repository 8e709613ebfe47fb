// `dds_humans`: TrackedHumans on rt/tracked_humans become the world's humans; humans with a NaN
// pose, a huge velocity, a bad radius or an id used twice are left out and counted (the heading is
// the yaw of a quaternion of any length); a message in
// another frame is refused whole; no message for stale_after_s means no humans and
// kDeadlineExceeded, and a tracker that comes back (with reused ids) is taken as it is.
// Loopback only, domains 113-114 (tests/README.md).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "dds_humans_source.hpp"
#include "hanav/dds/ros_conversions.hpp"
#include "testing/dds_wait.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

namespace hd = hanav::dds;
using hanav::plugins::DdsHumansSource;

hanav_msgs_msg_dds__TrackedHuman_ person(int id, double x, double y, double vx) {
  hanav_msgs_msg_dds__TrackedHuman_ h{};
  h.id_ = id;
  h.pose_.position_ = {x, y, 0.0};
  h.pose_.orientation_ = {0.0, 0.0, 0.0, 1.0};
  h.velocity_.linear_ = {vx, 0.0, 0.0};
  h.radius_ = 0.3;
  return h;
}

struct Tracker {
  hd::Participant participant;
  hd::Writer<hanav_msgs_msg_dds__TrackedHumans_> writer;
  char frame[8] = "map";
  hanav::Status send(std::vector<hanav_msgs_msg_dds__TrackedHuman_> people, char* frame_id = nullptr, double stamp = 0.0) {
    hanav_msgs_msg_dds__TrackedHumans_ msg{};
    msg.header_.frame_id_ = frame_id != nullptr ? frame_id : frame;
    msg.header_.stamp_ = hd::to_time(stamp);
    msg.humans_._buffer = people.data();
    msg.humans_._length = msg.humans_._maximum = static_cast<std::uint32_t>(people.size());
    return writer.write(msg);
  }
};

TEST(DdsHumans, TrackedHumansBecomeTheWorldsAndBadOnesAreLeftOut) {
  hanav::testing::FakeHost host;
  DdsHumansSource source;
  ASSERT_TRUE(source.configure(
      hanav::testing::params_from_schema(DdsHumansSource::schema(), {{"domain", std::int64_t{113}}}), host));
  Tracker tracker;
  ASSERT_TRUE(tracker.participant.open(113));
  ASSERT_TRUE(tracker.writer.open(tracker.participant, "rt/tracked_humans"));
  ASSERT_TRUE(hanav::testing::within_5s([&] { return tracker.writer.matched_readers() > 0; }));

  hanav::WorldSnapshot world;
  world.humans.resize(3);  // the simulator's: replaced
  EXPECT_EQ(source.poll(0.0, world).code(), hanav::StatusCode::kDeadlineExceeded) << "nothing received yet";
  EXPECT_TRUE(world.humans.empty());

  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto bad_radius = person(6, 0.0, 0.0, 0.0);
  bad_radius.radius_ = 0.0;
  auto turned = person(5, 5.0, 5.0, 0.0);  // yaw 2.0 as a quaternion of length 3
  turned.pose_.orientation_ = {0.0, 0.0, 3.0 * std::sin(1.0), 3.0 * std::cos(1.0)};
  ASSERT_TRUE(tracker.send({person(1, 2.0, 3.0, 0.5), person(2, nan, 0.0, 0.0), person(3, 1.0, 1.0, 1e6),
                            person(4, 5.0, 5.0, 0.0), person(4, 6.0, 6.0, 0.0), bad_radius, person(0, 1.0, 1.0, 0.0),
                            turned}));
  hanav::Status status;
  ASSERT_TRUE(hanav::testing::within_5s([&] {
    status = source.poll(1.0, world);
    return source.messages() == 1;
  }));
  EXPECT_EQ(status.code(), hanav::StatusCode::kInvalidArgument) << status.message();
  ASSERT_EQ(world.humans.size(), 2u);
  EXPECT_EQ(world.humans[0].id, 1);
  EXPECT_EQ(world.humans[0].pose.x, 2.0);
  EXPECT_EQ(world.humans[0].velocity.vx, 0.5);
  EXPECT_EQ(world.humans[0].radius, 0.3);
  EXPECT_EQ(world.humans[0].state, hanav::HumanState::kUnknown) << "the policy assesses states";
  EXPECT_EQ(world.humans[0].stamp, 1.0);
  EXPECT_EQ(world.humans[1].id, 5) << "both humans with id 4 are left out";
  EXPECT_NEAR(world.humans[1].pose.theta, 2.0, 1e-12);
  EXPECT_EQ(source.rejected_humans(), 6);

  // The next polls without new data keep the humans until stale_after_s (0.5 s) has passed.
  EXPECT_TRUE(source.poll(1.4, world));
  EXPECT_EQ(world.humans.size(), 2u);
  const hanav::Status stale = source.poll(1.6, world);
  EXPECT_EQ(stale.code(), hanav::StatusCode::kDeadlineExceeded);
  EXPECT_EQ(stale.message(), "stale humans");
  EXPECT_TRUE(world.humans.empty());
  EXPECT_EQ(source.poll(0.9, world).code(), hanav::StatusCode::kDeadlineExceeded) << "a clock going back is no fresher";

  // Another frame: refused whole, the world stays without humans; the tracker restarts, ids reused.
  char odom[] = "odom";
  ASSERT_TRUE(tracker.send({person(1, 0.0, 0.0, 0.0)}, odom));
  ASSERT_TRUE(hanav::testing::within_5s([&] { return (source.poll(2.0, world), source.rejected_messages() == 1); }));
  EXPECT_TRUE(world.humans.empty());
  ASSERT_TRUE(tracker.send({person(1, 7.0, 0.0, 0.0)}));
  ASSERT_TRUE(hanav::testing::within_5s([&] { return source.poll(2.1, world) && world.humans.size() == 1; }));
  EXPECT_EQ(world.humans[0].pose.x, 7.0);
}

TEST(DdsHumans, StampsFromTheFutureOrFarPastAndASecondPublisherAreRefused) {
  hanav::testing::FakeHost host;
  DdsHumansSource source;
  ASSERT_TRUE(source.configure(
      hanav::testing::params_from_schema(DdsHumansSource::schema(), {{"domain", std::int64_t{114}}, {"stale_after_s", 0.5}}),
      host));
  Tracker first, second;
  ASSERT_TRUE(first.participant.open(114));
  ASSERT_TRUE(first.writer.open(first.participant, "rt/tracked_humans"));
  ASSERT_TRUE(second.participant.open(114));
  ASSERT_TRUE(second.writer.open(second.participant, "rt/tracked_humans"));
  ASSERT_TRUE(hanav::testing::within_5s([&] { return first.writer.matched_readers() > 0 && second.writer.matched_readers() > 0; }));
  hanav::WorldSnapshot world;
  hanav::Status status;
  const auto poll_until_rejected = [&](std::int64_t n, double now) {
    return hanav::testing::within_5s([&] {
      status = source.poll(now, world);
      return source.rejected_messages() >= n;
    });
  };
  // A minute ahead of this clock, an hour behind it: refused whole, nothing used.
  ASSERT_TRUE(first.send({person(1, 1.0, 1.0, 0.0)}, nullptr, hanav::dds::wall_seconds() + 60.0));
  ASSERT_TRUE(poll_until_rejected(1, 1.0));
  EXPECT_NE(status.message().find("future"), std::string::npos) << status.message();
  EXPECT_TRUE(world.humans.empty());
  ASSERT_TRUE(first.send({person(1, 1.0, 1.0, 0.0)}, nullptr, hanav::dds::wall_seconds() - 3600.0));
  ASSERT_TRUE(poll_until_rejected(2, 1.0));
  EXPECT_NE(status.message().find("far past"), std::string::npos) << status.message();
  EXPECT_TRUE(world.humans.empty());
  // Stamped now: used. Then a second tracker on the topic: its people are refused while the first talks.
  ASSERT_TRUE(first.send({person(1, 1.0, 1.0, 0.0)}, nullptr, hanav::dds::wall_seconds()));
  ASSERT_TRUE(hanav::testing::within_5s([&] {
    status = source.poll(1.0, world);
    return source.messages() == 1;
  }));
  EXPECT_TRUE(status) << status.message();
  ASSERT_EQ(world.humans.size(), 1u);
  ASSERT_TRUE(second.send({person(2, 4.0, 4.0, 0.0)}, nullptr, hanav::dds::wall_seconds()));
  ASSERT_TRUE(poll_until_rejected(3, 1.2));
  EXPECT_NE(status.message().find("second publisher"), std::string::npos) << status.message();
  ASSERT_EQ(world.humans.size(), 1u);
  EXPECT_EQ(world.humans[0].id, 1);
  // The first falls silent for longer than stale_after_s: the second one is followed.
  ASSERT_TRUE(second.send({person(2, 4.0, 4.0, 0.0)}, nullptr, hanav::dds::wall_seconds()));
  ASSERT_TRUE(hanav::testing::within_5s([&] {
    status = source.poll(2.0, world);
    return source.messages() == 2;
  }));
  EXPECT_TRUE(status) << status.message();
  ASSERT_EQ(world.humans.size(), 1u);
  EXPECT_EQ(world.humans[0].id, 2);
}

TEST(DdsHumans, BadParameters) {
  hanav::testing::FakeHost host;
  DdsHumansSource source;
  const hanav::Status s = source.configure(
      hanav::testing::params_from_schema(DdsHumansSource::schema(), {{"domain", std::int64_t{114}}, {"max_radius", 0.0}}), host);
  EXPECT_EQ(s.code(), hanav::StatusCode::kInvalidArgument);
}

}  // namespace
