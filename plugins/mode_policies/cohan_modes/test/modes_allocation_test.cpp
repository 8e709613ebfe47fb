// `cohan_modes`: after its first cycle `assess` does not allocate (mode_policy.hpp), through every
// mode, the backoff and its exit; predictor ids past the small-string buffer keep their storage
// while the number of bands holds. Allocations are counted (common/test/allocation_counter.hpp).
#include <gtest/gtest.h>

#include <string>

#include "mode_policies/common/test/allocation_counter.hpp"
#include "modes_fixture.hpp"

namespace {

using namespace cohan_modes_test;
using hanav::mode_policies::testing::allocations;

TEST(CohanModesAllocation, NoneAfterTheFirstCycleThroughStuckBackoffAndExit) {
  Scene s;
  s.world.humans.reserve(8);
  s.human(2, 6.0, 3.0, -0.4, 0.0);
  s.human(3, -2.0, 0.0);
  s.human(1, 1.0, 0.5, 0.0, -0.5);
  s.step();  // the first cycle sizes the decision's buffers
  const long before = allocations();
  s.steps(9);
  s.walk(1, 0.0, 0.0);
  const int to_backoff = s.run_until(PlanningMode::kBackoff, 60);
  s.steps(5);
  s.human(1, -1.5, 0.5, -1.0, 0.0);  // walks past: the backoff ends
  s.steps(5);
  const long during = allocations() - before;
  EXPECT_GT(to_backoff, 0);
  EXPECT_NE(s.decision.mode, PlanningMode::kBackoff);
  EXPECT_EQ(during, 0);
}

TEST(CohanModesAllocation, LongPredictorIdsKeepTheirStorageWhileTheBandCountHolds) {
  Scene s({{"dual_band_predictor", std::string("a_predictor_id_past_the_small_string_buffer")}});
  s.human(1, 2.0, 1.0, -0.3, 0.0);
  s.human(2, 3.0, -1.0, -0.3, 0.0);
  s.human(3, 5.0, 0.0);
  s.step();
  ASSERT_EQ(s.decision.predictors.size(), 2u);
  const long before = allocations();
  s.steps(50);
  const long during = allocations() - before;
  EXPECT_EQ(s.decision.predictors.size(), 2u);
  EXPECT_EQ(during, 0);
}

}  // namespace
