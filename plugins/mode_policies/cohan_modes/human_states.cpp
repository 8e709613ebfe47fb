#include "human_states.hpp"

#include <algorithm>
#include <cmath>

#include "mode_policies/common/human_candidates.hpp"

namespace hanav::plugins::cohan_modes {

void HumanStates::configure(const StateOptions& options, std::size_t reserve) {
  options_ = options;
  options_.speed_samples = std::clamp(options_.speed_samples, 1, kMaxSpeedSamples);
  memory_.clear();
  results_.clear();
  results_.reserve(reserve);
  // Warm the cache's slots so that the first `reserve` humans do not allocate later.
  for (std::size_t k = 0; k < reserve; ++k) memory_.touch(-1 - static_cast<int>(k), 0.0);
  memory_.forget(1.0, -1.0);  // every slot unseen: free, storage kept
}

void HumanStates::clear() { memory_.forget(-1e300, 0.0); }  // "the clock went back": all forgotten

bool HumanStates::still(std::size_t i) const {
  const HumanState s = results_[i].state;
  return s == HumanState::kStopped || s == HumanState::kStatic || (s != HumanState::kUnknown && !moving(i));
}

void HumanStates::update(const WorldSnapshot& world) {
  // Forget before touching: a human back after a long absence starts afresh in this very cycle.
  memory_.forget(world.time, options_.forget_after_s);
  results_.clear();
  for (const HumanTrack& track : world.humans) {
    if (!mode_policies::usable(track)) {
      results_.push_back({});  // not observed: kUnknown, not touched (forgotten if it stays so)
      continue;
    }
    HumanMemory& memory = memory_.touch(track.id, world.time);
    observe(track, memory);
    results_.push_back({memory.state, memory.speed});
  }
}

void HumanStates::observe(const HumanTrack& track, HumanMemory& memory) const {
  if (memory.observed && track.stamp < memory.stamp) memory.reset();  // the track's clock went back
  if (memory.observed && !(track.stamp > memory.stamp)) return;       // the same observation again
  const Twist2D& v = track.velocity;
  // |v_h| = hypot(vx, vy) into a window of num_moving_avg values, nominal = mean (§3.2 step 1);
  // CoHAN's MOVING test itself uses |vx| + |vy| + |ω|.
  const double sample =
      options_.cohan_speed_sum ? std::abs(v.vx) + std::abs(v.vy) + std::abs(v.omega) : planar_norm(v.vx, v.vy);
  memory.samples[static_cast<std::size_t>(memory.next)] = sample;
  memory.next = (memory.next + 1) % options_.speed_samples;
  memory.count = std::min(memory.count + 1, options_.speed_samples);
  double sum = 0.0;
  for (int k = 0; k < memory.count; ++k) sum += memory.samples[static_cast<std::size_t>(k)];
  memory.speed = sum / memory.count;

  const bool moving = memory.speed > options_.moving_speed;
  if (!memory.observed) {
    // First sight: MOVING by its speed (§3.2 step 1), else NO_STATE → STATIC (§3.2 step 5).
    memory.state = moving ? HumanState::kMoving : HumanState::kStatic;
  } else if (moving) {
    memory.state = HumanState::kMoving;  // a stopped or static human walks again
  } else if (memory.state == HumanState::kMoving && distance(track.pose, memory.pose) < options_.still_distance) {
    memory.state = HumanState::kStopped;  // moved < still_distance since the last message (§3.2 step 2)
  }
  memory.observed = true;
  memory.stamp = track.stamp;
  memory.pose = track.pose;
}

void HumanStates::release(const WorldSnapshot& world, std::size_t i) {
  if (i >= world.humans.size() || results_[i].state == HumanState::kUnknown) return;
  // The human was observed this cycle: touching finds its entry (no new slot).
  HumanMemory& memory = memory_.touch(world.humans[i].id, world.time);
  memory.state = moving(i) ? HumanState::kMoving : HumanState::kStatic;
  results_[i].state = memory.state;
}

}  // namespace hanav::plugins::cohan_modes
