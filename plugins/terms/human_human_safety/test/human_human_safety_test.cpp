// Unit tests of the `human_human_safety` term: hand-computed penalties (mission_spec.md §2.3.2: with
// CoHAN's values the penalty starts below a centre distance of 0.81 m), each human's own radius, the
// analytic Jacobian against central differences at seeded random knots, and degenerate input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "human_human_safety_term.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::HumanHumanSafetyTerm;

constexpr double kEpsilon = 0.01;

// A kHumanPair window (the harness's TermWindow has no second human).
struct PairWindow {
  std::vector<Knot> first;
  std::vector<Knot> second;
  double radius1 = 0.3;
  double radius2 = 0.3;
  [[nodiscard]] hanav::TermInput input() const {
    hanav::TermInput in;
    in.human = first;
    in.human2 = second;
    in.first_index = 2;
    in.band_size = 8;
    in.human_index = 0;
    in.human_id = 1;
    in.human_radius = radius1;
    in.human2_index = 1;
    in.human2_id = 2;
    in.human2_radius = radius2;
    return in;
  }
};

struct Fixture {
  explicit Fixture(std::initializer_list<hanav::testing::ParamOverride> overrides = {}) {
    const hanav::Status s =
        term.configure(hanav::testing::params_from_schema(HumanHumanSafetyTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
    hanav::TermCycle cycle;
    cycle.penalty_epsilon = kEpsilon;
    EXPECT_TRUE(term.prepare(cycle));
  }
  hanav::testing::Evaluation at(Knot a, Knot b, bool with_jacobian = false, double r1 = 0.3, double r2 = 0.3) const {
    const PairWindow w{.first = {a}, .second = {b}, .radius1 = r1, .radius2 = r2};
    return hanav::testing::evaluate(term, w.input(), with_jacobian);
  }
  hanav::testing::FakeHost host;
  HumanHumanSafetyTerm term;
};

TEST(HumanHumanSafetyTerm, SignatureAndDefaults) {
  const hanav::ParamSchema schema = HumanHumanSafetyTerm::schema();
  EXPECT_EQ(std::get<double>(*schema.find("min_human_human_dist")->default_value), 0.2);
  EXPECT_EQ(std::get<double>(*schema.find("weight_human_human_safety")->default_value), 2.0);
  const Fixture f;
  const hanav::TermSignature s = f.term.signature();
  EXPECT_EQ(s.bands, hanav::TermBands::kHumanPair);
  EXPECT_EQ(s.window, 1);
  EXPECT_EQ(s.residuals, 1);
  EXPECT_TRUE(s.analytic_jacobian);
  EXPECT_EQ(hanav::sdk::jacobian_columns(s), 8);
}

TEST(HumanHumanSafetyTerm, QuadraticPenaltyBelowPointEightOneMetres) {
  const Fixture f;
  // Centres 0.5 m apart: dist = 0.5 − 0.6 = −0.1, gap = 0.21 + 0.1 = 0.31, e = 0.31² + 0.31 = 0.4061.
  const auto e = f.at({0, 0, 0, 0.4}, {0, 0.5, 1.0, 0.4}, true);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.residuals[0], std::sqrt(2.0) * 0.4061, 1e-12);
  // d/d y1 = √2 · (−(2 · 0.31 + 1)) · (0 − 0.5) / 0.5 = √2 · 1.62; the second human's is opposite.
  EXPECT_NEAR(e.jacobian_at(0, 1), std::sqrt(2.0) * 1.62, 1e-12);
  EXPECT_NEAR(e.jacobian_at(0, 5), -std::sqrt(2.0) * 1.62, 1e-12);
  EXPECT_EQ(e.jacobian_at(0, 0), 0.0);
  // The penalty starts at 0.3 + 0.3 + 0.2 + 0.01 = 0.81 m.
  EXPECT_EQ(f.at({0, 0, 0, 0}, {0.8101, 0, 0, 0}).residuals[0], 0.0);
  EXPECT_GT(f.at({0, 0, 0, 0}, {0.8099, 0, 0, 0}).residuals[0], 0.0);
  // Each human's own radius (CoHAN: 2 · human_radius): 0.2 + 0.25, centres 0.8 m: gap = 0.21 − 0.35 < 0.
  EXPECT_EQ(f.at({0, 0, 0, 0}, {0.8, 0, 0, 0}, false, 0.2, 0.25).residuals[0], 0.0);
  EXPECT_NEAR(f.at({0, 0, 0, 0}, {0.6, 0, 0, 0}, false, 0.2, 0.25).residuals[0], std::sqrt(2.0) * (0.06 * 0.06 + 0.06),
              1e-12);
}

TEST(HumanHumanSafetyTerm, AnalyticJacobianMatchesCentralDifferences) {
  hanav::testing::RandomKnots random(99);
  const Fixture f;
  int active = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Knot a = random.knot(random.uniform(-2, 2), random.uniform(-2, 2));
    const double angle = random.uniform(-3.1, 3.1);
    const double distance = random.uniform(0.05, 1.0);
    const Knot b = random.knot(a.x + distance * std::cos(angle), a.y + distance * std::sin(angle));
    const PairWindow w{.first = {a}, .second = {b}, .radius1 = 0.3, .radius2 = random.uniform(0.2, 0.4)};
    const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, w.input());
    ASSERT_TRUE(c.evaluated);
    EXPECT_LT(c.max_abs_error, 1e-6) << "trial " << trial << ": " << c.describe();
    active += hanav::testing::evaluate(f.term, w.input()).residuals[0] != 0.0 ? 1 : 0;
  }
  EXPECT_GT(active, 100);
}

TEST(HumanHumanSafetyTerm, DegenerateInputGivesFiniteOutput) {
  const Fixture f;
  const auto coincident = f.at({1, 1, 0.3, 0.0}, {1, 1, -2.0, 0.0}, true);
  EXPECT_TRUE(coincident.ok);
  EXPECT_TRUE(coincident.all_finite());
  EXPECT_NEAR(coincident.residuals[0], std::sqrt(2.0) * (0.81 * 0.81 + 0.81), 1e-12);
  // A window without a second human (not a pair window) writes zeros.
  hanav::TermInput lone;
  const std::vector<Knot> one{{0, 0, 0, 0}};
  lone.human = one;
  const auto e = hanav::testing::evaluate(f.term, lone, true);
  EXPECT_TRUE(e.ok);
  EXPECT_EQ(e.residuals[0], 0.0);
  EXPECT_TRUE(e.all_finite());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(f.at({nan, 0, 0, 0}, {0, 0, 0, 0}).ok);
}

}  // namespace
