// Unit tests of the shared term helpers: values of the segment kinematics on hand-computed cases,
// their gradients against central differences at seeded random segments, finite output for
// degenerate segments, the penalty derivatives on each branch, and the fast forms (value-only
// helpers, wrapped_angle, HeadingMemo) against the forms they stand in for, bit for bit.
#include "terms/common/band_kinematics.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <vector>

#include "terms/common/penalty_derivatives.hpp"
#include "testing/term_harness.hpp"

namespace {

using hanav::Knot;
namespace terms = hanav::plugins::terms;

// Central differences of f over the 8 variables of (a, b).
std::array<double, 8> numeric_gradient(const std::function<double(const Knot&, const Knot&)>& f, Knot a, Knot b) {
  std::array<double, 8> g{};
  const double h = 1e-6;
  for (int k = 0; k < 8; ++k) {
    Knot& knot = k < 4 ? a : b;
    double* vars[4] = {&knot.x, &knot.y, &knot.theta, &knot.dt};
    double* v = vars[k % 4];
    const double saved = *v;
    *v = saved + h;
    const double plus = f(a, b);
    *v = saved - h;
    const double minus = f(a, b);
    *v = saved;
    g[k] = (plus - minus) / (2 * h);
  }
  return g;
}

void expect_gradient(const std::function<terms::SegmentValue(const Knot&, const Knot&)>& f, const Knot& a,
                     const Knot& b, const char* what) {
  const terms::SegmentValue analytic = f(a, b);
  const auto numeric = numeric_gradient([&](const Knot& p, const Knot& q) { return f(p, q).value; }, a, b);
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(analytic.gradient[k], numeric[k], 1e-6 * std::max(1.0, std::abs(numeric[k])))
        << what << " column " << k;
  }
}

TEST(BandKinematics, HandComputedValues) {
  const Knot a{1.0, 2.0, std::numbers::pi / 2, 0.5};
  const Knot b{1.0, 3.0, std::numbers::pi / 2 + 0.25, 0.0};
  EXPECT_NEAR(terms::segment_length(a, b, false).value, 1.0, 1e-15);
  EXPECT_NEAR(terms::signed_speed(a, b, false).value, 2.0 * 100.0 / 101.0, 1e-12);
  EXPECT_NEAR(terms::turn_rate(a, b).value, 0.5, 1e-15);
  const terms::BodyVelocity v = terms::body_velocity(a, b);
  EXPECT_NEAR(v.vx.value, 2.0, 1e-12);  // straight ahead in a's frame
  EXPECT_NEAR(v.vy.value, 0.0, 1e-12);
  const Knot back{1.0, 1.0, std::numbers::pi / 2, 0.0};
  EXPECT_NEAR(terms::signed_speed(a, back, false).value, -2.0 * 100.0 / 101.0, 1e-12);
  EXPECT_NEAR(terms::body_velocity(a, Knot{0.0, 2.0, 0, 0}).vy.value, 2.0, 1e-12);  // to a's left
}

TEST(BandKinematics, GradientsMatchCentralDifferences) {
  hanav::testing::RandomKnots random(7);
  for (int trial = 0; trial < 300; ++trial) {
    const auto knots = random.chain(2, random.uniform(0.0, 0.6), random.uniform(-3.0, 3.0));
    const Knot& a = knots[0];
    const Knot& b = knots[1];
    for (const bool exact : {false, true}) {
      expect_gradient([exact](const Knot& p, const Knot& q) { return terms::segment_length(p, q, exact); }, a, b,
                      "segment_length");
      expect_gradient([exact](const Knot& p, const Knot& q) { return terms::signed_speed(p, q, exact); }, a, b,
                      "signed_speed");
    }
    expect_gradient(terms::turn_rate, a, b, "turn_rate");
    expect_gradient([](const Knot& p, const Knot& q) { return terms::body_velocity(p, q).vx; }, a, b, "vx");
    expect_gradient([](const Knot& p, const Knot& q) { return terms::body_velocity(p, q).vy; }, a, b, "vy");
  }
}

TEST(BandKinematics, ExactArcLengthNearAStraightSegment) {
  // The series branch (|Δθ/2| < 1e-4) and the closed form agree where they meet.
  const Knot a{0, 0, 0, 1};
  const Knot just_below{1, 0, 1.999e-4, 0};
  const Knot just_above{1, 0, 2.001e-4, 0};
  // Reference: u / sin(u) with u = Δθ/2, in long double.
  const auto reference = [](long double turn) { return static_cast<double>((turn / 2) / std::sin(turn / 2)); };
  EXPECT_NEAR(terms::segment_length(a, just_below, true).value, reference(1.999e-4L), 1e-15);
  EXPECT_NEAR(terms::segment_length(a, just_above, true).value, reference(2.001e-4L), 1e-15);
  expect_gradient([](const Knot& p, const Knot& q) { return terms::segment_length(p, q, true); }, a,
                  Knot{1, 0, 1e-5, 0}, "series branch");
}

TEST(BandKinematics, DegenerateSegmentsAreFinite) {
  for (const auto& [a, b] : {std::pair<Knot, Knot>{{1, 1, 0.3, 0.0}, {2, 1, 0.5, 0}},
                             std::pair<Knot, Knot>{{1, 1, 0.3, 0.5}, {1, 1, 0.3, 0}},
                             std::pair<Knot, Knot>{{1, 1, 0.3, 0.0}, {1, 1, 0.3, 0}}}) {
    for (const terms::SegmentValue& s :
         {terms::segment_length(a, b, true), terms::signed_speed(a, b, true), terms::turn_rate(a, b),
          terms::body_velocity(a, b).vx, terms::body_velocity(a, b).vy}) {
      EXPECT_TRUE(std::isfinite(s.value));
      for (const double g : s.gradient) EXPECT_TRUE(std::isfinite(g));
    }
  }
  // ΔT = 0 is clamped, so its derivative is zero.
  EXPECT_EQ(terms::signed_speed({0, 0, 0, 0.0}, {1, 0, 0, 0}, false).gradient[3], 0.0);
}

TEST(PenaltyDerivatives, SlopeOfEachBranch) {
  EXPECT_EQ(terms::penalty_bound_to_interval_derivative(-2.0, 1.0, 0.1), -1.0);
  EXPECT_EQ(terms::penalty_bound_to_interval_derivative(0.5, 1.0, 0.1), 0.0);
  EXPECT_EQ(terms::penalty_bound_to_interval_derivative(0.95, 1.0, 0.1), 1.0);
  EXPECT_EQ(terms::penalty_bound_to_interval_derivative(0.0, -0.2, 0.7, 0.1), 0.0);
  EXPECT_EQ(terms::penalty_bound_to_interval_derivative(0.59, -0.2, 0.7, 0.1), 0.0);
  EXPECT_EQ(terms::penalty_bound_to_interval_derivative(-0.11, -0.2, 0.7, 0.1), -1.0);
  EXPECT_EQ(terms::penalty_bound_to_interval_derivative(0.65, -0.2, 0.7, 0.1), 1.0);
  EXPECT_EQ(terms::penalty_bound_from_below_derivative(0.35, 0.3, 0.01), 0.0);
  EXPECT_EQ(terms::penalty_bound_from_below_derivative(0.30, 0.3, 0.01), -1.0);
  EXPECT_EQ(terms::penalty_bound_from_above_derivative(0.28, 0.3, 0.01), 0.0);
  EXPECT_EQ(terms::penalty_bound_from_above_derivative(0.30, 0.3, 0.01), 1.0);
}

}  // namespace

namespace {

// Residual-only evaluation relies on the value forms giving exactly the gradient forms' values.
TEST(BandKinematics, ValueFormsAreBitForBitTheGradientFormsValues) {
  hanav::testing::RandomKnots random(11);
  for (int trial = 0; trial < 500; ++trial) {
    // Every fourth segment turns by more than pi, so that the wrap is exercised too.
    const double turn = trial % 4 == 0 ? random.uniform(3.2, 6.0) : 0.0;
    auto knots = random.chain(2, random.uniform(0.0, 0.6), random.uniform(-3.0, 3.0));
    knots[1].theta += turn;
    const Knot& a = knots[0];
    const Knot& b = knots[1];
    const terms::Heading heading = terms::heading_of(a);
    for (const bool exact : {false, true}) {
      EXPECT_EQ(terms::segment_length_value(a, b, exact), terms::segment_length(a, b, exact).value);
      EXPECT_EQ(terms::signed_speed_value(a, b, exact), terms::signed_speed(a, b, exact).value);
      EXPECT_EQ(terms::signed_speed_value(a, b, exact, heading), terms::signed_speed(a, b, exact).value);
      const terms::SegmentValue with_heading = terms::signed_speed(a, b, exact, heading);
      const terms::SegmentValue plain = terms::signed_speed(a, b, exact);
      EXPECT_EQ(with_heading.value, plain.value);
      for (int k = 0; k < 8; ++k) EXPECT_EQ(with_heading.gradient[k], plain.gradient[k]);
    }
    EXPECT_EQ(terms::turn_rate_value(a, b), terms::turn_rate(a, b).value);
    const terms::BodyVelocity v = terms::body_velocity(a, b);
    EXPECT_EQ(terms::body_velocity_value(a, b).vx, v.vx.value);
    EXPECT_EQ(terms::body_velocity_value(a, b).vy, v.vy.value);
    EXPECT_EQ(terms::body_velocity_value(a, b, heading).vx, v.vx.value);
    EXPECT_EQ(terms::body_velocity(a, b, heading).vy.gradient[2], v.vy.gradient[2]);
  }
}

TEST(BandKinematics, WrappedAngleIsNormalizeAngleBitForBit) {
  const double pi = std::numbers::pi;
  std::vector<double> angles = {0.0,
                                -0.0,
                                pi,
                                -pi,
                                2 * pi,
                                -2 * pi,
                                3 * pi,
                                -3 * pi,
                                1e-300,
                                -1e-300,
                                1e10,
                                -1e10,
                                0.5,
                                -0.5,
                                std::nextafter(pi, 0.0),
                                std::nextafter(pi, 4.0),
                                std::nextafter(-pi, 0.0),
                                std::nextafter(-pi, -4.0)};
  hanav::testing::RandomKnots random(3);
  for (int i = 0; i < 2000; ++i) angles.push_back(random.uniform(-20.0, 20.0));
  for (const double a : angles) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(terms::wrapped_angle(a)),
              std::bit_cast<std::uint64_t>(hanav::normalize_angle(a)))
        << "angle " << a;
  }
  EXPECT_TRUE(std::isnan(terms::wrapped_angle(std::nan(""))));
}

TEST(BandKinematics, HeadingMemoGivesHeadingOfBitForBit) {
  const terms::HeadingMemo memo;
  hanav::testing::RandomKnots random(5);
  std::vector<double> thetas = {0.0, -0.0, 0.0, 1.0, 1.0, -2.0, 1.0};
  for (int i = 0; i < 200; ++i) thetas.push_back(i % 3 == 0 ? thetas.back() : random.uniform(-4.0, 4.0));
  for (const double theta : thetas) {
    const Knot k{0.0, 0.0, theta, 0.0};
    const terms::Heading expected = terms::heading_of(k);
    const terms::Heading got = memo(k);
    // Bit patterns: sin(-0) is -0, which a comparison of values would not tell from sin(+0).
    EXPECT_EQ(std::bit_cast<std::uint64_t>(got.cos), std::bit_cast<std::uint64_t>(expected.cos)) << theta;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(got.sin), std::bit_cast<std::uint64_t>(expected.sin)) << theta;
  }
}

}  // namespace
