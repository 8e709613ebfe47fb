// Writing a `ModeDecision` without allocating in steady state (mode_policy.hpp: the host hands the
// same decision every cycle; `assess` may not allocate beyond the capacity of its vectors).
//
//   mode_policies::begin_decision(decision, world.humans.size());   // every field reset
//   mode_policies::ReasonText text;                                  // a member: fixed buffer
//   text.clear();
//   text.append("DualBand: humans ");
//   text.append_ids(decision.banded_humans);
//   mode_policies::add_band(decision, id, predictor_id);            // reuses the string storage
//   mode_policies::end_bands(decision, count);
//   text.write_to(decision.reason);
//
// `begin_decision` reserves room for `kReservedHumans` humans (or as many as the world holds) and a
// reason of `ReasonText::kCapacity` characters the first time, so that the vectors grow on the
// first cycle only. Predictor ids are assigned into the existing entries of `predictors` (keeping
// their string storage); ids longer than the library's small-string buffer (15 characters in
// libstdc++) allocate when the number of bands grows back after shrinking.
#pragma once

#include <algorithm>
#include <array>
#include <cstdarg>
#include <cstddef>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>

#include "hanav/world.hpp"

namespace hanav::mode_policies {

inline constexpr std::size_t kReservedHumans = 64;

// One line of at most kCapacity − 1 characters, formatted into a fixed buffer (longer text is cut).
class ReasonText {
 public:
  static constexpr std::size_t kCapacity = 256;

  void clear() {
    size_ = 0;
    buffer_[0] = '\0';
  }
  // printf-style; the attribute lets the compiler check the arguments (argument 1 is `this`).
  [[gnu::format(printf, 2, 3)]] void append(const char* format, ...) {
    if (size_ + 1 >= kCapacity) return;
    va_list args;
    va_start(args, format);
    const int n = std::vsnprintf(buffer_.data() + size_, kCapacity - size_, format, args);
    va_end(args);
    if (n > 0) size_ = std::min(kCapacity - 1, size_ + static_cast<std::size_t>(n));
  }
  // "3, 5, 8"
  void append_ids(std::span<const int> ids) {
    for (std::size_t k = 0; k < ids.size(); ++k) append(k == 0 ? "%d" : ", %d", ids[k]);
  }
  [[nodiscard]] std::string_view view() const { return {buffer_.data(), size_}; }
  // Assigns within the capacity begin_decision reserved: no allocation.
  void write_to(std::string& out) const { out.assign(buffer_.data(), size_); }

 private:
  std::array<char, kCapacity> buffer_{};
  std::size_t size_ = 0;
};

// Resets every field of `decision` for a new cycle (predictors are kept for add_band to reuse).
inline void begin_decision(ModeDecision& decision, std::size_t humans) {
  const std::size_t room = std::max(humans, kReservedHumans);
  if (decision.banded_humans.capacity() < room) decision.banded_humans.reserve(room);
  if (decision.predictors.capacity() < room) decision.predictors.reserve(room);
  if (decision.humans.capacity() < room) decision.humans.reserve(room);
  if (decision.reason.capacity() < ReasonText::kCapacity) decision.reason.reserve(ReasonText::kCapacity);
  decision.mode = PlanningMode::kSingleBand;
  decision.banded_humans.clear();
  decision.goal_override.reset();
  decision.reason.clear();
  decision.humans.clear();
  decision.goal_reached_reportable = true;
}

// Appends a band for `human_id` served by `predictor`; the k-th call of a cycle writes predictors[k].
inline void add_band(ModeDecision& decision, int human_id, const std::string& predictor) {
  const std::size_t k = decision.banded_humans.size();
  decision.banded_humans.push_back(human_id);
  if (k < decision.predictors.size()) {
    decision.predictors[k].human_id = human_id;
    decision.predictors[k].predictor.assign(predictor);
  } else {
    decision.predictors.push_back({human_id, predictor});
  }
}

// Drops the predictor entries past the bands of this cycle (call once, after the last add_band).
inline void end_bands(ModeDecision& decision) { decision.predictors.resize(decision.banded_humans.size()); }

}  // namespace hanav::mode_policies
