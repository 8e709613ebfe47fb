// Unit tests of the `replay` human model, on the fixture test/walk.txt:
//   person 1: frame 0 (0, 0), 10 (1, 0), 20 (1, 2), 30 (1, 2)   (stands still from frame 20 to 30)
//   person 2: frame 10 (5, 5), 20 (5.5, 5)
//   person 3: frame 40 (3, 3), 50 (4, 3)
// and test/malformed.txt (second row has three numbers).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "replay_human.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

using hanav::HumanAgent;
using hanav::HumanTrack;
using hanav::HumanWorldView;
using hanav::ParamValue;
using hanav::Status;
using hanav::StatusCode;
using hanav::plugins::ReplayHuman;
using hanav::testing::ParamOverride;
constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-12;

std::string data(const char* name) { return std::string(HANAV_TEST_DATA_DIR) + "/" + name; }

struct Replay {
  // frame_period 0.1 s: frames 0, 10, 20, 30 are t = 0, 1, 2, 3 s (with start_frame 0).
  explicit Replay(std::int64_t person = 1, std::initializer_list<ParamOverride> extra = {}) {
    hanav::Params params = hanav::testing::params_from_schema(
        ReplayHuman::schema(), {{"file", data("walk.txt")}, {"person_id", person}, {"frame_period", 0.1}});
    for (const ParamOverride& o : extra) params.set(o.first, o.second);
    status = model.configure(params, host);
    if (status) {
      EXPECT_TRUE(model.reset(HumanAgent{}, 1));
    }
  }
  // The state at time t (one step from t - dt to t).
  const HumanTrack& at(double t, double dt = 0.05) {
    HumanWorldView world;
    world.time = t - dt;
    EXPECT_TRUE(model.step(world, dt, self));
    return self;
  }
  hanav::testing::FakeHost host;
  ReplayHuman model;
  Status status;
  HumanTrack self;
};

TEST(ReplayHuman, InterpolatesBetweenRowsWithSegmentVelocity) {
  Replay r;
  ASSERT_TRUE(r.status) << r.status.message();
  ASSERT_EQ(r.model.samples().size(), 4u);

  const HumanTrack& a = r.at(0.5);
  EXPECT_NEAR(a.pose.x, 0.5, kTol);
  EXPECT_NEAR(a.pose.y, 0.0, kTol);
  EXPECT_NEAR(a.pose.theta, 0.0, kTol);
  EXPECT_NEAR(a.velocity.vx, 1.0, kTol);
  EXPECT_NEAR(a.velocity.vy, 0.0, kTol);

  const HumanTrack& b = r.at(1.25, 0.75);
  EXPECT_NEAR(b.pose.x, 1.0, kTol);
  EXPECT_NEAR(b.pose.y, 0.5, kTol);
  EXPECT_NEAR(b.pose.theta, kPi / 2.0, kTol);
  EXPECT_NEAR(b.velocity.vx, 0.0, kTol);
  EXPECT_NEAR(b.velocity.vy, 2.0, kTol);
  EXPECT_NEAR(b.velocity.omega, (kPi / 2.0) / 0.75, 1e-9);
  EXPECT_FALSE(r.model.finished());

  const HumanTrack& c = r.at(2.5);  // standing between frames 20 and 30: heading kept
  EXPECT_NEAR(c.pose.x, 1.0, kTol);
  EXPECT_NEAR(c.pose.y, 2.0, kTol);
  EXPECT_NEAR(c.pose.theta, kPi / 2.0, kTol);
  EXPECT_EQ(c.velocity.vx, 0.0);
  EXPECT_EQ(c.velocity.vy, 0.0);
  EXPECT_FALSE(r.model.finished());
}

TEST(ReplayHuman, FinishedAfterTheLastRowAndStaysThere) {
  Replay r;
  ASSERT_TRUE(r.status) << r.status.message();
  r.at(2.9);
  EXPECT_FALSE(r.model.finished());
  const HumanTrack& end = r.at(3.5);
  EXPECT_TRUE(r.model.finished());
  EXPECT_NEAR(end.pose.x, 1.0, kTol);
  EXPECT_NEAR(end.pose.y, 2.0, kTol);
  EXPECT_NEAR(end.pose.theta, kPi / 2.0, kTol);
  EXPECT_EQ(end.velocity.vx, 0.0);
  r.at(10.0);
  EXPECT_NEAR(r.self.pose.y, 2.0, kTol);
}

TEST(ReplayHuman, JumpingPastTheEndTakesTheLastWalkingHeading) {
  Replay r;
  ASSERT_TRUE(r.status) << r.status.message();
  r.at(5.0, 5.0);  // from t = 0 straight past the end
  EXPECT_TRUE(r.model.finished());
  EXPECT_NEAR(r.self.pose.theta, kPi / 2.0, kTol);  // the segment 10 -> 20 (20 -> 30 does not move)
}

TEST(ReplayHuman, SitsAtItsFirstRowBeforeItAppears) {
  Replay r(3);
  ASSERT_TRUE(r.status) << r.status.message();
  const HumanTrack& early = r.at(1.0);  // frame 10; its first row is frame 40 (t = 4 s)
  EXPECT_NEAR(early.pose.x, 3.0, kTol);
  EXPECT_NEAR(early.pose.y, 3.0, kTol);
  EXPECT_EQ(early.velocity.vx, 0.0);
  EXPECT_FALSE(r.model.finished());
  EXPECT_NEAR(r.at(4.5).pose.x, 3.5, kTol);
}

TEST(ReplayHuman, StartFrameShiftsTime) {
  Replay r(1, {{"start_frame", std::int64_t{10}}});  // t = 0 is frame 10
  ASSERT_TRUE(r.status) << r.status.message();
  const HumanTrack& s = r.at(0.5);  // frame 15
  EXPECT_NEAR(s.pose.x, 1.0, kTol);
  EXPECT_NEAR(s.pose.y, 1.0, kTol);
}

TEST(ReplayHuman, RotatesAboutTheOriginThenTranslates) {
  Replay r(1, {{"rotate", kPi / 2.0}, {"translate", std::vector<double>{10.0, 20.0}}});
  ASSERT_TRUE(r.status) << r.status.message();
  EXPECT_NEAR(r.model.samples()[1].position.x, 10.0, kTol);  // (1, 0) -> (0, 1) -> (10, 21)
  EXPECT_NEAR(r.model.samples()[1].position.y, 21.0, kTol);
  const HumanTrack& s = r.at(0.5);
  EXPECT_NEAR(s.pose.x, 10.0, kTol);
  EXPECT_NEAR(s.pose.y, 20.5, kTol);
  EXPECT_NEAR(s.pose.theta, kPi / 2.0, kTol);
  EXPECT_NEAR(s.velocity.vx, 0.0, kTol);
  EXPECT_NEAR(s.velocity.vy, 1.0, kTol);
}

TEST(ReplayHuman, TimeGoingBackAfterResetIsFollowed) {
  Replay r;
  ASSERT_TRUE(r.status) << r.status.message();
  r.at(2.5);
  ASSERT_TRUE(r.model.reset(HumanAgent{}, 1));
  EXPECT_NEAR(r.at(0.25).pose.x, 0.25, kTol);
  EXPECT_FALSE(r.model.finished());
}

void expect_error(const Status& s, StatusCode code, const std::string& file, const std::string& fragment) {
  EXPECT_EQ(s.code(), code) << s.message();
  EXPECT_NE(s.message().find(file), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("person 1"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find(fragment), std::string::npos) << s.message();
}

Status configure_with(const std::string& file, std::int64_t person) {
  hanav::testing::FakeHost host;
  ReplayHuman model;
  return model.configure(
      hanav::testing::params_from_schema(ReplayHuman::schema(), {{"file", file}, {"person_id", person}}), host);
}

TEST(ReplayHuman, BadFilesAndPersonsAreClearErrors) {
  expect_error(configure_with(data("missing.txt"), 1), StatusCode::kInvalidArgument, "missing.txt", "cannot open");
  expect_error(configure_with(data("malformed.txt"), 1), StatusCode::kInvalidArgument, "malformed.txt:2",
               "four numbers");
  const Status absent = configure_with(data("walk.txt"), 17);
  EXPECT_EQ(absent.code(), StatusCode::kNotFound);
  EXPECT_NE(absent.message().find("person 17"), std::string::npos) << absent.message();
  EXPECT_NE(absent.message().find("walk.txt"), std::string::npos) << absent.message();

  Replay bad_translate(1, {{"translate", std::vector<double>{1.0}}});
  expect_error(bad_translate.status, StatusCode::kInvalidArgument, "walk.txt", "translate");
}

TEST(ReplayHuman, ResetBeforeConfigureFails) {
  ReplayHuman model;
  EXPECT_EQ(model.reset(HumanAgent{}, 1).code(), StatusCode::kFailedPrecondition);
  HumanTrack self;
  EXPECT_FALSE(model.step(HumanWorldView{}, 0.1, self));
}

// The dataset shipped in configs/: person 1 of biwi_eth.txt, 0.04 s per frame number.
TEST(ReplayHuman, FollowsTheShippedEthFile) {
  const std::string file =
      std::string(HANAV_TEST_DATA_DIR) + "/../../../../configs/scenarios/data/eth_ucy/biwi_eth.txt";
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  Replay r(1, {{"file", file}, {"frame_period", 0.04}, {"start_frame", std::int64_t{780}}});
  ASSERT_TRUE(r.status) << r.status.message();
  const HumanTrack& s = r.at(0.6, 0.05);  // frame 795: half way from (9.57, 3.79) to (10.67, 3.99)
  EXPECT_NEAR(s.pose.x, 10.12, 1e-9);
  EXPECT_NEAR(s.pose.y, 3.89, 1e-9);
  EXPECT_NEAR(s.velocity.vx, 1.10 / 0.4, 1e-9);
}

}  // namespace
