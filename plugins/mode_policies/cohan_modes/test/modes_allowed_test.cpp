// `cohan_modes`: allowed_modes (the fallback rule of the README) and configure's refusals.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "modes_fixture.hpp"

namespace {

using namespace cohan_modes_test;
using Names = std::vector<std::string>;

// Human 1 stops 1 m ahead of the still robot; `cycles` more cycles run after that.
void stuck_for(Scene& s, int cycles) {
  s.human_stops_in_front();
  s.steps(cycles);
}

TEST(CohanModesAllowed, VelObsOnlyBandsEveryHumanWithTheVelObsPredictorAndNeverBacksOff) {
  Scene s({{"allowed_modes", Names{"VelObs"}}});
  s.step();
  EXPECT_EQ(s.decision.mode, PlanningMode::kSingleBand);  // no human: no band
  s.human(2, 3.0, 1.0, -0.5, 0.0);
  s.step();
  EXPECT_EQ(s.decision.mode, PlanningMode::kVelObs);
  EXPECT_EQ(s.predictor(2), "velocity");
  s.remove(2);
  stuck_for(s, 60);  // well past the 20 VelObs cycles
  EXPECT_EQ(s.decision.mode, PlanningMode::kVelObs);
  EXPECT_FALSE(s.decision.goal_override.has_value());
  EXPECT_EQ(s.state(1), HumanState::kStopped);  // never BLOCKED
  EXPECT_TRUE(s.decision.goal_reached_reportable);
}

TEST(CohanModesAllowed, WithoutBackoffTheRobotStaysInVelObs) {
  Scene s({{"allowed_modes", Names{"SingleBand", "DualBand", "VelObs"}}});
  stuck_for(s, 60);
  EXPECT_EQ(s.decision.mode, PlanningMode::kVelObs);
  EXPECT_EQ(s.predictor(1), "velocity");
  EXPECT_TRUE(s.reason_has("VelObs: stuck")) << s.decision.reason;
}

TEST(CohanModesAllowed, WithoutVelObsTheStuckStageKeepsDualBandAndBacksOff) {
  Scene s({{"allowed_modes", Names{"SingleBand", "DualBand", "Backoff"}}});
  s.human_stops_in_front();
  const int to_stuck = s.run_until(PlanningMode::kBackoff, 60);
  EXPECT_EQ(to_stuck, 31);  // cycle 40: stalled at cycle 20, then 20 more
  Scene t({{"allowed_modes", Names{"SingleBand", "DualBand"}}});
  stuck_for(t, 40);
  EXPECT_EQ(t.decision.mode, PlanningMode::kDualBand);
  EXPECT_EQ(t.predictor(1), "behind");
  EXPECT_TRUE(t.reason_has("DualBand: stuck")) << t.decision.reason;
}

TEST(CohanModesAllowed, SingleBandOnlyDisregardsHumans) {
  Scene s({{"allowed_modes", Names{"SingleBand"}}});
  s.human(1, 2.0, 1.0, -0.5, 0.0);
  s.step();
  EXPECT_EQ(s.decision.mode, PlanningMode::kSingleBand);
  EXPECT_TRUE(s.decision.banded_humans.empty());
  EXPECT_TRUE(s.reason_has("bands not allowed")) << s.decision.reason;
  EXPECT_EQ(s.state(1), HumanState::kMoving);  // still assessed
}

TEST(CohanModesConfigure, RefusesUnknownModesAndAnEmptyListNamingEachProblem) {
  hanav::testing::FakeHost host;
  CohanModesPolicy policy;
  const hanav::Status bad =
      policy.configure(hanav::testing::params_from_schema(CohanModesPolicy::schema(),
                                                          {{"allowed_modes", Names{"DualBand", "Approach", "Velobs"}}}),
                       host);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("'Approach'"), std::string::npos) << bad.message();
  EXPECT_NE(bad.message().find("'Velobs'"), std::string::npos) << bad.message();
  const hanav::Status empty = policy.configure(
      hanav::testing::params_from_schema(CohanModesPolicy::schema(), {{"allowed_modes", Names{}}}), host);
  EXPECT_FALSE(empty);
  EXPECT_NE(empty.message().find("empty"), std::string::npos);
  const hanav::Status no_predictor = policy.configure(
      hanav::testing::params_from_schema(CohanModesPolicy::schema(), {{"velobs_predictor", std::string()}}), host);
  EXPECT_FALSE(no_predictor);
}

TEST(CohanModesConfigure, EveryDefaultIsTheReferenceValue) {
  const hanav::ParamSchema schema = CohanModesPolicy::schema();
  const auto real = [&](const char* name) { return std::get<double>(*schema.find(name)->default_value); };
  const auto integer = [&](const char* name) { return std::get<std::int64_t>(*schema.find(name)->default_value); };
  EXPECT_EQ(real("planning_radius"), 10.0);
  EXPECT_EQ(real("progress_distance"), 0.06);
  EXPECT_EQ(real("stuck_time"), 2.0);
  EXPECT_EQ(real("vicinity_distance"), 2.5);
  EXPECT_EQ(real("backoff_lateral"), 1.0);
  EXPECT_EQ(real("backoff_back"), 0.2);
  EXPECT_EQ(real("backoff_behind"), 0.5);
  EXPECT_EQ(real("backoff_timeout"), 30.0);
  EXPECT_EQ(integer("velobs_cycles"), 20);
  EXPECT_EQ(integer("max_bands"), 2);
  EXPECT_EQ(integer("speed_samples"), 5);
  EXPECT_EQ(integer("ray_steps"), 500);
  EXPECT_EQ(integer("ray_steps_crowded"), 100);
}

}  // namespace
