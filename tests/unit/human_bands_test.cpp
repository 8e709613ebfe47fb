// Human bands (framework/optim/human_bands; issue #8): which humans get a band, how a band starts
// from the prediction and is warm-started per id, and the band planner planning with human bands
// through every bad input of the issue (NaN tracks, repeated ids, a human on the robot's start or
// goal, empty or short predictions, vanishing and teleporting humans, more humans than the limit):
// the robot keeps planning, commands stay within the limits, nothing crashes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "framework/optim/band_planner.hpp"
#include "framework/pipeline/plugin_host_impl.hpp"
#include "framework/plugin_host/plugin_registry.hpp"

namespace hf = hanav::framework;
namespace opt = hanav::framework::optim;
using hanav::Knot;

namespace {

hanav::HumanTrack track(int id, double x, double y, double vx = 0.0, double vy = 0.0) {
  hanav::HumanTrack h;
  h.id = id;
  h.pose = {x, y, std::atan2(vy, vx == 0.0 && vy == 0.0 ? 1.0 : vx)};
  h.velocity = {vx, vy, 0.0};
  h.radius = 0.3;
  h.state = hanav::HumanState::kMoving;
  return h;
}

// Constant-velocity predictions, 0.1 s apart over `horizon` s.
std::vector<hanav::HumanPrediction> predict(const hanav::WorldSnapshot& world, double horizon = 5.0) {
  std::vector<hanav::HumanPrediction> out;
  for (const hanav::HumanTrack& h : world.humans) {
    hanav::HumanPrediction p;
    p.human_id = h.id;
    for (int k = 0; k * 0.1 <= horizon + 1e-9; ++k) {
      const double t = 0.1 * k;
      p.path.push_back({{h.pose.x + t * h.velocity.vx, h.pose.y + t * h.velocity.vy, h.pose.theta}, h.velocity, t});
    }
    out.push_back(std::move(p));
  }
  return out;
}

opt::Band robot_band(int n = 11, double dt = 0.3) {
  opt::Band b;
  for (int i = 0; i < n; ++i) b.push_back({0.2 * i, 0.0, 0.0, i + 1 < n ? dt : 0.0});
  return b;
}

std::vector<int> ids(const opt::HumanBands& bands) {
  std::vector<int> out;
  for (const hanav::BandedHuman& h : bands.banded()) out.push_back(h.id);
  return out;
}

opt::HumanBands configured(int max_bands, double radius = 10.0, bool front_only = true) {
  opt::HumanBands bands;
  opt::HumanBandSettings s;
  s.max_bands = max_bands;
  s.radius = radius;
  s.front_only = front_only;
  s.nominal_samples = 3;
  bands.configure(s);
  return bands;
}

TEST(HumanBands, TheNearestHumansInFrontWithinTheRadiusGetBands) {
  hanav::WorldSnapshot world;  // robot at the origin facing +x
  world.humans = {track(5, 3.0, 0.0), track(2, 1.0, 1.0), track(9, -1.0, 0.0), track(4, 12.0, 0.0), track(7, 2.0, -2.0)};
  const auto predictions = predict(world);
  const opt::Band robot = robot_band();
  opt::HumanBands bands = configured(2);
  bands.update(world, nullptr, predictions, robot);
  EXPECT_EQ(ids(bands), (std::vector<int>{2, 7}));  // 1.41 m and 2.83 m; 9 is behind, 4 beyond 10 m
  opt::HumanBands all_around = configured(8, 10.0, /*front_only=*/false);
  all_around.update(world, nullptr, predictions, robot);
  EXPECT_EQ(ids(all_around), (std::vector<int>{9, 2, 7, 5}));
  // The mode policy's list wins over the node's rule (order kept, unknown ids ignored).
  const std::vector<int> requested{5, 42, 9};
  bands.update(world, &requested, predictions, robot);
  EXPECT_EQ(ids(bands), (std::vector<int>{5, 9}));
}

TEST(HumanBands, BadTracksAreSkippedAndTheLimitHolds) {
  hanav::WorldSnapshot world;
  world.humans = {track(1, 1.0, 0.5), track(1, 1.5, 0.5), track(2, 2.0, 0.0), track(3, 2.5, 0.0)};
  world.humans[2].pose.x = std::numeric_limits<double>::quiet_NaN();
  for (int id = 10; id < 30; ++id) world.humans.push_back(track(id, 3.0 + 0.1 * id, 0.0));
  const auto predictions = predict(world);
  opt::HumanBands bands = configured(8);
  bands.update(world, nullptr, predictions, robot_band());
  const std::vector<int> got = ids(bands);
  ASSERT_EQ(got.size(), static_cast<std::size_t>(opt::kMaxHumanBands));
  EXPECT_EQ(got[0], 1);
  EXPECT_EQ(std::count(got.begin(), got.end(), 1), 1);  // the repeated id once, its first report
  EXPECT_EQ(std::count(got.begin(), got.end(), 2), 0);  // the NaN track never
  EXPECT_DOUBLE_EQ(bands.banded()[0].band[0].x, 1.0);
}

TEST(HumanBands, ABandStartsAtTheTrackAndFollowsThePredictionAtTheRobotKnotTimes) {
  hanav::WorldSnapshot world;
  world.humans = {track(3, 4.0, 1.0, -1.0, 0.0)};
  auto predictions = predict(world, /*horizon=*/1.5);  // shorter than the 3 s robot band
  const opt::Band robot = robot_band();
  opt::HumanBands bands = configured(1);
  bands.update(world, nullptr, predictions, robot);
  ASSERT_EQ(bands.count(), 1);
  const hanav::BandedHuman& h = bands.banded()[0];
  ASSERT_EQ(h.band.size(), 6u);  // robot knots 0..5 (t = 0 .. 1.5 s): up to the prediction's end
  EXPECT_EQ(h.id, 3);
  EXPECT_EQ(h.prediction, &predictions[0].path);
  EXPECT_DOUBLE_EQ(h.start_velocity.vx, -1.0);
  EXPECT_DOUBLE_EQ(h.nominal_speed, 1.0);
  for (std::size_t i = 0; i < h.band.size(); ++i) {
    const double t = 0.3 * static_cast<double>(i);  // human knot i at robot knot i's time
    EXPECT_NEAR(h.band[i].x, 4.0 - t, 1e-12) << i;
    EXPECT_NEAR(h.band[i].y, 1.0, 1e-12);
    if (i + 1 < h.band.size()) {
      EXPECT_DOUBLE_EQ(h.band[i].dt, robot[i].dt);
    }
  }
  EXPECT_DOUBLE_EQ(h.band.back().dt, 0.0);
  // No prediction, an empty one, or one with NaN: no band, the robot plans alone.
  predictions[0].path.clear();
  bands.update(world, nullptr, predictions, robot);
  EXPECT_EQ(bands.count(), 0);
  bands.update(world, nullptr, {}, robot);
  EXPECT_EQ(bands.count(), 0);
  predictions = predict(world);
  predictions[0].path[3].pose.y = std::numeric_limits<double>::infinity();
  bands.update(world, nullptr, predictions, robot);
  EXPECT_EQ(bands.count(), 0);
}

TEST(HumanBands, WarmStartPerIdRebuildOnAJumpDropWhenGone) {
  hanav::WorldSnapshot world;
  world.humans = {track(3, 4.0, 1.0, -1.0, 0.0)};
  const opt::Band robot = robot_band();
  opt::HumanBands bands = configured(1);
  bands.update(world, nullptr, predict(world), robot);
  // The "optimised" band bends 0.5 m to the left after its start.
  opt::Band& band = *bands.problem_bands()[0].knots;
  for (std::size_t i = 1; i < band.size(); ++i) band[i].y += 0.5;
  // 0.3 s later the human is where the band expected it: the bent band is kept, advanced by 0.3 s.
  world.time = 0.3;
  world.humans[0].pose.x = 3.7;
  bands.update(world, nullptr, predict(world), robot);
  ASSERT_EQ(bands.count(), 1);
  const std::span<const Knot> warm = bands.banded()[0].band;
  EXPECT_DOUBLE_EQ(warm[0].x, 3.7);  // the start is the tracked pose
  EXPECT_DOUBLE_EQ(warm[0].y, 1.0);
  EXPECT_NEAR(warm[1].y, 1.5, 1e-12);  // the old knot 2, now at t = 0.3 s
  EXPECT_NEAR(warm[1].x, 3.4, 1e-12);
  // A teleport: rebuilt from the prediction (no bend).
  world.time = 0.6;
  world.humans[0].pose = {0.5, 3.0, 0.0};
  bands.update(world, nullptr, predict(world), robot);
  ASSERT_EQ(bands.count(), 1);
  EXPECT_NEAR(bands.banded()[0].band[1].y, 3.0, 1e-12);
  EXPECT_NEAR(bands.banded()[0].band[1].x, 0.2, 1e-12);
  // Gone: no band, and no state left to warm-start from if it comes back elsewhere.
  world.time = 0.9;
  world.humans.clear();
  bands.update(world, nullptr, {}, robot);
  EXPECT_EQ(bands.count(), 0);
}

TEST(HumanBands, NominalSpeedIsTheMovingAverageOfTheTrackedSpeed) {
  hanav::WorldSnapshot world;
  opt::HumanBands bands = configured(1);  // 3 samples
  const double speeds[] = {0.4, 1.0, 1.6, 0.1};
  const double expected[] = {0.4, 0.7, 1.0, 0.9};
  for (int k = 0; k < 4; ++k) {
    world.time = 0.1 * k;
    world.humans = {track(1, 3.0, 0.0, -speeds[k], 0.0)};
    bands.update(world, nullptr, predict(world), robot_band());
    ASSERT_EQ(bands.count(), 1);
    EXPECT_NEAR(bands.banded()[0].nominal_speed, expected[k], 1e-12) << k;
  }
}

// ---- The band planner with human bands. -------------------------------------------------------
// r = max(0, 1.2 - |p_r,i - p_h,i|): keeps the robot and each human band apart (numeric Jacobian).
class Apart final : public hanav::Term {
 public:
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::TermSignature signature() const override {
    return {hanav::TermBands::kRobotAndHuman, 1, 1, hanav::TermPlacement::kEveryWindow, false};
  }
  bool evaluate(const hanav::TermInput& in, std::span<double> r, double*) const override {
    r[0] = std::max(0.0, 1.2 - hanav::planar_norm(in.robot[0].x - in.human[0].x, in.robot[0].y - in.human[0].y));
    return true;
  }
};
// r = (x_{i+1} - 2 x_i + x_{i-1}, same for y) on every band: smoothness.
class Smooth final : public hanav::Term {
 public:
  explicit Smooth(hanav::TermBands bands) : bands_(bands) {}
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::TermSignature signature() const override { return {bands_, 3, 2, hanav::TermPlacement::kEveryWindow, false}; }
  bool evaluate(const hanav::TermInput& in, std::span<double> r, double*) const override {
    const std::span<const Knot> k = bands_ == hanav::TermBands::kRobot ? in.robot : in.human;
    r[0] = k[0].x - 2 * k[1].x + k[2].x;
    r[1] = k[0].y - 2 * k[1].y + k[2].y;
    return true;
  }

 private:
  hanav::TermBands bands_;
};

class HumanBandPlannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    hf::PluginSearchPath path;
    path.entries = {HANAV_PLUGIN_DIR};
    ASSERT_TRUE(registry_.load_search_path(path).empty());
    hf::PluginPtr<hanav::Solver> solver;
    ASSERT_TRUE(registry_.create<hanav::Solver>("lm", solver));
    hanav::Params params;
    params.set("initial_damping", 1e-5);
    params.set("max_retries", std::int64_t{10});
    params.set("gradient_tolerance", 1e-10);
    params.set("step_tolerance", 1e-12);
    ASSERT_TRUE(solver->configure(params, host_));
    std::vector<opt::PlannerTerm> terms;
    terms.push_back({"smooth", hf::PluginPtr<hanav::Term>(new Smooth(hanav::TermBands::kRobot)), 1.0, false, false});
    terms.push_back({"human smooth", hf::PluginPtr<hanav::Term>(new Smooth(hanav::TermBands::kHuman)), 1.0, false, false});
    terms.push_back({"apart", hf::PluginPtr<hanav::Term>(new Apart()), 50.0, false, false});
    opt::BandPlannerSettings settings;
    settings.humans.max_bands = 2;
    settings.liveness.enabled = false;
    ASSERT_TRUE(planner_.configure(settings, limits_, std::move(terms), std::move(solver), "lm"));
    for (int i = 0; i <= 30; ++i) path_.push_back({0.1 * i, 0.0, 0.0});
  }
  opt::PlanResult plan(const hanav::WorldSnapshot& world, const std::vector<hanav::HumanPrediction>& predictions) {
    opt::PlanRequest request;
    request.robot = world.robot;
    request.goal = path_.back();
    request.global_path = &path_;
    request.world = &world;
    request.predictions = predictions;
    return planner_.plan(request);
  }
  void expect_safe(const opt::PlanResult& r, const char* what) {
    EXPECT_TRUE(std::isfinite(r.command.vx) && std::isfinite(r.command.omega)) << what;
    EXPECT_LE(r.command.vx, limits_.max_vel_x + 1e-12) << what;
    EXPECT_GE(r.command.vx, -limits_.max_vel_x_backwards - 1e-12) << what;
    EXPECT_LE(std::abs(r.command.omega), limits_.max_vel_theta + 1e-12) << what;
    if (!r.status) {
      EXPECT_EQ(r.command.vx, 0.0) << what;
      EXPECT_EQ(r.command.omega, 0.0) << what;
    }
  }
  hf::PluginRegistry registry_;
  hf::PluginHostImpl host_{"test", hanav::RobotLimits{}};
  hanav::RobotLimits limits_;
  opt::BandPlanner planner_;
  hanav::Path path_;
};

TEST_F(HumanBandPlannerTest, TheHumanBandIsOptimisedWithTheRobotsAndComesOut) {
  hanav::WorldSnapshot world;
  world.humans = {track(4, 2.0, 0.3, -0.8, 0.0)};  // walks at the robot, 0.3 m to its left
  const auto predictions = predict(world);
  const opt::PlanResult r = plan(world, predictions);
  ASSERT_TRUE(r.status) << r.status.message();
  ASSERT_EQ(r.human_trajectories.size(), 1u);
  const hanav::HumanPrediction& h = r.human_trajectories[0];
  EXPECT_EQ(h.human_id, 4);
  ASSERT_GE(h.path.size(), 3u);
  EXPECT_DOUBLE_EQ(h.path[0].pose.x, 2.0);  // the start stays at the track
  EXPECT_DOUBLE_EQ(h.path[0].pose.y, 0.3);
  // Robot and human bands moved apart where they met: at some pair the human's band left its
  // straight prediction (y = 0.3), away from the robot (to +y), and the robot's to -y.
  double human_bend = 0.0;
  for (const hanav::TimedPose& p : h.path) human_bend = std::max(human_bend, p.pose.y - 0.3);
  double robot_bend = 0.0;
  for (const Knot& k : r.band) robot_bend = std::min(robot_bend, k.y);
  EXPECT_GT(human_bend, 0.05);
  EXPECT_LT(robot_bend, -0.05);
}

TEST_F(HumanBandPlannerTest, BadHumanInputNeverStopsTheRobotPlanning) {
  struct Case {
    const char* what;
    std::vector<hanav::HumanTrack> humans;
    bool empty_predictions = false;
    bool short_predictions = false;
  };
  hanav::HumanTrack nan_track = track(1, 1.0, 0.5);
  nan_track.velocity.vx = std::numeric_limits<double>::quiet_NaN();
  hanav::HumanTrack inf_track = track(2, 1.0, 0.5);
  inf_track.pose.y = std::numeric_limits<double>::infinity();
  std::vector<hanav::HumanTrack> crowd;
  for (int id = 1; id <= 20; ++id) crowd.push_back(track(id, 1.0 + 0.1 * id, (id % 2 ? 1.0 : -1.0), -0.5, 0.0));
  const Case cases[] = {
      {"a NaN track", {nan_track, track(3, 2.0, 0.8)}},
      {"an infinite track", {inf_track}},
      {"repeated ids", {track(5, 1.5, 0.6), track(5, 2.5, -0.6), track(5, 1.5, 0.6)}},
      {"a human on the robot's start", {track(6, 0.01, 0.0)}},
      {"a human on the goal", {track(7, 3.0, 0.0)}},
      {"empty predictions", {track(8, 1.5, 0.4, -0.5, 0.0)}, true},
      {"predictions shorter than the band", {track(9, 1.5, 0.4, -0.5, 0.0)}, false, true},
      {"more humans than the band limit", crowd},
  };
  for (const Case& c : cases) {
    planner_.reset();
    hanav::WorldSnapshot world;
    world.humans = c.humans;
    auto predictions = predict(world, c.short_predictions ? 0.2 : 5.0);
    if (c.empty_predictions)
      for (auto& p : predictions) p.path.clear();
    for (int cycle = 0; cycle < 5; ++cycle) {
      world.time = 0.1 * cycle;
      const opt::PlanResult r = plan(world, predictions);
      EXPECT_TRUE(r.status) << c.what << ": " << r.status.message();
      expect_safe(r, c.what);
      EXPECT_LE(r.human_trajectories.size(), 2u) << c.what;
    }
  }
}

TEST_F(HumanBandPlannerTest, HumansThatVanishOrTeleportBetweenCycles) {
  hanav::WorldSnapshot world;
  world.humans = {track(1, 2.0, 0.5, -0.5, 0.0), track(2, 2.5, -0.5, -0.5, 0.0)};
  for (int cycle = 0; cycle < 12; ++cycle) {
    world.time = 0.1 * cycle;
    if (cycle == 4) world.humans.pop_back();                   // human 2 vanishes
    if (cycle == 7) world.humans[0].pose = {0.6, -0.4, 0.0};   // human 1 teleports next to the robot
    if (cycle == 9) world.humans.push_back(track(2, 1.0, 1.0)); // human 2 comes back elsewhere
    const opt::PlanResult r = plan(world, predict(world));
    ASSERT_TRUE(r.status) << "cycle " << cycle << ": " << r.status.message();
    expect_safe(r, "vanish / teleport");
    ASSERT_EQ(r.human_trajectories.size(), world.humans.size()) << "cycle " << cycle;
    for (std::size_t i = 0; i < r.human_trajectories.size(); ++i) {
      const hanav::HumanTrack& h = world.humans[i];
      EXPECT_EQ(r.human_trajectories[i].human_id, h.id);
      EXPECT_DOUBLE_EQ(r.human_trajectories[i].path[0].pose.x, h.pose.x) << "cycle " << cycle;
    }
  }
}

}  // namespace
