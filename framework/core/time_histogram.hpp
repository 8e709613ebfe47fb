// Durations in fixed memory: log-spaced bins 0.5 % wide from 1 µs to about 25 s (values outside go
// to the end bins), so the percentiles of a run of any length - `hanav live` for a day - cost 27 kB
// and no allocation per sample. A percentile is the middle of its bin (within 0.25 % of a sample in
// that bin; the largest sample clamps it) and uses the nearest-rank rule on n samples: rank
// floor(q (n - 1)), as std::nth_element on the sorted samples.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace hanav::framework {

class TimeHistogram {
 public:
  void add(double ms) {
    if (!(ms >= 0.0)) ms = 0.0;  // NaN or negative: counted as the smallest
    ++bins_[index(ms)];
    ++count_;
    max_ = std::max(max_, ms);
  }
  [[nodiscard]] std::uint64_t count() const { return count_; }
  [[nodiscard]] double max() const { return max_; }
  // The q-quantile (q in [0, 1]) in ms; 0 without samples.
  [[nodiscard]] double percentile(double q) const {
    if (count_ == 0) return 0.0;
    if (!(q >= 0.0)) q = 0.0;  // NaN
    const auto rank = static_cast<std::uint64_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_ - 1));
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < kBins; ++i) {
      seen += bins_[i];
      if (seen > rank) return i == kBins - 1 ? max_ : std::min(middle(i), max_);  // the last bin has no middle
    }
    return max_;
  }

 private:
  static constexpr double kMinMs = 1e-3;
  static constexpr double kRatio = 1.005;
  static constexpr std::size_t kBins = 3420;  // the last bin starts at 1e-3 * 1.005^3418 ms: about 25 s

  static std::size_t index(double ms) {
    if (ms <= kMinMs) return 0;
    const double i = 1.0 + std::floor(std::log(ms / kMinMs) / std::log(kRatio));
    return i >= static_cast<double>(kBins - 1) ? kBins - 1 : static_cast<std::size_t>(i);
  }
  // Bin i > 0 holds [kMin kRatio^(i-1), kMin kRatio^i): its geometric middle.
  static double middle(std::size_t i) {
    return i == 0 ? kMinMs : kMinMs * std::pow(kRatio, static_cast<double>(i) - 0.5);
  }

  std::array<std::uint64_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  double max_ = 0.0;
};

}  // namespace hanav::framework
