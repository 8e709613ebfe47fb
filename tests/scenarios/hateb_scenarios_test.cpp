// HATEB in closed loop (issue #8, label `scenario`): `hanav run` of a human crossing in open space
// and a human coming head-on in a wide corridor with the hateb_local pipeline. The robot reaches its
// goal without contact, the discs keep at least min_human_robot_dist (0.6 m) apart, and the plans
// the run logged (plans.csv) show the human's band bending away from the robot's.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../unit/cli_support.hpp"

namespace fs = std::filesystem;
using hanav::testing::run_hanav;

namespace {

const std::string kSource = HANAV_SOURCE_DIR;
constexpr double kSafetyDistance = 0.6;  // hateb_local's human_robot_safety min_human_robot_dist

struct Knot {
  double x, y, theta;
};
// plans.csv: per cycle time, band (0 robot, else human id) -> knots.
using Plans = std::map<double, std::map<int, std::vector<Knot>>>;

Plans read_plans(const fs::path& file) {
  Plans plans;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // t,band,knot,x,y,theta,knot_t
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell[7];
    for (std::string& c : cell) std::getline(row, c, ',');
    plans[std::stod(cell[0])][std::stoi(cell[1])].push_back({std::stod(cell[3]), std::stod(cell[4]), std::stod(cell[5])});
  }
  return plans;
}

// The largest sideways bend of a human band away from the robot over all cycles (m): at each knot,
// the human knot's offset from the line the human faces at its first knot, counted when the robot's
// knot of the same index lies on the other side of that line.
double largest_bend_away(const Plans& plans, int human) {
  double best = 0.0;
  for (const auto& [t, bands] : plans) {
    const auto h = bands.find(human);
    const auto r = bands.find(0);
    if (h == bands.end() || r == bands.end() || h->second.size() < 2) continue;
    const Knot& o = h->second.front();
    const double dx = std::cos(o.theta), dy = std::sin(o.theta);
    for (std::size_t i = 1; i < h->second.size() && i < r->second.size(); ++i) {
      const double human_side = dx * (h->second[i].y - o.y) - dy * (h->second[i].x - o.x);
      const double robot_side = dx * (r->second[i].y - o.y) - dy * (r->second[i].x - o.x);
      if (human_side * robot_side < 0.0) best = std::max(best, std::abs(human_side));
    }
  }
  return best;
}

class HatebScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(HatebScenario, ReachesTheGoalKeepsTheSafetyDistanceAndTheHumanBandBendsAway) {
  const std::string scenario = GetParam();
  const fs::path out = fs::path(::testing::TempDir()) / ("hateb_" + scenario);
  fs::remove_all(out);
  const auto r = run_hanav("run " + kSource + "/configs/scenarios/" + scenario +
                           ".yaml --set run.pipeline=../pipelines/hateb_local.yaml --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("expect success              holds"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("expect collisions           holds"), std::string::npos) << r.out;
  std::ifstream metrics_file(out / "metrics.json");
  const nlohmann::json metrics = nlohmann::json::parse(metrics_file);
  EXPECT_TRUE(metrics["success"].get<bool>());
  EXPECT_EQ(metrics["collisions"].get<int>(), 0);
  EXPECT_GE(metrics["min_clearance"].get<double>(), kSafetyDistance) << "discs closer than the safety distance";
  const Plans plans = read_plans(out / "plans.csv");
  ASSERT_FALSE(plans.empty());
  int cycles_with_a_human_band = 0;
  for (const auto& [t, bands] : plans) cycles_with_a_human_band += bands.count(1) > 0 ? 1 : 0;
  EXPECT_GT(cycles_with_a_human_band, 10) << "the human was planned as a band";
  EXPECT_GT(largest_bend_away(plans, 1), 0.1) << "the human's band never bent away from the robot's";
  // The trajectory picture draws plans of chosen cycles.
  std::ifstream svg_file(out / "trajectory.svg");
  const std::string svg((std::istreambuf_iterator<char>(svg_file)), std::istreambuf_iterator<char>());
  EXPECT_NE(svg.find("class=\"plan\""), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(HumanBands, HatebScenario, ::testing::Values("open_space_crossing", "wide_corridor"));

// The band planner's `predictor` chooses the predictor for the humans (issue #9): each of
// hateb_local's four runs the crossing to the goal without contact; goal_bayes logs its posterior,
// which settles on the human's real goal among decoys; behind_robot's guess (the human heads for a
// point behind the robot) gives other human bands than the constant-velocity prediction.
struct PredictorRun {
  int exit_code = -1;
  std::string out;
  fs::path folder;
};

PredictorRun run_with_predictor(const std::string& predictor, const std::string& extra = "") {
  PredictorRun r;
  r.folder = fs::path(::testing::TempDir()) / ("hateb_predictor_" + predictor);
  fs::remove_all(r.folder);
  const auto result = run_hanav("run " + kSource + "/configs/scenarios/open_space_crossing.yaml"
                                " --set run.pipeline=../pipelines/hateb_local.yaml"
                                " --set pipeline.nodes.local_planner.params.predictor=" + predictor + " " + extra +
                                " --out " + r.folder.string());
  r.exit_code = result.exit_code;
  r.out = result.out;
  return r;
}

using hanav::testing::read_text;

TEST(HatebPredictors, EveryPredictorDrivesTheCrossingAndGoalBayesFindsTheGoal) {
  for (const char* name : {"velocity", "external", "behind"}) {
    // behind_robot plans the human's path through the robot's own place (to a point behind it), a
    // head-on conflict the band resolves differently for starts 1 cm apart: min_human_distance
    // 0.93-1.07 m over robot starts y = 5.98..6.02 (0.97-1.34 m with the A* of before 2026-12-24).
    // The scenario's 1.0 m holds for the other predictors; behind is held to 0.9 m.
    const PredictorRun r =
        run_with_predictor(name, std::string(name) == "behind" ? "--set expect.min_human_distance=0.9" : "");
    EXPECT_EQ(r.exit_code, 0) << name << "\n" << r.out;
    EXPECT_EQ(read_text(r.folder / "beliefs.csv"), "t,human,goal_x,goal_y,probability\n") << name;
  }
  // Decoy goals to the sides of the human's way (it walks from (6.5, 0.5) to (6.5, 11)).
  const PredictorRun goal = run_with_predictor(
      "goal", "--set pipeline.nodes.predictions.predictors.goal.params.goals_x=[1.0,14.0]"
              " --set pipeline.nodes.predictions.predictors.goal.params.goals_y=[1.0,1.5]");
  ASSERT_EQ(goal.exit_code, 0) << goal.out;
  std::ifstream in(goal.folder / "beliefs.csv");
  std::string line;
  std::getline(in, line);
  int late_rows = 0, late_sure = 0;
  std::map<double, double> total;  // per cycle: the probabilities sum to 1
  while (std::getline(in, line)) {
    double t, human, gx, gy, p;
    char c;
    std::stringstream row(line);
    row >> t >> c >> human >> c >> gx >> c >> gy >> c >> p;
    total[t] += p;
    if (t > 2.0 && std::abs(gx - 6.5) < 1e-6 && std::abs(gy - 11.0) < 1e-6) {
      ++late_rows;
      late_sure += p > 0.9 ? 1 : 0;
    }
  }
  EXPECT_GT(late_rows, 10);
  EXPECT_EQ(late_sure, late_rows) << "after 2 s of walking the posterior is not on the human's goal";
  for (const auto& [t, sum] : total) EXPECT_NEAR(sum, 1.0, 1e-5) << t;  // beliefs.csv has 6 decimals
  EXPECT_NE(read_text(goal.folder / "beliefs.svg").find("goal (6.5, 11.0)"), std::string::npos);
  // Another prediction, another plan.
  EXPECT_NE(read_text(fs::path(::testing::TempDir()) / "hateb_predictor_behind" / "plans.csv"),
            read_text(fs::path(::testing::TempDir()) / "hateb_predictor_velocity" / "plans.csv"));
}

TEST(HatebPredictors, TheReportShowsTheGoalPosteriors) {
  const fs::path out = fs::path(::testing::TempDir()) / "hateb_predictor_report";
  fs::remove_all(out);
  const auto r = run_hanav("eval " + kSource + "/configs/scenarios/open_space_crossing.yaml --pipeline " + kSource +
                           "/configs/pipelines/hateb_local.yaml --repetitions 1"
                           " --set pipeline.nodes.local_planner.params.predictor=goal --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string html = read_text(out / "report.html");
  EXPECT_NE(html.find("runs/open_space_crossing/hateb_local/seed_1/beliefs.svg"), std::string::npos);
  EXPECT_NE(html.find("goal posteriors"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "runs/open_space_crossing/hateb_local/seed_1/beliefs.svg"));
}

TEST(HatebPredictors, ABandPredictorThatIsNoInstanceIsRefusedWithItsKey) {
  const auto r = run_hanav("validate " + kSource + "/configs/pipelines/hateb_local.yaml --set nodes.local_planner.params.predictor=nope");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("nodes.local_planner.params.predictor"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("velocity, goal, behind, external"), std::string::npos) << r.out;
}

}  // namespace

namespace {

// The CoHAN pipeline (issue #10): the mode policy runs in the cycle. Crossing in open space it bands
// the human (DualBand) and reaches the goal; the pillar corridor, where the baseline deadlocks, it
// solves in DualBand without contact.
TEST(CohanPipeline, TheModePolicyChoosesTheModesInTheCycle) {
  auto r = run_hanav("validate " + kSource + "/configs/pipelines/cohan.yaml " + kSource + "/configs/pipelines/cohan_velobs.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  r = run_hanav("run " + kSource + "/configs/scenarios/open_space_crossing.yaml --pipeline " + kSource + "/configs/pipelines/cohan.yaml");
  EXPECT_NE(r.out.find("success            yes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("DualBand at"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("Backoff at"), std::string::npos) << r.out;
  // The pillar corridor is solved in DualBand (one of them waits in a bay) where the baseline deadlocks.
  r = run_hanav("run " + kSource + "/configs/scenarios/pillar_corridor.yaml --pipeline " + kSource + "/configs/pipelines/cohan.yaml");
  EXPECT_NE(r.out.find("success            yes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("collisions         0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("DualBand at"), std::string::npos) << r.out;
  // DualBand -> VelObs -> Backoff in this order: scenario_cohan_narrow_corridor_insisting (its expect block).
}

// Door crossing with the standing human in the opening (tests/scenarios/cohan/
// cohan_door_crossing_{facing,away}.yaml; their expect blocks run as scenario_cohan_door_crossing_*):
// facing the door, he has the shorter way (above him) in front of him and the robot takes it; with
// his back to the door that way is behind him, and the robot takes the longer way below him, in his
// sight (the paper's Fig. 4); without the visibility layer it takes the shorter way again. In both
// runs most of the time the robot spends within the human layers' reach (1.254 m) of him is in his
// front half-plane.
TEST(CohanDoorCrossing, TheRobotTakesTheWayTheStandingHumanCanSee) {
  constexpr double kHumanX = 9.5, kHumanY = 3.0, kReach = 1.254;
  struct Passage {
    double crossing_y = std::nan("");  // the robot's y where it first reaches x = kHumanX
    double path_length = 0.0;
    int near = 0, near_in_front = 0;
  };
  const auto run = [&](const std::string& kind, double human_yaw, const std::string& sets) {
    const fs::path out = fs::path(::testing::TempDir()) / ("cohan_door_crossing_" + kind + (sets.empty() ? "" : "_set"));
    fs::remove_all(out);
    const auto r = run_hanav("run " + kSource + "/tests/scenarios/cohan/cohan_door_crossing_" + kind + ".yaml --out " +
                             out.string() + sets);
    EXPECT_EQ(r.exit_code, 0) << kind << "\n" << r.out;
    Passage p;
    std::ifstream steps(out / "steps.csv");
    std::string line;
    std::getline(steps, line);  // t,x,y,...
    double px = std::nan(""), py = std::nan("");
    while (std::getline(steps, line)) {
      std::stringstream row(line);
      std::string cell[3];
      for (std::string& c : cell) std::getline(row, c, ',');
      const double x = std::stod(cell[1]), y = std::stod(cell[2]);
      if (!std::isnan(px)) p.path_length += std::hypot(x - px, y - py);
      px = x;
      py = y;
      if (std::isnan(p.crossing_y) && x >= kHumanX) p.crossing_y = y;
      if (std::hypot(x - kHumanX, y - kHumanY) < kReach) {
        ++p.near;
        if (std::cos(human_yaw) * (x - kHumanX) + std::sin(human_yaw) * (y - kHumanY) > 0.0) ++p.near_in_front;
      }
    }
    return p;
  };
  const Passage facing = run("facing", 2.36, ""), away = run("away", -0.79, "");
  // The same back-turned run without the visibility layer (amplitude 0 in both costmaps) takes the
  // shorter way above him: it is the layer that chooses.
  const Passage blind = run("away", -0.79,
                            " --set pipeline.nodes.global_costmap.layers.3.params.amplitude=0"
                            " --set pipeline.nodes.local_costmap.layers.3.params.amplitude=0");
  EXPECT_GT(blind.crossing_y, kHumanY) << "without the visibility layer: above him";
  EXPECT_GT(facing.crossing_y, kHumanY) << "facing: the shorter way, above him";
  EXPECT_LT(away.crossing_y, kHumanY) << "back turned: the way below him, in front of him";
  EXPECT_GT(away.path_length, facing.path_length + 0.1);
  for (const Passage* p : {&facing, &away}) {
    EXPECT_GT(p->near, 20);
    EXPECT_GT(p->near_in_front, 0.6 * p->near) << p->near_in_front << " of " << p->near;
  }
}

// The crowd hall (configs/scenarios/crowd_hall.yaml: 18 social-force pedestrians, respawning), seeds
// 1-10, with the CoHAN pipeline and its crowd configuration (VelObs only, as the paper ran crowds):
// no contact in any run. cohan_velobs also crosses the hall in at least 8 of the 10 (10 measured);
// full cohan mostly times out there, waiting for still humans (docs/results/eval.md).
TEST(CohanCrowdHall, NoContactOverTenSeeds) {
  const fs::path out = fs::path(::testing::TempDir()) / "cohan_crowd_hall";
  fs::remove_all(out);
  const auto r = run_hanav("eval " + kSource + "/configs/scenarios/crowd_hall.yaml --pipeline " + kSource +
                           "/configs/pipelines/cohan.yaml --pipeline " + kSource +
                           "/configs/pipelines/cohan_velobs.yaml --repetitions 10 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  ASSERT_EQ(summary.size(), 2u);
  std::set<std::string> pipelines;
  for (const auto& row : summary) pipelines.insert(row.at("pipeline").get<std::string>());
  EXPECT_EQ(pipelines, (std::set<std::string>{"cohan", "cohan_velobs"}));
  for (const auto& row : summary) {
    const std::string pipeline = row.at("pipeline").get<std::string>();
    EXPECT_EQ(row.at("repetitions").get<int>(), 10) << pipeline;
    EXPECT_EQ(row.at("collisions").get<int>(), 0) << pipeline;
    if (pipeline == "cohan_velobs") {
      EXPECT_GE(row.at("success_rate").get<double>(), 0.8);
    }
  }
}

// The CoHAN bad-input behaviour tests (tests/scenarios/cohan/cohan_bad_*.yaml; their expect blocks
// run as scenario_cohan_bad_*): in each, every command stays within the pr2 profile's limits, every
// cycle is in one of the four modes, and the run ends with an end line in events.csv; with humans
// inside the footprint the robot still reaches its goal.
TEST(CohanBadInput, CommandsStayWithinTheLimitsTheModeIsDefinedAndTheRunEnds) {
  constexpr double kVx = 0.7, kVxBack = 0.4, kVy = 0.7, kOmega = 1.2, kEps = 1e-9;  // configs/robots/pr2.yaml
  for (const char* name : {"human_on_goal", "goal_in_obstacle", "human_in_footprint", "tracker_stops", "backoff_blocked"}) {
    const fs::path out = fs::path(::testing::TempDir()) / (std::string("cohan_bad_") + name);
    fs::remove_all(out);
    const auto r = run_hanav("run " + kSource + "/tests/scenarios/cohan/cohan_bad_" + name + ".yaml --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << name << "\n" << r.out;
    std::ifstream steps(out / "steps.csv");
    std::string line;
    std::getline(steps, line);  // t,x,y,theta,vx,vy,omega,cmd_vx,cmd_vy,cmd_omega,mode
    int rows = 0;
    while (std::getline(steps, line)) {
      std::stringstream row(line);
      std::string cell[11];
      for (std::string& c : cell) std::getline(row, c, ',');
      const double vx = std::stod(cell[7]), vy = std::stod(cell[8]), omega = std::stod(cell[9]);
      ASSERT_TRUE(vx <= kVx + kEps && vx >= -kVxBack - kEps && std::abs(vy) <= kVy + kEps && std::abs(omega) <= kOmega + kEps)
          << name << ": " << line;
      ASSERT_TRUE(cell[10] == "SingleBand" || cell[10] == "DualBand" || cell[10] == "VelObs" || cell[10] == "Backoff")
          << name << ": " << line;
      ++rows;
    }
    EXPECT_GT(rows, 100) << name;
    const std::string events = read_text(out / "events.csv");
    EXPECT_NE(events.find(",end,,"), std::string::npos) << name;
    // Humans inside the footprint: the robot still plans its way out and reaches the goal (a
    // standing human's layer `body` must not wall it in).
    if (std::string(name) == "human_in_footprint") {
      EXPECT_NE(events.find(",end,,goal_reached"), std::string::npos) << events;
    }
    // No free backoff pose: the policy says so and waits in place (not a step behind).
    if (std::string(name) == "backoff_blocked") {
      EXPECT_NE(events.find("left, right and behind are blocked, waiting in place"), std::string::npos) << events;
    }
  }
}

}  // namespace
