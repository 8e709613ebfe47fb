// Unit tests of the shared social-force pieces: the Moussaïd 2009 interaction force against values
// worked by hand, the wall probe, the robot's map-frame velocity and the goal sequence.
#include "human_models/common/social_force.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "human_models/common/goal_sequence.hpp"
#include "testing/params_from_schema.hpp"

namespace {

using hanav::plugins::human_models::GoalSequence;
using hanav::plugins::human_models::nearest_wall;
using hanav::plugins::human_models::social_force;
using hanav::plugins::human_models::SocialForceParameters;
using hanav::plugins::human_models::Vector2;

TEST(SocialForce, HeadOnValueWorkedByHand) {
  // i at the origin walking +x at 1 m/s, j static 2 m ahead, both of the reference radius:
  // e = (1, 0), D = 2 (1, 0) + e = (3, 0), t = (1, 0), n = (0, 1), theta = 0 (K = +1), B = 1.05,
  // f = -5.1 exp(-2 / 1.05) [(1, 0) + (0, 1)].
  const SocialForceParameters p;
  const Vector2 f = social_force({0, 0}, {1, 0}, 0.3, {2, 0}, {0, 0}, 0.3, p);
  const double m = 5.1 * std::exp(-2.0 / 1.05);
  EXPECT_NEAR(f.x, -m, 1e-12);
  EXPECT_NEAR(f.y, -m, 1e-12) << "tie broken to the walker's right";
}

TEST(SocialForce, TurnsAwayFromTheSideTheOtherIsOn) {
  const SocialForceParameters p;
  const Vector2 left = social_force({0, 0}, {1, 0}, 0.3, {2, 0.3}, {0, 0}, 0.3, p);
  const Vector2 right = social_force({0, 0}, {1, 0}, 0.3, {2, -0.3}, {0, 0}, 0.3, p);
  EXPECT_LT(left.y, 0.0);
  EXPECT_GT(right.y, 0.0);
  EXPECT_NEAR(left.y, -right.y, 1e-12);
  EXPECT_NEAR(left.x, right.x, 1e-12);
  EXPECT_LT(left.x, 0.0) << "and slows down";
}

TEST(SocialForce, AnisotropicAndShortRanged) {
  const SocialForceParameters p;
  const double ahead = social_force({0, 0}, {1, 0}, 0.3, {2, 0}, {0, 0}, 0.3, p).norm();
  const double behind = social_force({0, 0}, {1, 0}, 0.3, {-2, 0}, {0, 0}, 0.3, p).norm();
  const double far = social_force({0, 0}, {1, 0}, 0.3, {8, 0}, {0, 0}, 0.3, p).norm();
  EXPECT_LT(behind, 1e-3 * ahead) << "someone behind barely matters";
  EXPECT_LT(far, 0.1 * ahead);
}

TEST(SocialForce, LargerBodiesRepelFromFarther) {
  const SocialForceParameters p;
  const double person = social_force({0, 0}, {1, 0}, 0.3, {2, 0}, {0, 0}, 0.3, p).norm();
  const double robot = social_force({0, 0}, {1, 0}, 0.3, {2, 0}, {0, 0}, 0.5, p).norm();
  // d shrinks by 0.2 m: the force grows by exp(0.2 / B).
  EXPECT_NEAR(robot / person, std::exp(0.2 / 1.05), 1e-9);
}

TEST(SocialForce, DegenerateGeometryGivesZeroNotNaN) {
  const SocialForceParameters p;
  const Vector2 same_point = social_force({1, 1}, {1, 0}, 0.3, {1, 1}, {0, 0}, 0.3, p);
  EXPECT_EQ(same_point.x, 0.0);
  // lambda (v - v_j) = -e: D = 0.
  const Vector2 zero_d = social_force({0, 0}, {-0.5, 0}, 0.3, {2, 0}, {0, 0}, 0.3, p);
  EXPECT_EQ(zero_d.x, 0.0);
  EXPECT_EQ(zero_d.y, 0.0);
}

TEST(ContactForce, PushesApartInProportionToTheOverlap) {
  using hanav::plugins::human_models::contact_force;
  const Vector2 f = contact_force({0, 0}, 0.3, {0.5, 0}, 0.3, 1000.0);  // 0.1 m overlap
  EXPECT_NEAR(f.x, -100.0, 1e-9);
  EXPECT_NEAR(f.y, 0.0, 1e-12);
  EXPECT_EQ(contact_force({0, 0}, 0.3, {0.7, 0}, 0.3, 1000.0).x, 0.0) << "apart: no force";
}

hanav::Costmap map_with_cell(int mx, int my) {
  hanav::GridGeometry g;
  g.size_x = 40;
  g.size_y = 40;
  g.resolution = 0.1;
  hanav::Costmap map(g);
  map.set(static_cast<unsigned>(mx), static_cast<unsigned>(my), hanav::cost::kLethal);
  return map;
}

TEST(NearestWall, DistanceToTheCellSquare) {
  const hanav::Costmap map = map_with_cell(20, 20);  // the square [2.0, 2.1] x [2.0, 2.1]
  const auto probe = nearest_wall(map, {1.5, 2.05}, 1.0, hanav::cost::kLethal);
  ASSERT_TRUE(probe.found);
  EXPECT_NEAR(probe.distance, 0.5, 1e-12);
  EXPECT_NEAR(probe.away.x, -1.0, 1e-12);
  EXPECT_NEAR(probe.away.y, 0.0, 1e-12);
  const auto diagonal = nearest_wall(map, {2.4, 2.5}, 1.0, hanav::cost::kLethal);
  ASSERT_TRUE(diagonal.found);
  EXPECT_NEAR(diagonal.distance, 0.5, 1e-12);  // to the corner (2.1, 2.1)
  EXPECT_NEAR(diagonal.away.x, 0.6, 1e-12);
  EXPECT_NEAR(diagonal.away.y, 0.8, 1e-12);
}

TEST(NearestWall, NothingBeyondTheRangeOrBelowTheWallCost) {
  const hanav::Costmap map = map_with_cell(20, 20);
  EXPECT_FALSE(nearest_wall(map, {0.5, 2.05}, 1.0, hanav::cost::kLethal).found);
  EXPECT_FALSE(nearest_wall(map, {1.5, 2.05}, 1.0, hanav::cost::kUnknown).found);
  hanav::Costmap inflated = map;
  inflated.set(19, 20, 200);
  EXPECT_NEAR(nearest_wall(inflated, {1.5, 2.05}, 1.0, 200).distance, 0.4, 1e-12);
}

TEST(NearestWall, CentreInsideAWallCellPushesOut) {
  const hanav::Costmap map = map_with_cell(20, 20);
  const auto probe = nearest_wall(map, {2.07, 2.05}, 1.0, hanav::cost::kLethal);
  ASSERT_TRUE(probe.found);
  EXPECT_EQ(probe.distance, 0.0);
  EXPECT_NEAR(probe.away.x, 1.0, 1e-9);
}

TEST(NearestWall, OnlyThePointsOnTheOtherSideWhenAskedAwayFromADirection) {
  const hanav::Costmap map = map_with_cell(20, 20);  // the square [2.0, 2.1] x [2.0, 2.1]
  EXPECT_FALSE(nearest_wall(map, {1.5, 2.05}, 1.0, hanav::cost::kLethal, {1.0, 0.0}).found) << "it lies towards +x";
  EXPECT_TRUE(nearest_wall(map, {1.5, 2.05}, 1.0, hanav::cost::kLethal, {-1.0, 0.0}).found);
}

TEST(SocialForceWalker, StandingBetweenTwoWallsItDoesNotChatter) {
  // A 1.1 m corridor (walls below y 2.45 and above y 3.55) and a walker standing 1 cm off its centre
  // line: the nearest wall alone flips sides there, and pushed it to and fro at about ±0.15 m/s.
  hanav::Costmap map(hanav::GridGeometry{120, 120, 0.05, 0.0, 0.0});
  for (unsigned my = 0; my < map.size_y(); ++my)
    for (unsigned mx = 0; mx < map.size_x(); ++mx) {
      const hanav::Point2D c = map.map_to_world(static_cast<int>(mx), static_cast<int>(my));
      if (c.y < 2.45 || c.y > 3.55) map.set(mx, my, hanav::cost::kLethal);
    }
  hanav::plugins::human_models::SocialForceWalker walker;
  walker.configure(SocialForceParameters{});
  hanav::HumanTrack self;
  self.id = 1;
  self.radius = 0.3;
  self.pose = {3.0, 3.01, 0.0};
  std::vector<hanav::HumanTrack> humans{self};
  hanav::HumanWorldView world;
  world.map = &map;
  world.robot.pose = {50.0, 50.0, 0.0};  // out of range
  double fastest_sideways = 0.0;
  for (int k = 0; k < 100; ++k) {
    world.humans = humans;
    ASSERT_TRUE(walker.step(world, 0.05, {0.0, 0.0}, 1.3, {}, humans[0]));
    if (k >= 20) fastest_sideways = std::max(fastest_sideways, std::abs(humans[0].velocity.vy));
  }
  EXPECT_LT(fastest_sideways, 0.02);
  EXPECT_NEAR(humans[0].pose.y, 3.0, 0.02);
}

TEST(RobotVelocity, BodyTwistRotatedIntoTheMapFrame) {
  hanav::RobotState robot;
  robot.pose.theta = std::numbers::pi / 2;
  robot.velocity.vx = 0.5;
  robot.velocity.vy = 0.1;
  const Vector2 v = hanav::plugins::human_models::robot_map_velocity(robot);
  EXPECT_NEAR(v.x, -0.1, 1e-12);
  EXPECT_NEAR(v.y, 0.5, 1e-12);
}

TEST(SocialForceParameters, SchemaDefaultsReadBack) {
  hanav::ParamSchema schema;
  hanav::plugins::human_models::add_social_force_parameters(schema);
  SocialForceParameters p;
  p.lambda = -1.0;
  ASSERT_TRUE(hanav::plugins::human_models::read_social_force_parameters(
      hanav::testing::params_from_schema(schema, {{"lambda", 2.5}}), "x", p));
  EXPECT_EQ(p.lambda, 2.5);
  EXPECT_EQ(p.social_weight, 5.1);
  EXPECT_EQ(p.wall_cost, 254);
  const hanav::Status bad = hanav::plugins::human_models::read_social_force_parameters(
      hanav::testing::params_from_schema(schema, {{"obstacle_sigma", 0.0}}), "my_model", p);
  EXPECT_FALSE(bad);
  EXPECT_EQ(bad.message(), "my_model: obstacle_sigma must be > 0 m");
}

TEST(GoalSequence, WaypointsThenGoalWithTheirTolerances) {
  hanav::HumanAgent agent;
  agent.waypoints = {{1, 0}, {2, 0}};
  agent.goal = hanav::Pose2D{3, 0, 0};
  GoalSequence goals;
  goals.reset(agent);
  EXPECT_EQ(goals.current().x, 1.0);
  EXPECT_FALSE(goals.advance({0.4, 0}, 0.5, 0.1));
  EXPECT_TRUE(goals.advance({0.6, 0}, 0.5, 0.1));
  EXPECT_EQ(goals.current().x, 2.0);
  EXPECT_TRUE(goals.advance({2.4, 0}, 0.5, 0.1));  // passes waypoint 2, not yet the goal
  EXPECT_TRUE(goals.at_final());
  EXPECT_FALSE(goals.done());
  EXPECT_TRUE(goals.advance({2.95, 0}, 0.5, 0.1));
  EXPECT_TRUE(goals.done());

  hanav::HumanAgent only_waypoints;
  only_waypoints.waypoints = {{5, 5}};
  goals.reset(only_waypoints);
  EXPECT_TRUE(goals.at_final());
  EXPECT_EQ(goals.final_target().x, 5.0);
  goals.reset(hanav::HumanAgent{});
  EXPECT_TRUE(goals.empty());
  EXPECT_TRUE(goals.done());
}

}  // namespace
