// CoHAN's human states (mission_spec.md §3.1, §3.2 steps 1–2; [CP] ros.cpp::humansCB), kept per
// human id across cycles.
//
// On each new observation of a human (its stamp later than the last one seen; a repeated
// observation changes nothing, as CoHAN assesses once per /tracked_humans message):
//   speed  = mean of the last `speed_samples` values of ‖(vx, vy)‖ (or, with `cohan_speed_sum`,
//            |vx| + |vy| + |ω|, CoHAN's MOVING test), CoHAN's num_moving_avg window;
//   moved  = distance from the previous observation;
//   first sight:                speed > moving_speed ? MOVING : STATIC   (NO_STATE → STATIC)
//   speed > moving_speed:       MOVING
//   MOVING, moved < still_distance (and speed ≤ moving_speed): STOPPED
//   otherwise the state is kept (a STOPPED human stays STOPPED, a STATIC one STATIC).
// BLOCKED is not stored here: the stuck logic reports its human BLOCKED while it backs off, and
// `release` ends the block (BLOCKED → STATIC unless moving, §3.3 B3).
//
// A human absent from the world for more than `forget_after_s`, and every human when the world
// clock goes back, is forgotten (predictors/common/human_cache.hpp); seen again, it starts afresh.
// A track with a non-finite pose or velocity is not observed (its state is kUnknown this cycle).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "hanav/world.hpp"
#include "predictors/common/human_cache.hpp"

namespace hanav::plugins::cohan_modes {

inline constexpr int kMaxSpeedSamples = 50;

struct StateOptions {
  double moving_speed = 0.1;     // m/s; CoHAN 1e-4 on a noise-free tracker
  int speed_samples = 5;         // CoHAN num_moving_avg
  bool cohan_speed_sum = false;  // |vx| + |vy| + |ω| instead of ‖(vx, vy)‖
  double still_distance = 0.1;   // m per observation; CoHAN 1e-4
  double forget_after_s = 5.0;   // s
};

// What is remembered of one human (a HumanCache entry).
struct HumanMemory {
  bool observed = false;
  double stamp = 0.0;
  Pose2D pose;
  std::array<double, kMaxSpeedSamples> samples{};
  int count = 0;  // valid samples, ≤ speed_samples
  int next = 0;   // ring position
  double speed = 0.0;
  HumanState state = HumanState::kUnknown;
  void reset() { *this = HumanMemory{}; }
};

class HumanStates {
 public:
  void configure(const StateOptions& options, std::size_t reserve);
  // Forgets every human (a new episode).
  void clear();
  // Observes every usable human of `world`; the results below are indexed like world.humans.
  void update(const WorldSnapshot& world);

  [[nodiscard]] HumanState state(std::size_t i) const { return results_[i].state; }
  // Mean speed over the window (m/s, or CoHAN's sum), 0 for an unusable track.
  [[nodiscard]] double speed(std::size_t i) const { return results_[i].speed; }
  [[nodiscard]] bool moving(std::size_t i) const { return results_[i].speed > options_.moving_speed; }
  // CoHAN's `human_still` for the stuck test: STOPPED or STATIC, or slower than moving_speed.
  [[nodiscard]] bool still(std::size_t i) const;
  // Ends the block of world.humans[i]: STATIC unless it moves (then MOVING) (§3.3 B3).
  void release(const WorldSnapshot& world, std::size_t i);

 private:
  struct Result {
    HumanState state = HumanState::kUnknown;
    double speed = 0.0;
  };
  void observe(const HumanTrack& track, HumanMemory& memory) const;

  StateOptions options_;
  predictors::HumanCache<HumanMemory> memory_;
  std::vector<Result> results_;
};

}  // namespace hanav::plugins::cohan_modes
