// `dds_publisher`: one consumed cycle arrives on every topic, field for field, at a reader in another
// participant (ROS 2 type names and default QoS; the command on rt/hanav/cmd_vel, not the base's
// rt/cmd_vel); empty topic names turn topics off; bad parameters and consume-before-configure are
// refused; costmaps are published when they change, at most once per costmap_period_s, with Nav2's
// cost translation, and a late reader gets the last one (transient local); the publishing thread
// writes a copy taken at consume, in cycle order, and flush waits for it; `stamps: wall` stamps
// with this machine's clock. Loopback only, domains
// 105-107, 122 and 126 (tests/README.md).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "dds_publisher_sink.hpp"
#include "hanav/dds/dds.hpp"
#include "hanav/dds/ros_conversions.hpp"
#include "testing/dds_wait.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

namespace hd = hanav::dds;
using hanav::plugins::DdsPublisherSink;

using hanav::testing::take_within_5s;

template <class T>
bool matched_within_5s(const hd::Reader<T>& reader) {
  return hanav::testing::within_5s([&] { return reader.matched_writers() > 0; });
}

struct Cycle {
  hanav::Path global{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {2.0, 1.0, 1.5707963267948966}};
  hanav::TimedPath band{{{0.0, 0.0, 0.0}, {}, 0.0}, {{0.3, 0.0, 0.1}, {}, 0.5}, {{0.6, 0.1, 0.2}, {}, 1.0}};
  std::vector<hanav::HumanPrediction> humans{
      {4, {{{5.0, 0.0, 3.1}, {}, 0.0}, {{4.5, 0.0, 3.1}, {}, 2.5}, {{4.0, 0.0, 3.1}, {}, 5.0}}},
      {9, {{{1.0, 3.0, -1.5}, {}, 0.0}, {{1.0, 2.0, -1.5}, {}, 1.0}}},
      {11, {{{7.0, 7.0, 0.0}, {}, 0.0}}}};  // one point: no LINE_STRIP
  std::vector<int> banded{4, 9};
  hanav::CycleOutput out;
  Cycle() {
    out.time = 12.25;
    out.command = {0.4, -0.1, 0.3};
    out.mode = hanav::PlanningMode::kDualBand;
    out.global_path = &global;
    out.robot_trajectory = &band;
    out.human_trajectories = humans;
    out.banded_humans = banded;
    out.mode_reason = "DualBand: humans 4, 9 visible within 10 m";
    out.solve_time_ms = 3.5;
    out.solver_iterations = 17;
    out.overruns = 2;
    out.sources = "humans: stale humans (last 0.8 s ago)";
    out.driver = "pepper: watchdog: no plan for 0.6 s, zero sent";
  }
};

hanav::Params params(std::initializer_list<hanav::testing::ParamOverride> overrides) {
  return hanav::testing::params_from_schema(DdsPublisherSink::schema(), overrides);
}

TEST(DdsPublisher, EveryTopicCarriesTheCycle) {
  hanav::testing::FakeHost host;
  DdsPublisherSink sink;
  ASSERT_TRUE(sink.configure(params({{"domain", std::int64_t{105}}}), host));

  hd::Participant viewer;
  ASSERT_TRUE(viewer.open(105));
  hd::Reader<geometry_msgs_msg_dds__Twist_> cmd;
  hd::Reader<nav_msgs_msg_dds__Path_> local, global;
  hd::Reader<visualization_msgs_msg_dds__MarkerArray_> humans;
  hd::Reader<hanav_msgs_msg_dds__PlannerStatus_> status;
  ASSERT_TRUE(cmd.open(viewer, "rt/hanav/cmd_vel"));
  ASSERT_TRUE(local.open(viewer, "rt/hanav/local_plan"));
  ASSERT_TRUE(global.open(viewer, "rt/hanav/global_plan"));
  ASSERT_TRUE(humans.open(viewer, "rt/hanav/human_plans"));
  ASSERT_TRUE(status.open(viewer, "rt/hanav/status"));
  ASSERT_TRUE(matched_within_5s(cmd) && matched_within_5s(local) && matched_within_5s(global) &&
              matched_within_5s(humans) && matched_within_5s(status));

  Cycle c;
  ASSERT_TRUE(sink.consume(c.out));
  // The publishing thread writes a copy: the runner may reuse its buffers as soon as consume returns.
  c.band[1].pose.x = 99.0;
  c.global[2].y = 99.0;
  c.humans[0].path[2].pose.x = 99.0;
  c.out.command.vx = 9.0;
  c.out.mode_reason = "changed after consume";
  EXPECT_TRUE(sink.flush()) << "flush waits until the frame is written";
  EXPECT_EQ(sink.cycles_published(), 1);
  EXPECT_EQ(sink.failed_writes(), 0);
  EXPECT_EQ(sink.dropped_cycles(), 0);

  ASSERT_TRUE(take_within_5s(cmd, [&](const geometry_msgs_msg_dds__Twist_& t) {
    EXPECT_EQ(t.linear_.x_, 0.4);
    EXPECT_EQ(t.linear_.y_, -0.1);
    EXPECT_EQ(t.angular_.z_, 0.3);
  }));
  ASSERT_TRUE(take_within_5s(local, [&](const nav_msgs_msg_dds__Path_& p) {
    EXPECT_STREQ(p.header_.frame_id_, "map");
    EXPECT_EQ(p.header_.stamp_.sec_, 12);
    EXPECT_EQ(p.header_.stamp_.nanosec_, 250000000u);
    ASSERT_EQ(p.poses_._length, 3u);
    EXPECT_EQ(p.poses_._buffer[1].pose_.position_.x_, 0.3);
    EXPECT_EQ(p.poses_._buffer[2].header_.stamp_.sec_, 13);  // 12.25 + 1.0
    EXPECT_EQ(p.poses_._buffer[2].header_.stamp_.nanosec_, 250000000u);
    EXPECT_NEAR(p.poses_._buffer[2].pose_.orientation_.z_, std::sin(0.1), 1e-12);
    EXPECT_NEAR(p.poses_._buffer[2].pose_.orientation_.w_, std::cos(0.1), 1e-12);
  }));
  ASSERT_TRUE(take_within_5s(global, [&](const nav_msgs_msg_dds__Path_& p) {
    ASSERT_EQ(p.poses_._length, 3u);
    EXPECT_EQ(p.poses_._buffer[2].pose_.position_.y_, 1.0);
    EXPECT_NEAR(p.poses_._buffer[2].pose_.orientation_.z_, std::sqrt(0.5), 1e-12);
  }));
  ASSERT_TRUE(take_within_5s(humans, [&](const visualization_msgs_msg_dds__MarkerArray_& a) {
    ASSERT_EQ(a.markers_._length, 3u);
    EXPECT_EQ(a.markers_._buffer[0].action_, 3);  // DELETEALL
    const visualization_msgs_msg_dds__Marker_& m = a.markers_._buffer[1];
    EXPECT_EQ(m.id_, 4);
    EXPECT_EQ(m.type_, 4);  // LINE_STRIP
    EXPECT_STREQ(m.ns_, "human_plans");
    ASSERT_EQ(m.points_._length, 3u);
    ASSERT_EQ(m.colors_._length, 3u);
    EXPECT_EQ(m.points_._buffer[2].x_, 4.0);
    // time as colour: now is dark blue, 5 s ahead (colour_span_s) is yellow
    EXPECT_LT(m.colors_._buffer[0].g_, 0.1f);
    EXPECT_GT(m.colors_._buffer[2].r_, 0.9f);
    EXPECT_GT(m.colors_._buffer[2].g_, 0.8f);
    EXPECT_EQ(a.markers_._buffer[2].id_, 9);
    EXPECT_EQ(a.markers_._buffer[2].points_._length, 2u);
  }));
  ASSERT_TRUE(take_within_5s(status, [&](const hanav_msgs_msg_dds__PlannerStatus_& s) {
    EXPECT_STREQ(s.mode_, "DualBand");
    EXPECT_STREQ(s.status_, "ok");
    EXPECT_STREQ(s.message_,
                 "DualBand: humans 4, 9 visible within 10 m | sources: humans: stale humans (last 0.8 s ago) | driver: "
                 "pepper: watchdog: no plan for 0.6 s, zero sent");
    ASSERT_EQ(s.banded_human_ids_._length, 2u);
    EXPECT_EQ(s.banded_human_ids_._buffer[1], 9);
    EXPECT_EQ(s.cycle_time_ms_, 3.5);
    EXPECT_EQ(s.solver_iterations_, 17);
    EXPECT_EQ(s.overruns_, 2u);
  }));
}

TEST(DdsPublisher, AFailedCycleSaysWhyAndEmptyTopicsAreOff) {
  hanav::testing::FakeHost host;
  DdsPublisherSink sink;
  ASSERT_TRUE(sink.configure(params({{"domain", std::int64_t{106}},
                                     {"cmd_vel_topic", std::string()},
                                     {"local_plan_topic", std::string()},
                                     {"human_plans_topic", std::string()}}),
                             host));
  hd::Participant viewer;
  ASSERT_TRUE(viewer.open(106));
  hd::Reader<geometry_msgs_msg_dds__Twist_> cmd;
  hd::Reader<nav_msgs_msg_dds__Path_> global;
  hd::Reader<hanav_msgs_msg_dds__PlannerStatus_> status;
  ASSERT_TRUE(cmd.open(viewer, "rt/hanav/cmd_vel"));
  ASSERT_TRUE(global.open(viewer, "rt/hanav/global_plan"));
  ASSERT_TRUE(status.open(viewer, "rt/hanav/status"));
  ASSERT_TRUE(matched_within_5s(global) && matched_within_5s(status));
  EXPECT_EQ(cmd.matched_writers(), 0) << "cmd_vel_topic is empty: no writer";

  Cycle c;
  c.out.status = hanav::Status::no_solution("no path from start to goal");
  c.out.global_path = nullptr;
  c.out.command = {};
  c.out.sources = {};
  c.out.driver = {};  // all healthy: the message is the status's alone
  ASSERT_TRUE(sink.consume(c.out));
  ASSERT_TRUE(take_within_5s(status, [&](const hanav_msgs_msg_dds__PlannerStatus_& s) {
    EXPECT_STREQ(s.status_, "no_solution");
    EXPECT_STREQ(s.message_, "no path from start to goal");
  }));
  ASSERT_TRUE(take_within_5s(global, [&](const nav_msgs_msg_dds__Path_& p) { EXPECT_EQ(p.poses_._length, 0u); }));

  // Cycles in a burst leave in their order; flush returns when the last is written.
  c.out.status = hanav::Status::ok();
  for (int i = 1; i <= 8; ++i) {
    c.out.time = 20.0 + i;
    ASSERT_TRUE(sink.consume(c.out));
  }
  ASSERT_TRUE(sink.flush());
  EXPECT_EQ(sink.cycles_published(), 9);
  std::vector<std::int32_t> seconds;
  ASSERT_TRUE(hanav::testing::within_5s([&] {
    status.take_all([&](const hanav_msgs_msg_dds__PlannerStatus_& s) { seconds.push_back(s.header_.stamp_.sec_); });
    return seconds.size() >= 8;
  }));
  EXPECT_EQ(seconds, (std::vector<std::int32_t>{21, 22, 23, 24, 25, 26, 27, 28}));
}

TEST(DdsPublisher, CostmapsArePublishedOnChangeAndKeptForLateReaders) {
  hanav::testing::FakeHost host;
  DdsPublisherSink sink;
  ASSERT_TRUE(sink.configure(params({{"domain", std::int64_t{122}}, {"costmap_period_s", 1.0}}), host));
  hanav::GridGeometry g;
  g.size_x = 4;
  g.size_y = 2;
  g.resolution = 0.5;
  g.origin_x = -1.0;
  g.origin_y = 2.0;
  hanav::Costmap map(g);
  const std::uint8_t costs[8] = {0, 1, 128, 252, 253, 254, 255, 0};
  for (unsigned i = 0; i < 8; ++i) map.set(i % 4, i / 4, costs[i]);
  std::vector<hanav::CostmapSnapshot> snapshots{{"local_costmap", &map, 1}};
  Cycle c;
  c.out.costmaps = snapshots;
  c.out.time = 10.0;
  ASSERT_TRUE(sink.consume(c.out));  // before any reader: kept by the writer (transient local)

  hd::Participant viewer;
  ASSERT_TRUE(viewer.open(122));
  hd::Reader<nav_msgs_msg_dds__OccupancyGrid_> grid;
  ASSERT_TRUE(grid.open(viewer, "rt/hanav/local_costmap", hd::QosProfile::latched()));
  ASSERT_TRUE(take_within_5s(grid, [&](const nav_msgs_msg_dds__OccupancyGrid_& m) {
    EXPECT_EQ(m.info_.width_, 4u);
    EXPECT_EQ(m.info_.height_, 2u);
    EXPECT_FLOAT_EQ(m.info_.resolution_, 0.5f);
    EXPECT_EQ(m.info_.origin_.position_.x_, -1.0);
    EXPECT_EQ(m.info_.origin_.position_.y_, 2.0);
    EXPECT_STREQ(m.header_.frame_id_, "map");
    ASSERT_EQ(m.data_._length, 8u);
    const std::int8_t expected[8] = {0, 1, 50, 98, 99, 100, -1, 0};  // Nav2: 1 + 97 (c - 1) / 251
    for (int i = 0; i < 8; ++i) EXPECT_EQ(m.data_._buffer[i], expected[i]) << "cell " << i;
  })) << "a late reader gets the last costmap";

  // Same version: nothing new. A new version within the period: held back; after it: published.
  int received = 0;
  const auto drain = [&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    grid.take_all([&](const nav_msgs_msg_dds__OccupancyGrid_&) { ++received; });
  };
  c.out.time = 10.5;
  ASSERT_TRUE(sink.consume(c.out));
  snapshots[0].version = 2;
  c.out.time = 10.7;
  ASSERT_TRUE(sink.consume(c.out));
  drain();
  EXPECT_EQ(received, 0);
  c.out.time = 11.0;
  map.set(0, 0, 254);
  ASSERT_TRUE(sink.consume(c.out));
  ASSERT_TRUE(take_within_5s(grid, [&](const nav_msgs_msg_dds__OccupancyGrid_& m) { EXPECT_EQ(m.data_._buffer[0], 100); }));
}

TEST(DdsPublisher, WallStampsAreThisMachinesClock) {
  hanav::testing::FakeHost host;
  DdsPublisherSink sink;
  ASSERT_TRUE(sink.configure(params({{"domain", std::int64_t{126}}, {"stamps", std::string("wall")}}), host));
  hd::Participant viewer;
  ASSERT_TRUE(viewer.open(126));
  hd::Reader<nav_msgs_msg_dds__Path_> local;
  ASSERT_TRUE(local.open(viewer, "rt/hanav/local_plan"));
  ASSERT_TRUE(matched_within_5s(local));
  Cycle c;  // cycle time 12.25 s: not what is stamped
  const double before = hanav::dds::wall_seconds();
  ASSERT_TRUE(sink.consume(c.out));
  ASSERT_TRUE(sink.flush());
  const double after = hanav::dds::wall_seconds();
  ASSERT_TRUE(take_within_5s(local, [&](const nav_msgs_msg_dds__Path_& p) {
    const auto seconds = [](const builtin_interfaces_msg_dds__Time_& t) { return t.sec_ + 1e-9 * t.nanosec_; };
    EXPECT_GE(seconds(p.header_.stamp_), before - 1e-3);
    EXPECT_LE(seconds(p.header_.stamp_), after + 1e-3);
    ASSERT_EQ(p.poses_._length, 3u);
    EXPECT_NEAR(seconds(p.poses_._buffer[2].header_.stamp_) - seconds(p.header_.stamp_), 1.0, 1e-6) << "+ t along the band";
  }));
}

TEST(DdsPublisher, BadParametersAndConsumeBeforeConfigureAreRefused) {
  hanav::testing::FakeHost host;
  DdsPublisherSink unconfigured;
  Cycle c;
  EXPECT_EQ(unconfigured.consume(c.out).code(), hanav::StatusCode::kFailedPrecondition);

  DdsPublisherSink bad_domain;
  const hanav::Status s = bad_domain.configure(params({{"domain", std::int64_t{231}}}), host);
  EXPECT_EQ(s.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("domain"), std::string::npos) << s.message();

  DdsPublisherSink bad_stamps;
  const hanav::Status st = bad_stamps.configure(params({{"domain", std::int64_t{107}}, {"stamps", std::string("gps")}}), host);
  EXPECT_EQ(st.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_NE(st.message().find("stamps"), std::string::npos) << st.message();

  DdsPublisherSink bad_topic;
  const hanav::Status t = bad_topic.configure(params({{"domain", std::int64_t{107}}, {"status_topic", std::string("rt/bad name*")}}), host);
  EXPECT_FALSE(t) << "a topic name DDS refuses";
  EXPECT_NE(t.message().find("status_topic"), std::string::npos) << t.message();
}

}  // namespace
