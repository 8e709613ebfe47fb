// Test helper: evaluate a `hanav::Term` on a few knots without the band problem.
//
// What it is for: term unit tests (and the term conformance suite) build a window of knots, call
// `evaluate` with and without a Jacobian, and compare. This keeps the spans, sizes and buffers in
// one place:
//
//   hanav::testing::TermWindow w{.robot = {{0, 0, 0, 0.5}, {0.5, 0, 0, 0}}, .first_index = 3};
//   const hanav::testing::Evaluation e = hanav::testing::evaluate(term, w.input(), /*jacobian=*/true);
//   EXPECT_TRUE(e.ok);
//   EXPECT_NEAR(e.residuals[0], 0.2, 1e-12);
//   EXPECT_DOUBLE_EQ(e.jacobian_at(0, 3), -0.4);   // row 0, column 4*knot + {x,y,theta,dt}
//
// Buffers are filled with NaN before the call, so a residual or Jacobian entry the term forgot to
// write shows up as non-finite. Only <hanav/...> headers are included, so any plugin's test may use it.
#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "hanav/sdk/jacobian.hpp"
#include "hanav/term.hpp"

namespace hanav::testing {

// Knots of one window and where the window sits in its band.
struct TermWindow {
  std::vector<Knot> robot{};
  std::vector<Knot> human{};
  int first_index = 1;
  int band_size = 10;
  double time_at_first = 0.0;
  int human_id = 1;
  double human_radius = 0.3;

  // Valid while this window lives and its knot vectors are not resized.
  [[nodiscard]] TermInput input() const {
    TermInput in;
    in.robot = robot;
    in.human = human;
    in.first_index = first_index;
    in.band_size = band_size;
    in.time_at_first = time_at_first;
    in.human_id = human_id;
    in.human_radius = human_radius;
    return in;
  }
};

struct Evaluation {
  bool ok = false;
  int columns = 0;
  std::vector<double> residuals;
  std::vector<double> jacobian;  // empty unless asked for
  [[nodiscard]] double jacobian_at(int row, int column) const {
    return jacobian[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns) +
                    static_cast<std::size_t>(column)];
  }
  [[nodiscard]] bool all_finite() const {
    for (const double r : residuals)
      if (!std::isfinite(r)) return false;
    for (const double j : jacobian)
      if (!std::isfinite(j)) return false;
    return true;
  }
};

inline Evaluation evaluate(const Term& term, const TermInput& input, bool with_jacobian = false) {
  const TermSignature s = term.signature();
  Evaluation e;
  e.columns = sdk::jacobian_columns(s);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  e.residuals.assign(static_cast<std::size_t>(s.residuals), nan);
  if (with_jacobian)
    e.jacobian.assign(static_cast<std::size_t>(s.residuals) * static_cast<std::size_t>(e.columns), nan);
  e.ok = term.evaluate(input, e.residuals, with_jacobian ? e.jacobian.data() : nullptr);
  return e;
}

// Seeded random knots around a straight band, for Jacobian checks.
class RandomKnots {
 public:
  explicit RandomKnots(unsigned seed) : rng_(seed) {}

  Knot knot(double x, double y) { return {x + offset_(rng_), y + offset_(rng_), heading_(rng_), step_(rng_)}; }
  // `count` knots spaced about `spacing` along the heading `direction`, each perturbed.
  std::vector<Knot> chain(int count, double spacing = 0.3, double direction = 0.0) {
    std::vector<Knot> knots;
    const double x0 = position_(rng_);
    const double y0 = position_(rng_);
    for (int i = 0; i < count; ++i) {
      Knot k = knot(x0 + i * spacing * std::cos(direction), y0 + i * spacing * std::sin(direction));
      k.theta = direction + 0.6 * heading_(rng_) / std::numbers::pi;
      knots.push_back(k);
    }
    return knots;
  }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  std::mt19937& engine() { return rng_; }

 private:
  std::mt19937 rng_;
  std::uniform_real_distribution<double> offset_{-0.15, 0.15};
  std::uniform_real_distribution<double> position_{-3.0, 3.0};
  std::uniform_real_distribution<double> heading_{-std::numbers::pi, std::numbers::pi};
  std::uniform_real_distribution<double> step_{0.1, 0.7};
};

}  // namespace hanav::testing
