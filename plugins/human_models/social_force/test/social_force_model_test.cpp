// Unit tests of the `social_force` human model, run in the small simulator of
// human_models/common/test/human_sim_harness.hpp (the stepping contract of framework/sim).
#include "social_force_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "human_models/common/test/human_sim_harness.hpp"

namespace {

using hanav::HumanAgent;
using hanav::HumanTrack;
using hanav::Point2D;
using hanav::Pose2D;
using hanav::Status;
using hanav::plugins::SocialForceModel;
using hanav::testing::HumanSim;
using hanav::testing::open_map;
using hanav::testing::walker;

double gap(const HumanTrack& a, const HumanTrack& b) { return hanav::distance(a.pose, b.pose) - a.radius - b.radius; }

double speed(const HumanTrack& t) { return hanav::planar_norm(t.velocity.vx, t.velocity.vy); }

// Runs two humans walking at each other along y = 5 (the second offset by `offset` in y); returns
// the smallest body gap seen and the largest sideways excursion of the first.
struct HeadOn {
  double min_gap = std::numeric_limits<double>::infinity();
  double max_sideways = 0.0;
  bool both_finished = false;
};
HeadOn head_on(double offset) {
  HumanSim sim(open_map(20, 10));
  sim.add<SocialForceModel>(walker(1, {2.0, 5.0, 0.0}, {14.0, 5.0}));
  sim.add<SocialForceModel>(walker(2, {14.0, 5.0 + offset, std::numbers::pi}, {2.0, 5.0 + offset}));
  HeadOn r;
  sim.on_step = [&](HumanSim& s) {
    r.min_gap = std::min(r.min_gap, gap(s.tracks[0], s.tracks[1]));
    r.max_sideways = std::max(r.max_sideways, std::abs(s.tracks[0].pose.y - 5.0));
  };
  EXPECT_TRUE(sim.run(25.0));
  r.both_finished = sim.model(0).finished() && sim.model(1).finished();
  return r;
}

TEST(SocialForceModel, HeadOnHumansPassWithoutOverlap) {
  const HeadOn exact = head_on(0.0);
  EXPECT_GT(exact.min_gap, 0.0) << "bodies overlapped";
  EXPECT_GT(exact.max_sideways, 0.2) << "they did not step aside";
  EXPECT_TRUE(exact.both_finished);
  const HeadOn offset = head_on(0.1);
  EXPECT_GT(offset.min_gap, 0.0);
  EXPECT_TRUE(offset.both_finished);
}

TEST(SocialForceModel, WithoutSocialForceHeadOnHumansCollide) {
  // Control for the test above: the same walk without social and contact forces overlaps, so the gap check can fail.
  HumanSim sim(open_map(20, 10));
  sim.add<SocialForceModel>(walker(1, {2.0, 5.0, 0.0}, {14.0, 5.0}),
                            {{"social_weight", 0.0}, {"contact_stiffness", 0.0}});
  sim.add<SocialForceModel>(walker(2, {14.0, 5.0, std::numbers::pi}, {2.0, 5.0}),
                            {{"social_weight", 0.0}, {"contact_stiffness", 0.0}});
  double min_gap = std::numeric_limits<double>::infinity();
  sim.on_step = [&](HumanSim& s) { min_gap = std::min(min_gap, gap(s.tracks[0], s.tracks[1])); };
  ASSERT_TRUE(sim.run(15.0));
  EXPECT_LT(min_gap, -0.3);
}

TEST(SocialForceModel, WalksToItsGoalAndStandsStill) {
  HumanSim sim(open_map(10, 4));
  auto& model = sim.add<SocialForceModel>(walker(1, {1.0, 2.0, 0.0}, {7.0, 2.0}, 1.0));
  double finished_at = -1.0;
  sim.on_step = [&](HumanSim& s) {
    if (finished_at < 0.0 && s.model(0).finished()) finished_at = s.time;
  };
  ASSERT_TRUE(sim.run(12.0));
  ASSERT_TRUE(model.finished());
  // 6 m at 1 m/s after a 0.5 s relaxation: about 6.5 s, certainly not before 5.5 s.
  EXPECT_GT(finished_at, 5.5);
  EXPECT_LT(finished_at, 8.0);
  const HumanTrack& t = sim.tracks[0];
  EXPECT_LE(hanav::distance(Point2D{t.pose.x, t.pose.y}, Point2D{7.0, 2.0}), 0.3);
  EXPECT_EQ(speed(t), 0.0);
  const Pose2D stopped = t.pose;
  ASSERT_TRUE(sim.run(15.0));
  EXPECT_EQ(sim.tracks[0].pose.x, stopped.x);
  EXPECT_EQ(sim.tracks[0].pose.y, stopped.y);
  EXPECT_EQ(sim.tracks[0].pose.theta, stopped.theta) << "heading is kept when standing";
  EXPECT_NEAR(stopped.theta, 0.0, 0.05) << "it faced its walking direction";
}

TEST(SocialForceModel, VisitsWaypointsInOrderThenTheGoal) {
  HumanSim sim(open_map(10, 10));
  HumanAgent a = walker(1, {1.0, 1.0, 0.0}, {1.0, 8.0});
  a.waypoints = {{8.0, 1.0}, {8.0, 8.0}};
  sim.add<SocialForceModel>(a);
  std::vector<double> nearest(2, 1e9);
  double when_first = -1.0;
  double when_second = -1.0;
  sim.on_step = [&](HumanSim& s) {
    const Point2D p{s.tracks[0].pose.x, s.tracks[0].pose.y};
    for (std::size_t i = 0; i < 2; ++i) nearest[i] = std::min(nearest[i], hanav::distance(p, a.waypoints[i]));
    if (when_first < 0.0 && nearest[0] <= 0.5) when_first = s.time;
    if (when_second < 0.0 && nearest[1] <= 0.5) when_second = s.time;
  };
  ASSERT_TRUE(sim.run(30.0));
  EXPECT_TRUE(sim.model(0).finished());
  EXPECT_LE(nearest[0], 0.5);
  EXPECT_LE(nearest[1], 0.5);
  EXPECT_LT(when_first, when_second);
  EXPECT_LE(hanav::distance(sim.tracks[0].pose, Pose2D{1.0, 8.0, 0.0}), 0.3);
}

// A human whose goal lies beyond a wall walks at it: the wall force must stop it in front.
double closest_approach_to_wall(double obstacle_weight) {
  hanav::Costmap map = open_map(10, 4);
  hanav::testing::add_wall(map, 5.0, 0.0, 5.5, 4.0);  // wall face at x = 5.0 (cell edges)
  HumanSim sim(std::move(map));
  sim.add<SocialForceModel>(walker(1, {1.0, 2.0, 0.0}, {8.0, 2.0}), {{"obstacle_weight", obstacle_weight}});
  double max_x = 0.0;
  sim.on_step = [&](HumanSim& s) { max_x = std::max(max_x, s.tracks[0].pose.x); };
  EXPECT_TRUE(sim.run(10.0));
  return 5.0 - max_x;  // wall face minus the furthest centre position
}

TEST(SocialForceModel, WallRepulsionKeepsItOffTheWall) {
  const double clearance = closest_approach_to_wall(10.0);
  EXPECT_GT(clearance, 0.3) << "the body (radius 0.3) touched the wall";
  EXPECT_LT(clearance, 1.0) << "it should come close: the wall force is short-ranged";
  EXPECT_LT(closest_approach_to_wall(0.0), 0.0) << "control: without the wall force it walks into the wall";
}

TEST(SocialForceModel, WalksAlongAWallWithoutTouchingIt) {
  hanav::Costmap map = open_map(12, 4);
  hanav::testing::add_wall(map, 0.0, 0.0, 12.0, 1.0);  // wall up to y = 1.05 (cell edge)
  HumanSim sim(std::move(map));
  sim.add<SocialForceModel>(walker(1, {1.0, 1.45, 0.0}, {11.0, 1.45}));
  double min_y = 1e9;
  sim.on_step = [&](HumanSim& s) { min_y = std::min(min_y, s.tracks[0].pose.y); };
  ASSERT_TRUE(sim.run(15.0));
  EXPECT_GT(min_y - 0.3, 1.05) << "the body crossed the wall face";
  EXPECT_TRUE(sim.model(0).finished());
}

// A human walking straight at the robot, static or driving at it; returns the smallest body gap.
double robot_gap(double robot_speed, std::initializer_list<hanav::testing::ParamOverride> overrides, bool& finished) {
  HumanSim sim(open_map(14, 6));
  sim.robot.pose = {7.0, 3.0, std::numbers::pi};
  sim.robot.velocity.vx = robot_speed;
  sim.robot_radius = 0.4;
  sim.add<SocialForceModel>(walker(1, {1.0, 3.0, 0.0}, {13.0, 3.0}), overrides);
  double min_gap = 1e9;
  sim.on_step = [&](HumanSim& s) {
    s.robot.pose.x -= robot_speed * s.dt;
    min_gap = std::min(min_gap, hanav::distance(s.tracks[0].pose, s.robot.pose) - 0.3 - s.robot_radius);
  };
  EXPECT_TRUE(sim.run(20.0));
  finished = sim.model(0).finished();
  return min_gap;
}

TEST(SocialForceModel, AvoidsTheRobotAsAnotherAgent) {
  // The robot's body repels like a wall (avoid_robot_body): the walker keeps clear of it. Without
  // that, the social force fades beside an agent (theta -> 90 deg), so a walker aiming just past a
  // standing robot grazes it; the contact force keeps that to a few centimetres (README).
  bool finished = false;
  const double gap = robot_gap(0.0, {}, finished);
  EXPECT_GT(gap, 0.0) << "no contact";
  EXPECT_TRUE(finished);
  EXPECT_GT(robot_gap(0.5, {}, finished), 0.0) << "robot driving at the human";
  EXPECT_TRUE(finished);
  const double without_body = robot_gap(0.0, {{"avoid_robot_body", false}}, finished);
  EXPECT_GT(without_body, -0.05);
  EXPECT_LT(without_body, gap);
  EXPECT_LT(robot_gap(0.0, {{"social_weight", 0.0}, {"contact_stiffness", 0.0}, {"avoid_robot_body", false}}, finished),
            -0.6)
      << "control: without social and contact forces it walks through the robot";
}

// The largest speed seen in a crowded run with a strong random force.
double max_speed_seen(double max_speed_factor) {
  HumanSim sim(open_map(20, 10));
  for (int i = 0; i < 4; ++i) {
    const double y = 3.0 + i;
    sim.add<SocialForceModel>(walker(1 + i, {2.0, y, 0.0}, {18.0, 10.0 - y}, 1.0),
                              {{"fluctuation", 6.0}, {"max_speed_factor", max_speed_factor}}, 10 + i);
  }
  sim.robot.pose = {10.0, 5.0, std::numbers::pi};
  sim.robot.velocity.vx = 0.7;
  double top = 0.0;
  sim.on_step = [&](HumanSim& s) {
    for (const HumanTrack& t : s.tracks) top = std::max(top, speed(t));
  };
  EXPECT_TRUE(sim.run(15.0));
  return top;
}

TEST(SocialForceModel, SpeedNeverExceedsTheCap) {
  EXPECT_LE(max_speed_seen(1.3), 1.3 * 1.0 + 1e-12);
  EXPECT_GT(max_speed_seen(1.3), 1.29) << "the pushes reach the cap, so the cap is what limits the speed";
  EXPECT_GT(max_speed_seen(3.0), 1.5) << "control: with a higher cap the same pushes go faster";
}

std::vector<HumanTrack> trajectory(std::uint64_t seed, double fluctuation) {
  HumanSim sim(open_map(20, 10));
  sim.add<SocialForceModel>(walker(1, {2.0, 5.0, 0.0}, {14.0, 5.0}), {{"fluctuation", fluctuation}}, seed);
  sim.add<SocialForceModel>(walker(2, {14.0, 5.2, std::numbers::pi}, {2.0, 5.2}), {{"fluctuation", fluctuation}},
                            seed + 1);
  std::vector<HumanTrack> out;
  sim.on_step = [&](HumanSim& s) { out.insert(out.end(), s.tracks.begin(), s.tracks.end()); };
  EXPECT_TRUE(sim.run(12.0));
  return out;
}

bool same(const std::vector<HumanTrack>& a, const std::vector<HumanTrack>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].pose.x != b[i].pose.x || a[i].pose.y != b[i].pose.y || a[i].velocity.vx != b[i].velocity.vx ||
        a[i].velocity.vy != b[i].velocity.vy || a[i].pose.theta != b[i].pose.theta)
      return false;
  return true;
}

TEST(SocialForceModel, SameSeedSameTrajectory) {
  EXPECT_TRUE(same(trajectory(7, 0.5), trajectory(7, 0.5)));
  EXPECT_FALSE(same(trajectory(7, 0.5), trajectory(8, 0.5))) << "the fluctuation does draw from the seed";
  EXPECT_TRUE(same(trajectory(7, 0.0), trajectory(8, 0.0))) << "without fluctuation the seed does not matter";
}

TEST(SocialForceModel, HumanWithoutGoalStandsStill) {
  HumanAgent a;
  a.id = 3;
  a.start = {2.0, 2.0, 1.0};
  HumanSim sim(open_map(5, 5));
  sim.add<SocialForceModel>(a);
  ASSERT_TRUE(sim.run(2.0));
  EXPECT_TRUE(sim.model(0).finished());
  EXPECT_EQ(sim.tracks[0].pose.x, 2.0);
  EXPECT_EQ(sim.tracks[0].pose.theta, 1.0);
}

TEST(SocialForceModel, BadInputIsRejectedWithAMessage) {
  hanav::testing::FakeHost host;
  SocialForceModel model;
  HumanAgent a = walker(4, {0.0, 0.0, 0.0}, {1.0, 0.0});
  Status s = model.reset(a, 1);
  EXPECT_EQ(s.code(), hanav::StatusCode::kFailedPrecondition);
  EXPECT_NE(s.message().find("before configure"), std::string::npos) << s.message();

  s = model.configure(hanav::testing::params_from_schema(SocialForceModel::schema(), {{"gamma", 0.0}}), host);
  EXPECT_EQ(s.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("gamma"), std::string::npos) << s.message();

  ASSERT_TRUE(model.configure(hanav::testing::params_from_schema(SocialForceModel::schema()), host));
  a.speed = -1.0;
  s = model.reset(a, 1);
  EXPECT_EQ(s.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("human 4 has speed -1"), std::string::npos) << s.message();

  HumanTrack self;
  hanav::HumanWorldView world;
  EXPECT_FALSE(model.step(world, 0.05, self)) << "step without a successful reset is a failure";
}

}  // namespace
