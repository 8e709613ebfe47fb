// Episode metrics (framework/eval/metrics.hpp) on small hand-made logs with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "framework/eval/metrics.hpp"

namespace ev = hanav::framework::eval;
namespace sim = hanav::framework::sim;
using hanav::PlanningMode;

namespace {

// Appends one step with its humans to `log`.
void add_step(sim::EpisodeLog& log, double t, hanav::Pose2D robot, hanav::Twist2D velocity = {},
              std::vector<sim::HumanSample> humans = {}, PlanningMode mode = PlanningMode::kSingleBand) {
  sim::StepSample s;
  s.t = t;
  s.robot = robot;
  s.robot_velocity = velocity;
  s.mode = mode;
  s.human_begin = static_cast<std::uint32_t>(log.humans.size());
  s.human_count = static_cast<std::uint32_t>(humans.size());
  log.humans.insert(log.humans.end(), humans.begin(), humans.end());
  log.steps.push_back(s);
}

sim::HumanSample human(int id, double x, double y, double vx = 0.0, double vy = 0.0, double radius = 0.3) {
  sim::HumanSample h;
  h.id = id;
  h.x = x;
  h.y = y;
  h.vx = vx;
  h.vy = vy;
  h.radius = radius;
  return h;
}

// A robot that drives to its goal at (4, 0) and ends there.
sim::EpisodeLog reaching_log() {
  sim::EpisodeLog log;
  log.sim_dt = 0.5;
  log.timeout = 60.0;
  log.goal = {4.0, 0.0, 0.0};
  for (int k = 0; k <= 8; ++k) add_step(log, 0.5 * k, {0.5 * k, 0.0, 0.0}, {1.0, 0.0, 0.0});
  log.end = sim::EpisodeEnd::kGoalReached;
  log.end_time = 4.0;
  return log;
}

}  // namespace

TEST(EvalMetrics, PathLengthEfficiencyAndHeadingChangesOfAKnownPolyline) {
  sim::EpisodeLog log;
  log.reference_length = 5.0;
  add_step(log, 0.0, {0.0, 0.0, 0.0});
  add_step(log, 1.0, {3.0, 0.0, 0.0});
  add_step(log, 2.0, {3.0, 4.0, std::numbers::pi / 2});
  add_step(log, 3.0, {3.0, 4.0, 3.1});
  add_step(log, 4.0, {3.0, 4.0, -3.1});  // crosses +-pi: a small turn, not 6.2 rad
  const ev::EpisodeMetrics m = ev::compute_metrics(log, nullptr);
  EXPECT_DOUBLE_EQ(m.path_length, 7.0);
  EXPECT_DOUBLE_EQ(m.path_efficiency, 5.0 / 7.0);
  EXPECT_NEAR(m.heading_changes, 3.1 + (2.0 * std::numbers::pi - 6.2), 1e-12);
}

TEST(EvalMetrics, MinimumDistancesAndProxemicShares) {
  sim::EpisodeLog log;
  log.robot_radius = 0.3;
  // Surface distance d = centre distance - 0.6: 0.1, 0.2 intimate; 0.5, 1.0, 1.1 personal; 2.0 social;
  // 4.0 none; 5.0 none (centre 5.6 m: not "near" for mean_clearance); two steps without humans.
  const double clearances[] = {0.1, 0.2, 0.5, 1.0, 1.1, 2.0, 4.0, 5.0};
  double t = 0.0;
  for (double d : clearances) add_step(log, t += 0.1, {0.0, 0.0, 0.0}, {}, {human(1, d + 0.6, 0.0)});
  add_step(log, t += 0.1, {0.0, 0.0, 0.0});
  add_step(log, t += 0.1, {0.0, 0.0, 0.0});
  const ev::EpisodeMetrics m = ev::compute_metrics(log, nullptr);
  EXPECT_NEAR(m.min_human_distance, 0.7, 1e-12);
  EXPECT_NEAR(m.min_clearance, 0.1, 1e-12);
  EXPECT_NEAR(m.mean_clearance, (0.1 + 0.2 + 0.5 + 1.0 + 1.1 + 2.0 + 4.0) / 7.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.intimate_pct, 20.0);
  EXPECT_DOUBLE_EQ(m.personal_pct, 30.0);
  EXPECT_DOUBLE_EQ(m.social_pct, 10.0);
}

TEST(EvalMetrics, TheNearestOfSeveralHumansCountsAndRadiiAreSubtracted) {
  sim::EpisodeLog log;
  log.robot_radius = 0.4;
  add_step(log, 0.0, {1.0, 1.0, 0.0}, {}, {human(1, 4.0, 1.0, 0.0, 0.0, 0.5), human(2, 1.0, 3.0, 0.0, 0.0, 0.2)});
  const ev::EpisodeMetrics m = ev::compute_metrics(log, nullptr);
  EXPECT_DOUBLE_EQ(m.min_human_distance, 2.0);           // human 2, centre to centre
  EXPECT_NEAR(m.min_clearance, 2.0 - 0.4 - 0.2, 1e-12);  // human 2 is also the nearest surface
}

TEST(EvalMetrics, NoHumanMeansInfiniteDistancesAndNoMeanClearance) {
  const ev::EpisodeMetrics m = ev::compute_metrics(reaching_log(), nullptr);
  EXPECT_TRUE(std::isinf(m.min_human_distance));
  EXPECT_TRUE(std::isinf(m.min_clearance));
  EXPECT_TRUE(std::isinf(m.min_ttc));
  EXPECT_TRUE(std::isnan(m.mean_clearance));
  EXPECT_DOUBLE_EQ(m.intimate_pct, 0.0);
  EXPECT_DOUBLE_EQ(m.ttc_below_5s_pct, 0.0);
}

TEST(EvalMetrics, HeadOnTimeToCollisionEqualsTheAnalyticValue) {
  // Robot at 0 going +x at 1 m/s, human at 10 going -x at 1 m/s, radii 0.3 + 0.3: the gap of
  // 10 - 0.6 m closes at 2 m/s, so TTC = 4.7 s.
  EXPECT_NEAR(ev::disc_time_to_collision(-10.0, 0.0, 2.0, 0.0, 0.6), 4.7, 1e-12);
  EXPECT_TRUE(std::isinf(ev::disc_time_to_collision(-10.0, 0.0, -2.0, 0.0, 0.6)));  // moving apart
  EXPECT_TRUE(std::isinf(ev::disc_time_to_collision(-10.0, 5.0, 2.0, 0.0, 0.6)));   // passing by
  EXPECT_TRUE(std::isinf(ev::disc_time_to_collision(-10.0, 0.0, 0.0, 0.0, 0.6)));   // no relative motion

  // In a log, with the robot facing -x and driving backwards: its map-frame velocity is +x.
  sim::EpisodeLog log;
  log.robot_radius = 0.3;
  add_step(log, 0.0, {0.0, 0.0, std::numbers::pi}, {-1.0, 0.0, 0.0}, {human(1, 10.0, 0.0, -1.0, 0.0)});
  add_step(log, 0.1, {0.0, 0.0, std::numbers::pi}, {-1.0, 0.0, 0.0}, {human(1, 20.0, 0.0, -1.0, 0.0)});
  const ev::EpisodeMetrics m = ev::compute_metrics(log, nullptr);
  EXPECT_NEAR(m.min_ttc, 4.7, 1e-9);
  EXPECT_DOUBLE_EQ(m.ttc_below_5s_pct, 50.0);  // the second step's TTC is 9.7 s
}

TEST(EvalMetrics, SidewaysBodyVelocityIsRotatedToo) {
  // A holonomic robot facing +y moving to its right (vy = -1 body) goes +x in the map.
  sim::EpisodeLog log;
  log.robot_radius = 0.3;
  add_step(log, 0.0, {0.0, 0.0, std::numbers::pi / 2}, {0.0, -1.0, 0.0}, {human(1, 5.0, 0.0)});
  EXPECT_NEAR(ev::compute_metrics(log, nullptr).min_ttc, 4.4, 1e-9);
}

TEST(EvalMetrics, ContactsAreCollisionsAndSpoilSuccess) {
  sim::EpisodeLog log = reaching_log();
  EXPECT_TRUE(ev::compute_metrics(log, nullptr).success);
  log.contacts = {{1.0, 1}, {2.0, 0}, {3.0, 1}};
  const ev::EpisodeMetrics m = ev::compute_metrics(log, nullptr);
  EXPECT_EQ(m.collisions, 3);
  EXPECT_FALSE(m.success);
  EXPECT_TRUE(std::isnan(m.time_to_goal));
}

TEST(EvalMetrics, SuccessNeedsTheGoalReachedWithinToleranceBeforeTheTimeout) {
  const ev::EpisodeMetrics ok = ev::compute_metrics(reaching_log(), nullptr);
  EXPECT_TRUE(ok.success);
  EXPECT_DOUBLE_EQ(ok.time_to_goal, 4.0);

  sim::EpisodeLog timeout = reaching_log();
  timeout.end = sim::EpisodeEnd::kTimeout;
  EXPECT_FALSE(ev::compute_metrics(timeout, nullptr).success);

  sim::EpisodeLog far = reaching_log();
  far.goal.x = 4.3;  // 0.3 m away with a 0.2 m tolerance
  EXPECT_FALSE(ev::compute_metrics(far, nullptr).success);

  sim::EpisodeLog turned = reaching_log();
  turned.goal.theta = 0.2;  // yaw tolerance 0.1 rad
  EXPECT_FALSE(ev::compute_metrics(turned, nullptr).success);

  sim::EpisodeLog late = reaching_log();
  late.timeout = 3.0;
  EXPECT_FALSE(ev::compute_metrics(late, nullptr).success);
}

TEST(EvalMetrics, TimeNotMovingCountsStillSteps) {
  sim::EpisodeLog log;
  log.sim_dt = 0.1;
  add_step(log, 0.0, {}, {0.0, 0.0, 0.0});
  add_step(log, 0.1, {}, {0.005, 0.005, 0.01});  // still: |v| 0.007, |omega| 0.01
  add_step(log, 0.2, {}, {0.0, 0.0, 0.03});      // turning on the spot
  add_step(log, 0.3, {}, {0.02, 0.0, 0.0});      // creeping
  add_step(log, 0.4, {}, {0.0, 0.0, -0.01});     // still
  EXPECT_NEAR(ev::compute_metrics(log, nullptr).time_not_moving, 0.3, 1e-12);
}

TEST(EvalMetrics, JerkOfACubicMotionIsItsThirdDerivative) {
  sim::EpisodeLog log;
  log.sim_dt = 0.1;
  for (int k = 0; k < 20; ++k) {
    const double t = 0.1 * k;
    add_step(log, t, {t * t * t, 0.0, 0.0});  // x = t^3: d3x/dt3 = 6
  }
  EXPECT_NEAR(ev::compute_metrics(log, nullptr).mean_jerk, 6.0, 1e-6);
  EXPECT_NEAR(ev::compute_metrics(reaching_log(), nullptr).mean_jerk, 0.0, 1e-9);  // constant speed
}

TEST(EvalMetrics, ModeSegmentsInOrderWithTheirDurations) {
  sim::EpisodeLog log;
  log.sim_dt = 0.1;
  const PlanningMode S = PlanningMode::kSingleBand, D = PlanningMode::kDualBand, V = PlanningMode::kVelObs;
  const PlanningMode modes[] = {S, S, D, D, D, V, V, S, S, S};
  for (int k = 0; k < 10; ++k) add_step(log, 0.1 * k, {}, {}, {}, modes[k]);
  const ev::EpisodeMetrics m = ev::compute_metrics(log, nullptr);
  ASSERT_EQ(m.modes.size(), 4U);
  const PlanningMode expected_mode[] = {S, D, V, S};
  const double expected_start[] = {0.0, 0.2, 0.5, 0.7};
  const double expected_duration[] = {0.2, 0.3, 0.2, 0.3};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(m.modes[i].mode, expected_mode[i]) << i;
    EXPECT_NEAR(m.modes[i].start, expected_start[i], 1e-12) << i;
    EXPECT_NEAR(m.modes[i].duration, expected_duration[i], 1e-12) << i;
  }
}

TEST(EvalMetrics, HumanDelayComparesTheRunWithoutTheRobot) {
  sim::EpisodeLog with = reaching_log();
  with.human_outcomes = {
      {1, true, 0.0, 12.0}, {2, true, 1.0, 9.0}, {3, true, 0.0, ev::kNaN}, {4, false, 0.0, ev::kNaN}};
  sim::EpisodeLog without;
  without.robot_present = false;
  without.human_outcomes = {{1, true, 0.0, 10.0}, {2, true, 1.0, 9.0}, {3, true, 0.0, 5.0}};

  const ev::EpisodeMetrics m = ev::compute_metrics(with, &without);
  ASSERT_EQ(m.human_delays.size(), 2U);  // human 3 never arrived with the robot, 4 has no goal
  EXPECT_EQ(m.human_delays[0].id, 1);
  EXPECT_DOUBLE_EQ(m.human_delays[0].delay, 2.0);
  EXPECT_DOUBLE_EQ(m.human_delays[0].with_robot, 12.0);
  EXPECT_DOUBLE_EQ(m.human_delays[0].without_robot, 10.0);
  EXPECT_EQ(m.human_delays[1].id, 2);
  EXPECT_DOUBLE_EQ(m.human_delays[1].delay, 0.0);
  EXPECT_DOUBLE_EQ(m.human_delay, 1.0);

  const ev::EpisodeMetrics alone = ev::compute_metrics(with, nullptr);
  EXPECT_TRUE(std::isnan(alone.human_delay));
  EXPECT_TRUE(alone.human_delays.empty());
}

TEST(EvalMetrics, CycleTimeQuantilesAndIterations) {
  sim::EpisodeLog log = reaching_log();
  for (int i = 100; i >= 1; --i)
    log.cycles.push_back({0.1 * i, static_cast<double>(i), i % 10, hanav::StatusCode::kOk});
  const ev::EpisodeMetrics m = ev::compute_metrics(log, nullptr);
  EXPECT_DOUBLE_EQ(m.cycle_ms.median, 50.5);
  EXPECT_NEAR(m.cycle_ms.p95, 95.05, 1e-9);
  EXPECT_NEAR(m.cycle_ms.p99, 99.01, 1e-9);
  EXPECT_DOUBLE_EQ(m.cycle_ms.max, 100.0);
  EXPECT_DOUBLE_EQ(m.solver_iterations.median, 4.5);
  EXPECT_DOUBLE_EQ(m.solver_iterations.max, 9.0);
  EXPECT_TRUE(std::isnan(ev::compute_metrics(reaching_log(), nullptr).cycle_ms.median));  // no cycles
}

TEST(EvalMetrics, NumericMetricsHaveAFixedOrderAndTheSpecNames) {
  ev::EpisodeMetrics m;
  m.path_length = 7.0;
  m.cycle_ms.p99 = 3.0;
  const auto numbers = ev::numeric_metrics(m);
  ASSERT_EQ(numbers.size(), ev::numeric_metric_names().size());
  EXPECT_EQ(numbers.front().first, "time_to_goal");
  EXPECT_EQ(numbers[1].first, "path_length");
  EXPECT_DOUBLE_EQ(numbers[1].second, 7.0);
  EXPECT_EQ(numbers[17].first, "cycle_ms_p99");
  EXPECT_DOUBLE_EQ(numbers[17].second, 3.0);
  EXPECT_EQ(numbers.back().first, "solver_iterations_max");
  for (std::size_t i = 0; i < numbers.size(); ++i) EXPECT_EQ(numbers[i].first, ev::numeric_metric_names()[i]);
}

TEST(EvalMetrics, BrokenLogsAreReportedWithEveryProblem) {
  EXPECT_TRUE(ev::check_episode_log(reaching_log()).is_ok());
  sim::EpisodeLog log = reaching_log();
  log.sim_dt = 0.0;
  log.steps[3].t = -1.0;
  log.steps[5].human_count = 2;  // there are no human samples at all
  const hanav::Status s = ev::check_episode_log(log);
  ASSERT_FALSE(s.is_ok());
  EXPECT_EQ(s.code(), hanav::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("sim_dt must be a positive number"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("step 3: time -1 is before the previous step's 1"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("step 5 (t = 2.5): humans [0, 2) outside the 0 human samples"), std::string::npos)
      << s.message();
  // compute_metrics still works on it, skipping the unreadable human slice.
  EXPECT_TRUE(std::isinf(ev::compute_metrics(log, nullptr).min_human_distance));
}
