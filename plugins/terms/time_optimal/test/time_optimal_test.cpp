// Unit tests of the `time_optimal` term: r = ΔT_i of the window's first knot, dr/dΔT_i = 1, the
// Jacobian against central differences, and finite output for degenerate knots.
#include <gtest/gtest.h>

#include <cmath>

#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"
#include "time_optimal_term.hpp"

namespace {

using hanav::plugins::TimeOptimalTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

struct Fixture {
  Fixture() { EXPECT_TRUE(term.configure(hanav::testing::params_from_schema(TimeOptimalTerm::schema()), host)); }
  hanav::testing::FakeHost host;
  TimeOptimalTerm term;
};

TEST(TimeOptimalTerm, SignatureBindsOneFreeTimeStepPerWindow) {
  const Fixture f;
  const hanav::TermSignature s = f.term.signature();
  EXPECT_EQ(s.window, 2);
  EXPECT_EQ(s.residuals, 1);
  EXPECT_EQ(s.placement, hanav::TermPlacement::kEveryWindow);
  EXPECT_TRUE(s.analytic_jacobian);
  EXPECT_TRUE(TimeOptimalTerm::schema().specs().empty());
}

TEST(TimeOptimalTerm, ResidualIsTheTimeStep) {
  const Fixture f;
  const TermWindow w{.robot = {{0, 0, 0, 0.37}, {5, 5, 1, 0.9}}};
  const auto e = evaluate(f.term, w.input(), true);
  ASSERT_TRUE(e.ok);
  EXPECT_EQ(e.residuals[0], 0.37);
  for (int c = 0; c < 8; ++c) EXPECT_EQ(e.jacobian_at(0, c), c == 3 ? 1.0 : 0.0);
  const TermWindow zero{.robot = {{0, 0, 0, 0.0}, {0, 0, 0, 0.0}}};
  EXPECT_EQ(evaluate(f.term, zero.input()).residuals[0], 0.0);  // the constraint "holds" at ΔT = 0
}

TEST(TimeOptimalTerm, AnalyticJacobianMatchesCentralDifferences) {
  const Fixture f;
  hanav::testing::RandomKnots random(5);
  for (int trial = 0; trial < 50; ++trial) {
    const TermWindow w{.robot = random.chain(2)};
    const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, w.input());
    ASSERT_TRUE(c.evaluated);
    EXPECT_LT(c.max_abs_error, 1e-8) << c.describe();
  }
}

TEST(TimeOptimalTerm, DegenerateAndNanInput) {
  const Fixture f;
  const TermWindow coincident{.robot = {{1, 1, 0, 0.0}, {1, 1, 0, 0.0}}};
  EXPECT_TRUE(evaluate(f.term, coincident.input(), true).all_finite());
  const TermWindow nan{.robot = {{1, 1, 0, std::nan("")}, {1, 1, 0, 0.0}}};
  EXPECT_FALSE(evaluate(f.term, nan.input()).ok);
}

}  // namespace
