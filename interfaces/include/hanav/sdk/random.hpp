// Seeded random numbers that are the same on every standard library.
//
// What it is for: simulated humans, crowd generation and perception noise must give the same run
// for the same seed, byte for byte (ARCHITECTURE.md §6). `std::normal_distribution` and
// `std::uniform_real_distribution` are implementation-defined; the engine `std::mt19937_64` is not.
// So every part of hanav draws through this class:
//
//   hanav::sdk::Random rng(seed);
//   const double speed = rng.normal(1.34, 0.26);
//   const double x = rng.uniform(0.0, 10.0);
//
// Hot-path safe: no allocation, no throw.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace hanav::sdk {

class Random {
 public:
  explicit Random(std::uint64_t seed = 1) : engine_(seed) {}
  void seed(std::uint64_t seed) {
    engine_.seed(seed);
    has_spare_ = false;
  }
  // Uniform in [0, 1): the top 53 bits of one 64-bit draw.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Normal by the Box–Muller transform (Box & Muller, Ann. Math. Stat. 29, 1958), pairs cached.
  double normal(double mean, double stddev) {
    if (has_spare_) {
      has_spare_ = false;
      return mean + stddev * spare_;
    }
    double u1 = uniform01();
    while (u1 <= 0.0) u1 = uniform01();
    const double u2 = uniform01();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * std::numbers::pi * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return mean + stddev * r * std::cos(a);
  }
  // A seed for a sub-stream (e.g. one per human), so adding a human does not shift the others.
  static std::uint64_t derive(std::uint64_t seed, std::uint64_t stream) {
    // splitmix64 finaliser (Steele, Lea, Flood, OOPSLA 2014) on seed ^ stream-hash
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace hanav::sdk
