// Unit tests of `fixed_mode`: the mode of every cycle, the nearest candidates banded with the
// predictor, simple assessments, the refusal of Backoff, bad input and buffer reuse.
#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>

#include "fixed_mode_policy.hpp"
#include "mode_policies/common/test/allocation_counter.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

using hanav::HumanState;
using hanav::PlanningMode;
using hanav::plugins::FixedModePolicy;

struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {}) {
    status = policy.configure(hanav::testing::params_from_schema(FixedModePolicy::schema(), overrides), host);
    input.world = &world;
    input.costmap = &map;
  }
  void human(int id, double x, double y, double vx = 0.0) {
    hanav::HumanTrack& h = world.humans.emplace_back();
    h.id = id;
    h.pose = {x, y, 0.0};
    h.velocity = {vx, 0.0, 0.0};
  }
  hanav::Status assess() { return policy.assess(input, decision); }

  hanav::testing::FakeHost host;
  FixedModePolicy policy;
  hanav::Status status;
  hanav::Costmap map{hanav::GridGeometry{100, 100, 0.05, -2.5, -2.5}};
  hanav::WorldSnapshot world;
  hanav::ModeInput input;
  hanav::ModeDecision decision;
};

TEST(FixedMode, DualBandBandsTheTwoNearestHumansInFrontWithThePredictor) {
  Fixture f({{"mode", std::string("DualBand")}, {"predictor", std::string("behind")}});
  ASSERT_TRUE(f.status) << f.status.message();
  f.human(1, 4.0, 0.0);
  f.human(2, 1.0, 1.0, 0.5);
  f.human(3, 2.0, 0.0);
  f.human(4, -1.0, 0.0, 0.5);  // behind
  f.human(5, 12.0, 0.0);       // beyond 10 m
  ASSERT_TRUE(f.assess());
  EXPECT_EQ(f.decision.mode, PlanningMode::kDualBand);
  EXPECT_EQ(f.decision.banded_humans, (std::vector<int>{2, 3}));
  ASSERT_EQ(f.decision.predictors.size(), 2u);
  EXPECT_EQ(f.decision.predictors[0].human_id, 2);
  EXPECT_EQ(f.decision.predictors[1].predictor, "behind");
  EXPECT_EQ(f.decision.reason, "fixed DualBand");
  EXPECT_FALSE(f.decision.goal_override.has_value());
  EXPECT_TRUE(f.decision.goal_reached_reportable);
  ASSERT_EQ(f.decision.humans.size(), 5u);
  EXPECT_EQ(f.decision.humans[1].state, HumanState::kMoving);
  EXPECT_EQ(f.decision.humans[0].state, HumanState::kStatic);
  EXPECT_TRUE(f.decision.humans[0].candidate && f.decision.humans[0].visible);
  EXPECT_FALSE(f.decision.humans[3].candidate || f.decision.humans[3].visible);
}

TEST(FixedMode, SingleBandHasNoBandsAndVelObsUsesTheDefaultPredictor) {
  Fixture single({{"mode", std::string("SingleBand")}});
  single.human(1, 2.0, 0.0, 1.0);
  ASSERT_TRUE(single.assess());
  EXPECT_EQ(single.decision.mode, PlanningMode::kSingleBand);
  EXPECT_TRUE(single.decision.banded_humans.empty());
  EXPECT_EQ(single.decision.reason, "fixed SingleBand");
  Fixture velobs({{"mode", std::string("VelObs")}, {"max_bands", std::int64_t{1}}});
  velobs.human(1, 3.0, 0.0);
  velobs.human(2, 2.0, 0.0);
  ASSERT_TRUE(velobs.assess());
  EXPECT_EQ(velobs.decision.mode, PlanningMode::kVelObs);
  EXPECT_EQ(velobs.decision.banded_humans, (std::vector<int>{2}));
  EXPECT_EQ(velobs.decision.predictors[0].predictor, "velocity");
}

TEST(FixedMode, BackoffIsRefusedWithAClearMessage) {
  Fixture f({{"mode", std::string("Backoff")}});
  ASSERT_FALSE(f.status);
  EXPECT_NE(f.status.message().find("Backoff is not a fixed mode"), std::string::npos) << f.status.message();
  const hanav::ParamSchema schema = FixedModePolicy::schema();  // find() points into it: keep it alive
  const hanav::ParamSpec* mode = schema.find("mode");
  ASSERT_NE(mode, nullptr);
  EXPECT_EQ(mode->choices, (std::vector<std::string>{"SingleBand", "DualBand", "VelObs"}));
}

TEST(FixedMode, BadTracksAndABadRobotAreHandled) {
  Fixture f;
  f.human(1, std::numeric_limits<double>::quiet_NaN(), 0.0);
  f.human(2, 0.1, 0.0);  // inside the footprint
  f.human(3, 2.0, 0.0);
  ASSERT_TRUE(f.assess());
  EXPECT_EQ(f.decision.banded_humans, (std::vector<int>{3}));
  EXPECT_EQ(f.decision.humans[0].state, HumanState::kUnknown);
  EXPECT_FALSE(f.decision.humans[1].candidate);
  f.world.robot.pose.theta = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(f.assess());
  EXPECT_TRUE(f.decision.banded_humans.empty());
  EXPECT_EQ(f.decision.humans.size(), 3u);
  f.input.world = nullptr;
  EXPECT_FALSE(f.assess());
  EXPECT_TRUE(f.decision.humans.empty());
}

TEST(FixedMode, EveryFieldIsOverwrittenAndSteadyStateDoesNotAllocate) {
  Fixture f;
  f.human(1, 2.0, 0.0);
  f.decision.goal_override = hanav::Pose2D{1.0, 1.0, 0.0};
  f.decision.goal_reached_reportable = false;
  f.decision.mode = PlanningMode::kBackoff;
  ASSERT_TRUE(f.assess());
  EXPECT_FALSE(f.decision.goal_override.has_value());
  EXPECT_TRUE(f.decision.goal_reached_reportable);
  f.world.humans.reserve(4);
  const long before = hanav::mode_policies::testing::allocations();
  for (int k = 0; k < 20; ++k) {
    f.world.humans[0].pose.x = 2.0 + 0.1 * k;
    if (k == 10) f.human(2, 3.0, 1.0);
    ASSERT_TRUE(f.assess());
  }
  EXPECT_EQ(hanav::mode_policies::testing::allocations() - before, 0);
  EXPECT_EQ(f.decision.banded_humans.size(), 2u);
}

}  // namespace
