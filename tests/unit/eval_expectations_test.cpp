// Scenario expectations against a run (framework/eval/expectations.hpp).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "framework/eval/expectations.hpp"

namespace ev = hanav::framework::eval;
namespace sim = hanav::framework::sim;
using hanav::PlanningMode;

namespace {

ev::EpisodeMetrics metrics_with_modes(std::vector<PlanningMode> modes) {
  ev::EpisodeMetrics m;
  double t = 0.0;
  for (PlanningMode mode : modes) {
    m.modes.push_back({mode, t, 1.0});
    t += 1.0;
  }
  return m;
}

ev::ExpectationResult only(const std::vector<ev::ExpectationResult>& results) {
  EXPECT_EQ(results.size(), 1U);
  return results.empty() ? ev::ExpectationResult{"(none)", false, ""} : results.front();
}

}  // namespace

TEST(EvalExpectations, NothingExpectedNothingChecked) {
  const auto results = ev::check_expectations({}, ev::EpisodeMetrics{}, sim::EpisodeLog{});
  EXPECT_TRUE(results.empty());
  EXPECT_TRUE(ev::all_held(results));
}

TEST(EvalExpectations, NumbersHeldAndViolatedWithDetails) {
  ev::EpisodeMetrics m;
  m.success = true;
  m.collisions = 0;
  m.min_human_distance = 0.52;
  m.time_to_goal = 48.4;
  hanav::framework::scenario::Expectations expect;
  expect.success = true;
  expect.collisions = 0;
  expect.min_human_distance = 0.4;
  expect.max_time = 60.0;
  sim::EpisodeLog log;
  auto results = ev::check_expectations(expect, m, log);
  ASSERT_EQ(results.size(), 4U);
  EXPECT_TRUE(ev::all_held(results));
  EXPECT_EQ(results[0].name, "success");
  EXPECT_EQ(results[2].name, "min_human_distance");
  EXPECT_EQ(results[2].detail, "min_human_distance 0.52 >= 0.4");
  EXPECT_EQ(results[3].detail, "time_to_goal 48.40 <= 60");

  m.collisions = 2;
  m.min_human_distance = 0.31;
  m.success = false;
  m.time_to_goal = ev::kNaN;
  log.end_time = 120.0;
  results = ev::check_expectations(expect, m, log);
  ASSERT_EQ(results.size(), 4U);
  for (const auto& r : results) EXPECT_FALSE(r.held) << r.name;
  EXPECT_FALSE(ev::all_held(results));
  EXPECT_EQ(results[1].detail, "collisions 2 > 0");
  EXPECT_EQ(results[2].detail, "min_human_distance 0.31 < 0.4");
  EXPECT_NE(results[3].detail.find("goal not reached"), std::string::npos) << results[3].detail;
}

TEST(EvalExpectations, NoHumanSatisfiesTheDistanceBound) {
  hanav::framework::scenario::Expectations expect;
  expect.min_human_distance = 0.4;
  EXPECT_TRUE(only(ev::check_expectations(expect, ev::EpisodeMetrics{}, sim::EpisodeLog{})).held);
}

TEST(EvalExpectations, ModesVisitedIsAnOrderedSubsequence) {
  const PlanningMode S = PlanningMode::kSingleBand, D = PlanningMode::kDualBand, V = PlanningMode::kVelObs,
                     B = PlanningMode::kBackoff;
  const ev::EpisodeMetrics m = metrics_with_modes({S, D, S, V});
  hanav::framework::scenario::Expectations expect;

  expect.modes_visited = {"DualBand", "VelObs"};
  EXPECT_TRUE(only(ev::check_expectations(expect, m, {})).held);
  expect.modes_visited = {"SingleBand", "SingleBand", "VelObs"};  // S ... S ... V
  EXPECT_TRUE(only(ev::check_expectations(expect, m, {})).held);
  expect.modes_visited = {"VelObs", "DualBand"};  // both visited, wrong order
  const ev::ExpectationResult wrong_order = only(ev::check_expectations(expect, m, {}));
  EXPECT_FALSE(wrong_order.held);
  EXPECT_NE(wrong_order.detail.find("SingleBand > DualBand > SingleBand > VelObs"), std::string::npos)
      << wrong_order.detail;
  expect.modes_visited = {"Backoff"};
  EXPECT_FALSE(only(ev::check_expectations(expect, m, {})).held);

  // Consecutive repeats collapse: S, S is one visit, so [S, S] is not a subsequence.
  expect.modes_visited = {"SingleBand", "SingleBand"};
  EXPECT_FALSE(only(ev::check_expectations(expect, metrics_with_modes({S, S, B}), {})).held);
  EXPECT_EQ(ev::visited_modes(metrics_with_modes({S, S, B, B, S})),
            (std::vector<std::string>{"SingleBand", "Backoff", "SingleBand"}));
}

TEST(EvalExpectations, ModesNotVisited) {
  const ev::EpisodeMetrics m = metrics_with_modes({PlanningMode::kSingleBand, PlanningMode::kBackoff});
  hanav::framework::scenario::Expectations expect;
  expect.modes_not_visited = {"VelObs"};
  EXPECT_TRUE(only(ev::check_expectations(expect, m, {})).held);
  expect.modes_not_visited = {"VelObs", "Backoff"};
  const ev::ExpectationResult r = only(ev::check_expectations(expect, m, {}));
  EXPECT_FALSE(r.held);
  EXPECT_EQ(r.detail, "visited Backoff");
}

TEST(EvalExpectations, UnknownModeNamesAreAClearViolation) {
  hanav::framework::scenario::Expectations expect;
  expect.modes_visited = {"DualBand", "Dualband"};
  const ev::ExpectationResult r =
      only(ev::check_expectations(expect, metrics_with_modes({PlanningMode::kDualBand}), {}));
  EXPECT_FALSE(r.held);
  EXPECT_NE(r.detail.find("unknown mode 'Dualband'"), std::string::npos) << r.detail;
}

TEST(EvalExpectations, HumanReachedGoalUsesTheOutcomes) {
  sim::EpisodeLog log;
  log.human_outcomes = {{1, true, 0.0, 12.5}, {2, true, 0.0, ev::kNaN}, {3, false, 0.0, ev::kNaN}};
  hanav::framework::scenario::Expectations expect;
  expect.human_reached_goal = {1};
  const ev::ExpectationResult ok = only(ev::check_expectations(expect, {}, log));
  EXPECT_TRUE(ok.held);
  EXPECT_EQ(ok.detail, "human 1: reached at 12.50 s");

  expect.human_reached_goal = {1, 2, 3, 9};
  const ev::ExpectationResult r = only(ev::check_expectations(expect, {}, log));
  EXPECT_FALSE(r.held);
  EXPECT_NE(r.detail.find("human 2: did not reach its goal"), std::string::npos) << r.detail;
  EXPECT_NE(r.detail.find("human 3: has no goal"), std::string::npos) << r.detail;
  EXPECT_NE(r.detail.find("human 9: not in the run"), std::string::npos) << r.detail;
}
