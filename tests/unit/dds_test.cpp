// hanav::dds (interfaces/idl): the loopback configuration, the ROS 2 type names, and typed writers and
// readers carrying every field of Twist, Path (sequences, strings), TrackedHumans and PlannerStatus;
// a transient-local late joiner gets the last sample; a configuration Cyclone refuses is an error.
// Loopback only, domains 101-104, 109 and 110 (tests/README.md
// lists the domain ids of every DDS test).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "hanav/dds/dds.hpp"
#include "hanav/dds/ros_conversions.hpp"
#include "testing/dds_wait.hpp"

namespace {

namespace hd = hanav::dds;

using hanav::testing::take_within_5s;
using hanav::testing::within_5s;

template <class W, class R>
bool matched_within_5s(const W& writer, const R& reader) {
  return within_5s([&] { return writer.matched_readers() > 0 && reader.matched_writers() > 0; });
}

std::string without_comments_and_space(std::string text) {
  text = std::regex_replace(text, std::regex("<!--[\\s\\S]*?-->"), "");
  text = std::regex_replace(text, std::regex("<\\?xml[^>]*\\?>"), "");
  return std::regex_replace(text, std::regex(">\\s+<"), "><").substr(text.find('<'));
}

TEST(Dds, TheBuiltInConfigurationIsTheShippedLoopbackFile) {
  std::ifstream in(std::string(HANAV_SOURCE_DIR) + "/configs/dds/loopback.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string file = without_comments_and_space(text.str());
  while (!file.empty() && (file.back() == '\n' || file.back() == ' ')) file.pop_back();
  EXPECT_EQ(file, std::string(hd::kLoopbackConfig));
}

TEST(Dds, TypeNamesAreRos2s) {
  EXPECT_STREQ(hd::MessageType<geometry_msgs_msg_dds__Twist_>::name(), "geometry_msgs::msg::dds_::Twist_");
  EXPECT_STREQ(hd::MessageType<nav_msgs_msg_dds__Path_>::name(), "nav_msgs::msg::dds_::Path_");
  EXPECT_STREQ(hd::MessageType<visualization_msgs_msg_dds__MarkerArray_>::name(),
               "visualization_msgs::msg::dds_::MarkerArray_");
  EXPECT_STREQ(hd::MessageType<hanav_msgs_msg_dds__TrackedHumans_>::name(), "hanav_msgs::msg::dds_::TrackedHumans_");
}

TEST(Dds, ADomainIdOutOfRangeIsRefused) {
  hd::Participant p;
  const hanav::Status s = p.open(hd::kMaxDomainId + 1);
  EXPECT_EQ(s.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("out of range"), std::string::npos) << s.message();
  hd::Writer<geometry_msgs_msg_dds__Twist_> w;
  EXPECT_EQ(w.open(p, "rt/cmd_vel").code(), hanav::StatusCode::kFailedPrecondition);
  geometry_msgs_msg_dds__Twist_ twist{};
  EXPECT_EQ(w.write(twist).code(), hanav::StatusCode::kFailedPrecondition);
}

TEST(Dds, TwistArrivesFieldForField) {
  hd::Participant a, b;
  ASSERT_TRUE(a.open(101));
  ASSERT_TRUE(b.open(101));
  hd::Writer<geometry_msgs_msg_dds__Twist_> writer;
  hd::Reader<geometry_msgs_msg_dds__Twist_> reader;
  ASSERT_TRUE(writer.open(a, "rt/cmd_vel"));
  ASSERT_TRUE(reader.open(b, "rt/cmd_vel"));
  ASSERT_TRUE(matched_within_5s(writer, reader));
  geometry_msgs_msg_dds__Twist_ sent{};
  sent.linear_ = {0.25, -0.125, 0.0};
  sent.angular_ = {0.0, 0.0, 0.5};
  ASSERT_TRUE(writer.write(sent));
  geometry_msgs_msg_dds__Twist_ got{};
  ASSERT_TRUE(take_within_5s(reader, [&](const geometry_msgs_msg_dds__Twist_& t) { got = t; }));
  EXPECT_EQ(got.linear_.x_, 0.25);
  EXPECT_EQ(got.linear_.y_, -0.125);
  EXPECT_EQ(got.angular_.z_, 0.5);
}

TEST(Dds, PathAndTrackedHumansKeepSequencesAndStrings) {
  hd::Participant a, b;
  ASSERT_TRUE(a.open(102));
  ASSERT_TRUE(b.open(102));
  hd::Writer<nav_msgs_msg_dds__Path_> path_writer;
  hd::Reader<nav_msgs_msg_dds__Path_> path_reader;
  hd::Writer<hanav_msgs_msg_dds__TrackedHumans_> humans_writer;
  hd::Reader<hanav_msgs_msg_dds__TrackedHumans_> humans_reader;
  ASSERT_TRUE(path_writer.open(a, "rt/hanav/local_plan"));
  ASSERT_TRUE(path_reader.open(b, "rt/hanav/local_plan"));
  ASSERT_TRUE(humans_writer.open(a, "rt/tracked_humans", hd::QosProfile::sensor_data()));
  ASSERT_TRUE(humans_reader.open(b, "rt/tracked_humans", hd::QosProfile::sensor_data()));
  ASSERT_TRUE(matched_within_5s(path_writer, path_reader));
  ASSERT_TRUE(matched_within_5s(humans_writer, humans_reader));

  char frame[] = "map";
  std::vector<geometry_msgs_msg_dds__PoseStamped_> poses(3);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    poses[i].header_.frame_id_ = frame;
    poses[i].header_.stamp_ = {12, static_cast<std::uint32_t>(100 * i)};
    poses[i].pose_.position_ = {1.0 + static_cast<double>(i), 2.0, 0.0};
    poses[i].pose_.orientation_ = {0.0, 0.0, 0.0, 1.0};
  }
  nav_msgs_msg_dds__Path_ path{};
  path.header_.frame_id_ = frame;
  path.header_.stamp_ = {12, 500};
  path.poses_._buffer = poses.data();
  path.poses_._length = path.poses_._maximum = static_cast<std::uint32_t>(poses.size());
  ASSERT_TRUE(path_writer.write(path));

  std::vector<hanav_msgs_msg_dds__TrackedHuman_> people(2);
  people[0].id_ = 7;
  people[0].pose_.position_ = {3.0, 4.0, 0.0};
  people[0].velocity_.linear_ = {0.5, 0.0, 0.0};
  people[0].radius_ = 0.3;
  people[0].state_ = 2;
  people[1].id_ = 9;
  hanav_msgs_msg_dds__TrackedHumans_ humans{};
  humans.header_.frame_id_ = frame;
  humans.humans_._buffer = people.data();
  humans.humans_._length = humans.humans_._maximum = 2;
  ASSERT_TRUE(humans_writer.write(humans));

  std::vector<double> xs;
  std::string got_frame;
  ASSERT_TRUE(take_within_5s(path_reader, [&](const nav_msgs_msg_dds__Path_& p) {
    got_frame = p.header_.frame_id_;
    for (std::uint32_t i = 0; i < p.poses_._length; ++i) xs.push_back(p.poses_._buffer[i].pose_.position_.x_);
  }));
  EXPECT_EQ(got_frame, "map");
  EXPECT_EQ(xs, (std::vector<double>{1.0, 2.0, 3.0}));

  std::vector<int> ids;
  double vx = 0.0;
  ASSERT_TRUE(take_within_5s(humans_reader, [&](const hanav_msgs_msg_dds__TrackedHumans_& h) {
    for (std::uint32_t i = 0; i < h.humans_._length; ++i) ids.push_back(h.humans_._buffer[i].id_);
    vx = h.humans_._buffer[0].velocity_.linear_.x_;
  }));
  EXPECT_EQ(ids, (std::vector<int>{7, 9}));
  EXPECT_EQ(vx, 0.5);
}

TEST(Dds, ALatchedSampleReachesALateReader) {
  hd::Participant a, b;
  ASSERT_TRUE(a.open(103));
  ASSERT_TRUE(b.open(103));
  hd::Writer<hanav_msgs_msg_dds__PlannerStatus_> writer;
  ASSERT_TRUE(writer.open(a, "rt/hanav/status", hd::QosProfile::latched()));
  char mode[] = "DualBand", ok[] = "ok", reason[] = "humans 1 visible";
  hanav_msgs_msg_dds__PlannerStatus_ status{};
  status.mode_ = mode;
  status.status_ = ok;
  status.message_ = reason;
  status.cycle_time_ms_ = 4.5;
  ASSERT_TRUE(writer.write(status));

  hd::Reader<hanav_msgs_msg_dds__PlannerStatus_> reader;  // joins after the write
  ASSERT_TRUE(reader.open(b, "rt/hanav/status", hd::QosProfile::latched()));
  std::string got_mode;
  double got_ms = 0.0;
  ASSERT_TRUE(take_within_5s(reader, [&](const hanav_msgs_msg_dds__PlannerStatus_& s) {
    got_mode = s.mode_;
    got_ms = s.cycle_time_ms_;
  }));
  EXPECT_EQ(got_mode, "DualBand");
  EXPECT_EQ(got_ms, 4.5);
}

TEST(Dds, AReliableReaderDoesNotMatchABestEffortWriter) {
  // ROS 2 matching: a reliable reader does not match a best-effort writer (ecosystem.md §3.2).
  hd::Participant a, b;
  ASSERT_TRUE(a.open(104));
  ASSERT_TRUE(b.open(104));
  hd::Writer<geometry_msgs_msg_dds__Twist_> writer;
  hd::Reader<geometry_msgs_msg_dds__Twist_> reliable_reader, best_effort_reader;
  ASSERT_TRUE(writer.open(a, "rt/odom_twist", hd::QosProfile::sensor_data()));
  ASSERT_TRUE(reliable_reader.open(b, "rt/odom_twist", hd::QosProfile{}));
  ASSERT_TRUE(best_effort_reader.open(b, "rt/odom_twist", hd::QosProfile::sensor_data()));
  EXPECT_TRUE(within_5s([&] { return best_effort_reader.matched_writers() == 1; }));
  EXPECT_EQ(reliable_reader.matched_writers(), 0);
}

}  // namespace

namespace {

TEST(Dds, AConfigurationForAnotherDomainOrNoneIsRefusedBeforeCycloneSeesIt) {
  // Cyclone ignores a <Domain> for another id and would use its defaults: refused here, no socket.
  hd::Participant p;
  hanav::Status s = p.open(110, "<CycloneDDS><Domain Id=\"7\"><General/></Domain></CycloneDDS>");
  EXPECT_EQ(s.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("Domain Id=\"110\""), std::string::npos) << s.message();
  s = p.open(110, "<CycloneDDS></CycloneDDS>");
  EXPECT_EQ(s.code(), hanav::StatusCode::kInvalidArgument);
  s = p.open(110, "file:///nonexistent/loopback.xml");
  EXPECT_EQ(s.code(), hanav::StatusCode::kNotFound);
  EXPECT_NE(s.message().find("/nonexistent/loopback.xml"), std::string::npos) << s.message();
  EXPECT_FALSE(p.is_open());
  // The shipped file, by URI, is fine.
  EXPECT_TRUE(p.open(110, "file://" + std::string(HANAV_SOURCE_DIR) + "/configs/dds/loopback.xml"));
}

TEST(Dds, AConfigurationCycloneRefusesIsAnErrorAndNoParticipant) {
  // Cyclone would otherwise fall back to its defaults (every interface, multicast): never.
  hd::Participant p;
  const hanav::Status s = p.open(109, "<CycloneDDS><Domain Id=\"any\"><General><Bogus/></General></Domain></CycloneDDS>");
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("refused the configuration of domain 109"), std::string::npos) << s.message();
  EXPECT_FALSE(p.is_open());
}

}  // namespace

namespace {

TEST(DdsRosConversions, TimeQuaternionYawAndColour) {
  const auto t = hd::to_time(1.9999999999);
  EXPECT_EQ(t.sec_, 2);
  EXPECT_EQ(t.nanosec_, 0u);
  EXPECT_EQ(hd::to_time(-1.0).sec_, 0);
  EXPECT_EQ(hd::to_time(std::nan("")).sec_, 0);
  EXPECT_EQ(hd::time_colour(std::numeric_limits<double>::infinity(), 5.0).r_, hd::time_colour(5.0, 5.0).r_);
  EXPECT_EQ(hd::time_colour(std::nan(""), 5.0).r_, hd::time_colour(0.0, 5.0).r_);
  const auto q = hd::to_quaternion(3.141592653589793);
  EXPECT_NEAR(q.z_, 1.0, 1e-12);
  EXPECT_NEAR(q.w_, 0.0, 1e-12);
  const auto early = hd::time_colour(0.0, 5.0), late = hd::time_colour(50.0, 5.0);
  EXPECT_LT(early.r_, late.r_);
  EXPECT_EQ(late.g_, hd::time_colour(5.0, 5.0).g_);  // clamped at the span
  EXPECT_EQ(early.a_, 1.0f);
  // yaw_of: any length, any yaw; NaN for a zero quaternion.
  for (const double yaw : {0.0, 1.0, 1.5707963267948966, -2.5, 3.0}) {
    geometry_msgs_msg_dds__Quaternion_ q2 = hd::to_quaternion(yaw);
    q2 = {2.0 * q2.x_, 2.0 * q2.y_, 2.0 * q2.z_, 2.0 * q2.w_};
    EXPECT_NEAR(hd::yaw_of(q2), yaw, 1e-12) << yaw;
  }
  EXPECT_TRUE(std::isnan(hd::yaw_of({0.0, 0.0, 0.0, 0.0})));
}

}  // namespace
