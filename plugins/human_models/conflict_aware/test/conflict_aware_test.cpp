// Behaviour tests of the `conflict_aware` human model in the small simulator of
// human_models/common/test/human_sim_harness.hpp, with a breadth-first grid planner written here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <queue>
#include <utility>
#include <vector>

#include "conflict_aware_model.hpp"
#include "hanav/global_planner.hpp"
#include "human_models/common/test/human_sim_harness.hpp"

namespace {

using hanav::Costmap;
using hanav::HumanTrack;
using hanav::Point2D;
using hanav::Pose2D;
using hanav::Status;
using hanav::plugins::ConflictAwareModel;
using hanav::plugins::ConflictState;
using hanav::testing::HumanSim;
using hanav::testing::walker;
namespace cost = hanav::cost;

// Dijkstra over the 8-connected cells below 253 (steps of 1 and sqrt 2 cells): the shortest grid
// path, ties to the lower cell index. Exact start, cell centres, exact goal.
class GridPlanner final : public hanav::GlobalPlanner {
 public:
  Status configure(const hanav::Params&, hanav::PluginHost&) override { return Status::ok(); }
  Status plan(const Costmap& map, const Pose2D& start, const Pose2D& goal, hanav::Path& path,
              hanav::PlanStatistics*) override {
    ++calls;
    path.clear();
    int sx = 0, sy = 0, gx = 0, gy = 0;
    if (!map.world_to_map(start.x, start.y, sx, sy) || !map.world_to_map(goal.x, goal.y, gx, gy))
      return Status::invalid("outside the map");
    const int nx = static_cast<int>(map.size_x());
    const auto free = [&](int x, int y) {
      return map.in_bounds(x, y) && map.at(static_cast<unsigned>(x), static_cast<unsigned>(y)) < cost::kInscribed;
    };
    if (!free(gx, gy)) return Status::no_solution("goal in an obstacle");
    const int source = sy * nx + sx;
    const int target = gy * nx + gx;
    std::vector<double> g(map.cells().size(), 1e300);
    std::vector<int> parent(map.cells().size(), -1);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    g[static_cast<std::size_t>(source)] = 0.0;
    open.push({0.0, source});
    while (!open.empty()) {
      const auto [d, c] = open.top();
      open.pop();
      if (d > g[static_cast<std::size_t>(c)]) continue;
      if (c == target) break;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = c % nx + dx;
          const int y = c / nx + dy;
          if ((dx == 0 && dy == 0) || !free(x, y)) continue;
          const double next = d + (dx != 0 && dy != 0 ? std::numbers::sqrt2 : 1.0);
          const auto n = static_cast<std::size_t>(y * nx + x);
          if (next >= g[n]) continue;
          g[n] = next;
          parent[n] = c;
          open.push({next, y * nx + x});
        }
    }
    if (target != source && parent[static_cast<std::size_t>(target)] < 0) return Status::no_solution("no path");
    std::vector<int> cells;
    for (int c = target; c != source; c = parent[static_cast<std::size_t>(c)]) cells.push_back(c);
    path.push_back(start);
    for (auto it = cells.rbegin(); it != cells.rend(); ++it) {
      const Point2D p = map.map_to_world(*it % nx, *it / nx);
      path.push_back({p.x, p.y, 0.0});
    }
    path.push_back(goal);
    return Status::ok();
  }
  int calls = 0;
};

void carve(Costmap& map, double x0, double y0, double x1, double y1) {
  for (unsigned my = 0; my < map.size_y(); ++my)
    for (unsigned mx = 0; mx < map.size_x(); ++mx) {
      const Point2D c = map.map_to_world(static_cast<int>(mx), static_cast<int>(my));
      if (c.x >= x0 && c.x <= x1 && c.y >= y0 && c.y <= y1) map.set(mx, my, cost::kFree);
    }
}

// A 3 m wide corridor along x (y in [0.5, 3.5]) with a side alcove at x in [9, 11] up to y = 7.
Costmap corridor_with_alcove() {
  Costmap map = hanav::testing::open_map(20, 8);
  map.fill(cost::kLethal);
  carve(map, 0.0, 0.5, 20.0, 3.5);
  carve(map, 9.0, 3.5, 11.0, 7.0);
  return map;
}

double speed(const HumanTrack& t) { return hanav::planar_norm(t.velocity.vx, t.velocity.vy); }

struct CorridorScene {
  explicit CorridorScene(std::initializer_list<hanav::testing::ParamOverride> overrides, std::uint64_t seed = 1)
      : sim(corridor_with_alcove()) {
    sim.planner = &planner;
    sim.robot.pose = {10.0, 2.0, std::numbers::pi};
    sim.robot_radius = 0.34;
    model = &sim.add<ConflictAwareModel>(walker(1, {2.0, 2.0, 0.0}, {18.0, 2.0}, 1.1), overrides, seed);
  }
  [[nodiscard]] double robot_distance() const { return hanav::distance(sim.tracks[0].pose, sim.robot.pose); }
  GridPlanner planner;
  HumanSim sim;
  ConflictAwareModel* model = nullptr;
};

TEST(ConflictAwareModel, CooperativeApproachesWaitsAndProceedsWhenTheRobotLeaves) {
  // The defaults, as InHuS, but no detour (the 3 m corridor has room for one): waits, never steps aside.
  CorridorScene scene({{"replan_around", false}});
  bool approached = false;
  double blocked_at = -1.0;
  double max_sideways = 0.0;
  double min_gap = 1e9;
  double robot_leaves_at = 14.0;
  scene.sim.on_step = [&](HumanSim& s) {
    const ConflictState st = scene.model->state();
    if (st == ConflictState::kApproach && blocked_at < 0.0) approached = true;
    if (st == ConflictState::kBlocked && blocked_at < 0.0) blocked_at = s.time;
    if (!scene.model->finished()) max_sideways = std::max(max_sideways, std::abs(s.tracks[0].pose.y - 2.0));
    min_gap = std::min(min_gap, scene.robot_distance() - 0.3 - s.robot_radius);
    if (s.time > robot_leaves_at && s.robot.pose.y < 5.5) s.robot.pose.y += 0.4 * s.dt;  // into the alcove
  };
  ASSERT_TRUE(scene.sim.run(robot_leaves_at));
  EXPECT_TRUE(approached) << "APPROACH comes before BLOCKED";
  ASSERT_GT(blocked_at, 0.0);
  EXPECT_EQ(scene.model->state(), ConflictState::kBlocked);
  EXPECT_NEAR(scene.robot_distance(), 1.5, 0.2) << "waits at approach_dist";
  EXPECT_LT(speed(scene.sim.tracks[0]), 0.05);
  EXPECT_LT(max_sideways, 0.3) << "it waits on its path instead of detouring (3 m corridor: room to pass)";
  EXPECT_FALSE(scene.model->stepping_aside());

  ASSERT_TRUE(scene.sim.run(40.0));
  EXPECT_TRUE(scene.model->finished()) << "walks on once the robot is out of the way";
  EXPECT_LE(hanav::distance(scene.sim.tracks[0].pose, Pose2D{18.0, 2.0, 0.0}), 0.3);
  EXPECT_GT(min_gap, 0.0);
  EXPECT_GT(scene.planner.calls, 10) << "replans every 0.5 s";
}

TEST(ConflictAwareModel, ByDefaultItWalksAroundARobotWhenTheDetourIsShort) {
  CorridorScene scene({});  // 3 m corridor, the robot standing in its middle: room to pass
  double min_gap = 1e9;
  double max_sideways = 0.0;
  scene.sim.on_step = [&](HumanSim& s) {
    min_gap = std::min(min_gap, scene.robot_distance() - 0.3 - s.robot_radius);
    max_sideways = std::max(max_sideways, std::abs(s.tracks[0].pose.y - 2.0));
  };
  ASSERT_TRUE(scene.sim.run(30.0));
  EXPECT_TRUE(scene.model->finished()) << "passed the standing robot";
  EXPECT_GT(max_sideways, 0.3 + 0.34 + 0.2 - 0.05) << "around it, clear of the conflict corridor";
  EXPECT_GT(min_gap, 0.1);
  EXPECT_FALSE(scene.model->stepping_aside());
}

// A 2 m corridor (y in [0, 2]) with the robot standing close to its lower wall (y 0.45): there is room
// to pass above it, where the upper wall's force pushes the walker down towards the robot.
double closest_gap_passing_a_standing_robot(bool avoid_robot_body) {
  Costmap map = hanav::testing::open_map(20, 3);
  map.fill(cost::kLethal);
  carve(map, 0.0, 0.0, 20.0, 2.0);
  HumanSim sim(map);
  GridPlanner planner;
  sim.planner = &planner;
  sim.robot.pose = {10.0, 0.45, 0.0};
  sim.robot_radius = 0.34;
  sim.add<ConflictAwareModel>(walker(1, {18.0, 1.2, std::numbers::pi}, {2.0, 1.2}, 1.0),
                              {{"avoid_robot_body", avoid_robot_body}}, 1);
  double min_gap = 1e9;
  sim.on_step = [&](HumanSim& s) {
    min_gap = std::min(min_gap, hanav::distance(s.tracks[0].pose, s.robot.pose) - 0.3 - s.robot_radius);
  };
  EXPECT_TRUE(sim.run(25.0));
  EXPECT_TRUE(sim.model(0).finished()) << "it walked past the robot to its goal";
  return min_gap;
}

TEST(ConflictAwareModel, WalkingPastAStandingRobotItKeepsClearOfItsBody) {
  const double gap = closest_gap_passing_a_standing_robot(true);
  EXPECT_GT(gap, 0.1) << "the robot's body repels like a wall";
  EXPECT_LT(closest_gap_passing_a_standing_robot(false), gap) << "without it the wall pushes the walker nearer";
}

TEST(ConflictAwareModel, NoDetourWhenItIsTooLong) {
  CorridorScene scene({{"detour_absolute", 0.0}, {"detour_ratio", 1.0}});  // no detour is short enough
  ASSERT_TRUE(scene.sim.run(20.0));
  EXPECT_FALSE(scene.model->finished());
  EXPECT_EQ(scene.model->state(), ConflictState::kBlocked) << "waits behind the robot";
}

TEST(ConflictAwareModel, CooperativeStepsAsideWhenTheRobotWaitsToo) {
  CorridorScene scene({{"step_aside", true}, {"replan_around", false}});  // yield_after 5 s
  double blocked_at = -1.0;
  double aside_at = -1.0;
  double min_y_aside = 1e9;
  double min_gap = 1e9;
  scene.sim.on_step = [&](HumanSim& s) {
    if (scene.model->state() == ConflictState::kBlocked && blocked_at < 0.0) blocked_at = s.time;
    if (scene.model->stepping_aside()) {
      if (aside_at < 0.0) aside_at = s.time;
      min_y_aside = std::min(min_y_aside, s.tracks[0].pose.y);
    }
    min_gap = std::min(min_gap, scene.robot_distance() - 0.3 - s.robot_radius);
    // The robot waits until the human has stood aside for 3 s, then drives down the corridor.
    if (aside_at > 0.0 && s.time > aside_at + 3.0) s.robot.pose.x -= 0.4 * s.dt;
    s.robot.velocity.vx = aside_at > 0.0 && s.time > aside_at + 3.0 ? 0.4 : 0.0;
  };
  ASSERT_TRUE(scene.sim.run(60.0));
  ASSERT_GT(blocked_at, 0.0);
  ASSERT_GT(aside_at, 0.0) << "it never stepped aside";
  EXPECT_GE(aside_at - blocked_at, 5.0 - 1e-6) << "yield_after";
  EXPECT_LT(aside_at - blocked_at, 5.5);
  EXPECT_LT(min_y_aside, 2.0 - 0.8) << "to its right (-y), out of the robot's way";
  EXPECT_GT(min_gap, 0.0) << "the robot passed without contact";
  EXPECT_TRUE(scene.model->finished()) << "back on its path to the goal after the robot passed";
}

TEST(ConflictAwareModel, NonStopDoesNotStop) {
  CorridorScene scene({{"attitude", std::string("non_stop")}});
  double min_speed = 1e9;
  double min_distance = 1e9;
  scene.sim.on_step = [&](HumanSim& s) {
    EXPECT_EQ(scene.model->state(), ConflictState::kIdle);
    if (s.time > 2.0 && !scene.model->finished()) min_speed = std::min(min_speed, speed(s.tracks[0]));
    min_distance = std::min(min_distance, scene.robot_distance());
  };
  ASSERT_TRUE(scene.sim.run(25.0));
  EXPECT_GT(min_speed, 0.9) << "walks on at about its 1.1 m/s";
  EXPECT_LT(min_distance, 0.3 + 0.34) << "it walked through the robot's disc: the robot has to move";
  EXPECT_TRUE(scene.model->finished());
}

TEST(ConflictAwareModel, HarassStandsTwoMetresInFrontOfTheRobot) {
  GridPlanner planner;
  HumanSim sim(hanav::testing::open_map(20, 12));
  sim.planner = &planner;
  sim.robot.pose = {12.0, 5.0, std::numbers::pi};  // facing -x: its front is (10, 5)
  auto& model =
      sim.add<ConflictAwareModel>(walker(1, {2.0, 5.0, 0.0}, {18.0, 5.0}), {{"attitude", std::string("harass")}});
  ASSERT_TRUE(sim.run(15.0));
  EXPECT_LE(hanav::distance(sim.tracks[0].pose, Pose2D{10.0, 5.0, 0.0}), 0.4);
  EXPECT_NEAR(hanav::distance(sim.tracks[0].pose, sim.robot.pose), 2.0, 0.4);
  EXPECT_NEAR(sim.tracks[0].pose.theta, 0.0, 0.2) << "faces the robot";
  EXPECT_FALSE(model.finished());

  sim.robot.pose.theta = std::numbers::pi / 2;  // the robot turns: its front is now (12, 7)
  ASSERT_TRUE(sim.run(25.0));
  EXPECT_LE(hanav::distance(sim.tracks[0].pose, Pose2D{12.0, 7.0, 0.0}), 0.4);
  EXPECT_NEAR(sim.tracks[0].pose.theta, -std::numbers::pi / 2, 0.2);
  EXPECT_GE(model.plans(), 120) << "replans at 5 Hz";
  EXPECT_FALSE(model.finished());
}

TEST(ConflictAwareModel, StopLookStopsOnceToLookAtTheRobot) {
  HumanSim sim(hanav::testing::open_map(20, 6));
  sim.robot.pose = {10.0, 3.5, 0.0};  // 1.5 m beside the path: not a blocker
  auto& model = sim.add<ConflictAwareModel>(walker(1, {2.0, 2.0, 0.0}, {18.0, 2.0}, 1.1),
                                            {{"attitude", std::string("stop_look")}});
  double look_start = -1.0;
  double look_end = -1.0;
  int look_phases = 0;
  bool was_looking = false;
  double max_speed_while_looking = 0.0;
  double max_heading_error = 0.0;
  sim.on_step = [&](HumanSim& s) {
    const bool looking = model.looking();
    if (looking && !was_looking) {
      ++look_phases;
      look_start = s.time;
      EXPECT_LE(hanav::distance(s.tracks[0].pose, s.robot.pose), 2.0 + 0.1);
    }
    if (!looking && was_looking) look_end = s.time;
    if (looking && s.time > look_start + 1.5) {  // stopping takes a few relaxation times
      max_speed_while_looking = std::max(max_speed_while_looking, speed(s.tracks[0]));
      const double bearing = std::atan2(s.robot.pose.y - s.tracks[0].pose.y, s.robot.pose.x - s.tracks[0].pose.x);
      max_heading_error =
          std::max(max_heading_error, std::abs(hanav::normalize_angle(bearing - s.tracks[0].pose.theta)));
    }
    was_looking = looking;
  };
  ASSERT_TRUE(sim.run(30.0));
  EXPECT_EQ(look_phases, 1) << "looks once";
  EXPECT_NEAR(look_end - look_start, 2.0, 0.11);
  EXPECT_LT(max_speed_while_looking, 0.08);
  EXPECT_LT(max_heading_error, 0.05);
  EXPECT_TRUE(model.finished());
}

// A wall across the way from (2, 2) to its goal (8, 2), open only above y = 8.
Costmap wall_across() {
  Costmap map = hanav::testing::open_map(10, 10);
  hanav::testing::add_wall(map, 5.0, 0.0, 5.3, 8.0);
  return map;
}

TEST(ConflictAwareModel, FollowsThePlannedPathAroundAWall) {
  GridPlanner planner;
  HumanSim sim(wall_across());
  sim.planner = &planner;
  auto& model = sim.add<ConflictAwareModel>(walker(1, {2.0, 2.0, 0.0}, {8.0, 2.0}));
  double max_y = 0.0;
  sim.on_step = [&](HumanSim& s) { max_y = std::max(max_y, s.tracks[0].pose.y); };
  ASSERT_TRUE(sim.run(30.0));
  EXPECT_TRUE(model.finished());
  EXPECT_GT(max_y, 8.0) << "went round the end of the wall";
  EXPECT_GT(model.path().size(), 2u);

  HumanSim straight(wall_across());  // control: no planner, a straight line into the wall
  auto& lost = straight.add<ConflictAwareModel>(walker(1, {2.0, 2.0, 0.0}, {8.0, 2.0}));
  ASSERT_TRUE(straight.run(30.0));
  EXPECT_FALSE(lost.finished());
  EXPECT_EQ(lost.path().size(), 2u);
  EXPECT_LT(straight.tracks[0].pose.x, 5.0 - 0.3) << "held off the wall";
}

TEST(ConflictAwareModel, TwoCooperativeHumansWhoStepAsideHeadOnInACorridorGetPast) {
  GridPlanner planner;
  HumanSim sim(corridor_with_alcove());
  sim.planner = &planner;
  auto& a = sim.add<ConflictAwareModel>(walker(1, {2.0, 2.0, 0.0}, {18.0, 2.0}, 1.1), {{"step_aside", true}});
  auto& b =
      sim.add<ConflictAwareModel>(walker(2, {18.0, 2.0, std::numbers::pi}, {2.0, 2.0}, 1.1), {{"step_aside", true}});
  double min_gap = 1e9;
  bool both_blocked = false;
  sim.on_step = [&](HumanSim& s) {
    min_gap = std::min(min_gap, hanav::distance(s.tracks[0].pose, s.tracks[1].pose) - 0.6);
    both_blocked = both_blocked || (a.state() == ConflictState::kBlocked && b.state() == ConflictState::kBlocked);
  };
  ASSERT_TRUE(sim.run(60.0));
  EXPECT_TRUE(both_blocked) << "they meet and wait for each other first";
  EXPECT_GT(min_gap, 0.0);
  EXPECT_TRUE(a.finished());
  EXPECT_TRUE(b.finished());
}

TEST(ConflictAwareModel, SameSeedSameTrajectory) {
  const auto run = [](std::uint64_t seed) {
    CorridorScene scene({{"fluctuation", 0.3}, {"step_aside", true}, {"yield_after", 3.0}}, seed);
    std::vector<double> xs;
    scene.sim.on_step = [&](HumanSim& s) {
      xs.push_back(s.tracks[0].pose.x);
      xs.push_back(s.tracks[0].pose.y);
      xs.push_back(s.tracks[0].pose.theta);
    };
    EXPECT_TRUE(scene.sim.run(20.0));
    return xs;
  };
  EXPECT_EQ(run(1), run(1));
  EXPECT_NE(run(1), run(2)) << "the fluctuation draws from the seed";
}

TEST(ConflictAwareModel, BadConfigurationIsRejectedWithAMessage) {
  const hanav::ParamSchema schema = ConflictAwareModel::schema();
  const hanav::ParamSpec* attitude = schema.find("attitude");
  ASSERT_NE(attitude, nullptr);
  EXPECT_EQ(attitude->choices.size(), 4u) << "the host rejects other strings from the schema";

  hanav::testing::FakeHost host;
  ConflictAwareModel model;
  Status s = model.configure(
      hanav::testing::params_from_schema(ConflictAwareModel::schema(), {{"attitude", std::string("rude")}}), host);
  EXPECT_EQ(s.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(), "conflict_aware: attitude 'rude' is not one of cooperative, non_stop, stop_look, harass");

  s = model.configure(
      hanav::testing::params_from_schema(ConflictAwareModel::schema(), {{"look_ahead", 1.0}, {"approach_dist", 1.5}}),
      host);
  EXPECT_EQ(s.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("look_ahead (1 m) must exceed approach_dist (1.5 m)"), std::string::npos) << s.message();

  ASSERT_TRUE(model.configure(hanav::testing::params_from_schema(ConflictAwareModel::schema()), host));
  hanav::HumanAgent agent = walker(9, {0, 0, 0}, {1, 0});
  agent.speed = std::nan("");
  s = model.reset(agent, 1);
  EXPECT_EQ(s.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("human 9"), std::string::npos) << s.message();
}

}  // namespace
