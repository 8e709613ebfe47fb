// The band planner's liveness guard (issue #15), solver-independent, after TEB's failure detector
// (teb_local_planner src/recovery_behaviors.cpp; mission_spec.md §1.6, oscillation recovery):
//
// - stalled: the remaining length of the global path has not shrunk by `progress_distance` for
//   `stall_timeout_s` although nothing is a reason to wait (no human within `wait_distance` of the
//   robot or of its planned band);
// - oscillating: over the last `oscillation_window_s` (once half of it is observed) the commands,
//   normalised by the robot's limits, average below `oscillation_v_eps` and `oscillation_omega_eps`
//   while the forward or the angular command changed sign at least `oscillation_sign_changes`
//   times (TEB: |mean v| < 0.1, |mean omega| < 0.1, more than one sign change of omega; here a
//   speed that alternates counts too, the failure seen with ceres in issue #15).
//
// Time is the world's (simulated or wall clock), so a run is deterministic. `observe` is called
// once per successful cycle; after a detection the monitor starts over.
#pragma once

#include <deque>

#include "hanav/status.hpp"
#include "hanav/types.hpp"

namespace hanav::framework::optim {

struct LivenessSettings {
  bool enabled = true;
  double stall_timeout_s = 10.0;
  double progress_distance = 0.2;
  double wait_distance = 2.5;  // CoHAN's stuck radius (mission_spec.md §3)
  double oscillation_window_s = 10.0;
  double oscillation_v_eps = 0.1;
  double oscillation_omega_eps = 0.1;
  int oscillation_sign_changes = 2;
};

class LivenessMonitor {
 public:
  void configure(const LivenessSettings& settings, const RobotLimits& robot);
  void reset();
  // `remaining_m`: length of the global path from the robot's nearest point to its end.
  // Returns ok, or kStalled / kOscillating with a one-line reason (and starts over).
  Status observe(double time, const Pose2D& goal, double remaining_m, const Twist2D& command, bool reason_to_wait);

 private:
  struct Sample {
    double t = 0.0;
    double v = 0.0;      // normalised forward command
    double omega = 0.0;  // normalised angular command
  };
  Status oscillation(double time) const;

  LivenessSettings settings_;
  RobotLimits robot_;
  bool started_ = false;
  Pose2D goal_;
  double best_remaining_ = 0.0;
  double last_progress_time_ = 0.0;
  std::deque<Sample> commands_;
};

}  // namespace hanav::framework::optim
