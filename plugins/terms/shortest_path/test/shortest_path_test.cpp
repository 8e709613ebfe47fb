// Unit tests of the `shortest_path` term: r = ‖Δs‖, zero for coincident knots, the Jacobian
// against central differences at seeded random knots.
#include <gtest/gtest.h>

#include <cmath>

#include "shortest_path_term.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"

namespace {

using hanav::plugins::ShortestPathTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

struct Fixture {
  Fixture() { EXPECT_TRUE(term.configure(hanav::testing::params_from_schema(ShortestPathTerm::schema()), host)); }
  hanav::testing::FakeHost host;
  ShortestPathTerm term;
};

TEST(ShortestPathTerm, Signature) {
  const Fixture f;
  EXPECT_EQ(f.term.signature().window, 2);
  EXPECT_EQ(f.term.signature().residuals, 1);
  EXPECT_EQ(f.term.signature().placement, hanav::TermPlacement::kEveryWindow);
  EXPECT_TRUE(f.term.signature().analytic_jacobian);
}

TEST(ShortestPathTerm, ResidualIsTheSegmentLength) {
  const Fixture f;
  const TermWindow w{.robot = {{1, 1, 0.3, 0.5}, {4, 5, -2.0, 0}}};
  const auto e = evaluate(f.term, w.input(), true);
  ASSERT_TRUE(e.ok);
  EXPECT_DOUBLE_EQ(e.residuals[0], 5.0);
  EXPECT_DOUBLE_EQ(e.jacobian_at(0, 0), -0.6);
  EXPECT_DOUBLE_EQ(e.jacobian_at(0, 5), 0.8);
  EXPECT_EQ(e.jacobian_at(0, 2), 0.0);  // headings and time steps do not enter
  EXPECT_EQ(e.jacobian_at(0, 3), 0.0);
}

TEST(ShortestPathTerm, CoincidentKnotsGiveZero) {
  const Fixture f;
  const TermWindow w{.robot = {{1, 1, 0.3, 0.0}, {1, 1, 2.0, 0}}};
  const auto e = evaluate(f.term, w.input(), true);
  EXPECT_TRUE(e.ok);
  EXPECT_TRUE(e.all_finite());
  EXPECT_EQ(e.residuals[0], 0.0);
}

TEST(ShortestPathTerm, AnalyticJacobianMatchesCentralDifferences) {
  const Fixture f;
  hanav::testing::RandomKnots random(11);
  for (int trial = 0; trial < 200; ++trial) {
    const TermWindow w{.robot = random.chain(2, random.uniform(0.01, 0.8), random.uniform(-3, 3))};
    const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, w.input());
    ASSERT_TRUE(c.evaluated);
    EXPECT_LT(c.max_abs_error, 1e-6) << c.describe();
  }
}

}  // namespace
