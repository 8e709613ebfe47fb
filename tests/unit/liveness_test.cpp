// The band planner's liveness guard on its own (framework/optim/liveness.hpp): stall after the
// timeout unless there is progress or a reason to wait; oscillation of alternating commands that
// get nowhere; a new goal starts over.
#include <gtest/gtest.h>

#include "framework/optim/liveness.hpp"

namespace opt = hanav::framework::optim;
using hanav::StatusCode;
using hanav::Twist2D;

namespace {

hanav::RobotLimits limits() {
  hanav::RobotLimits r;
  r.max_vel_x = 1.0;
  r.max_vel_x_backwards = 0.5;
  r.max_vel_theta = 1.0;
  return r;
}

opt::LivenessMonitor monitor(opt::LivenessSettings s = {}) {
  opt::LivenessMonitor m;
  m.configure(s, limits());
  return m;
}

const hanav::Pose2D kGoal{5.0, 0.0, 0.0};

}  // namespace

TEST(Liveness, StallsAfterTheTimeoutWithoutProgress) {
  opt::LivenessMonitor m = monitor();
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(m.observe(0.1 * k, kGoal, 4.0, {0.3, 0.0, 0.0}, false)) << k;
  const hanav::Status s = m.observe(10.0, kGoal, 4.0, {0.3, 0.0, 0.0}, false);
  EXPECT_EQ(s.code(), StatusCode::kStalled);
  // It starts over: the next 10 s are quiet again.
  EXPECT_TRUE(m.observe(10.1, kGoal, 4.0, {0.3, 0.0, 0.0}, false));
}

TEST(Liveness, ProgressAlongThePathKeepsItQuiet) {
  opt::LivenessMonitor m = monitor();
  for (int k = 0; k < 600; ++k) ASSERT_TRUE(m.observe(0.1 * k, kGoal, 60.0 - 0.05 * k, {0.5, 0.0, 0.0}, false)) << k;
}

TEST(Liveness, SlowProgressBelowTheDistanceIsAStall) {
  opt::LivenessMonitor m = monitor();
  hanav::Status s;
  int k = 0;
  for (; k < 300 && s; ++k) s = m.observe(0.1 * k, kGoal, 4.0 - 0.0001 * k, {0.3, 0.0, 0.0}, false);
  EXPECT_EQ(s.code(), StatusCode::kStalled);
  EXPECT_EQ(k, 101);
}

TEST(Liveness, AReasonToWaitRestartsTheTimer) {
  opt::LivenessMonitor m = monitor();
  for (int k = 0; k < 600; ++k) ASSERT_TRUE(m.observe(0.1 * k, kGoal, 4.0, {0.0, 0.0, 0.0}, true)) << k;
  // The human leaves: 10 s later it is a stall.
  hanav::Status s;
  int k = 600;
  for (; k < 800 && s; ++k) s = m.observe(0.1 * k, kGoal, 4.0, {0.0, 0.0, 0.0}, false);
  EXPECT_EQ(s.code(), StatusCode::kStalled);
  EXPECT_EQ(k, 700);  // 10 s after the last cycle with a reason (t = 59.9 s)
}

TEST(Liveness, ANewGoalStartsOver) {
  opt::LivenessMonitor m = monitor();
  for (int k = 0; k < 99; ++k) ASSERT_TRUE(m.observe(0.1 * k, kGoal, 4.0, {}, false));
  for (int k = 99; k < 198; ++k) ASSERT_TRUE(m.observe(0.1 * k, {1.0, 1.0, 0.0}, 4.0, {}, false)) << k;
}

TEST(Liveness, AlternatingCommandsThatGetNowhereOscillate) {
  opt::LivenessSettings settings;
  settings.stall_timeout_s = 1e3;  // only the oscillation check
  opt::LivenessMonitor m = monitor(settings);
  hanav::Status s;
  int k = 0;
  for (; k < 200 && s; ++k) s = m.observe(0.1 * k, kGoal, 4.0, {k % 2 == 0 ? 0.002 : -0.002, 0.0, 0.0}, false);
  EXPECT_EQ(s.code(), StatusCode::kOscillating);
  EXPECT_EQ(k, 51);  // once half of the 10 s window is observed
}

TEST(Liveness, SteadyOrFastCommandsDoNotOscillate) {
  opt::LivenessSettings settings;
  settings.stall_timeout_s = 1e3;
  opt::LivenessMonitor steady = monitor(settings);
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(steady.observe(0.1 * k, kGoal, 4.0, {0.02, 0.01, 0.0}, false));
  // Alternating, but with a clear mean forward speed (a robot correcting its heading).
  opt::LivenessMonitor weaving = monitor(settings);
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(weaving.observe(0.1 * k, kGoal, 4.0, {0.5, k % 2 == 0 ? 0.3 : -0.3, 0.0}, false));
  // Alternating near a human: waiting, not oscillating.
  opt::LivenessMonitor waiting = monitor(settings);
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(waiting.observe(0.1 * k, kGoal, 4.0, {k % 2 == 0 ? 0.01 : -0.01, 0.0, 0.0}, true));
}

TEST(Liveness, DisabledSaysNothing) {
  opt::LivenessSettings settings;
  settings.enabled = false;
  opt::LivenessMonitor m = monitor(settings);
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(m.observe(0.1 * k, kGoal, 4.0, {k % 2 == 0 ? 0.002 : -0.002, 0.0, 0.0}, false));
}
