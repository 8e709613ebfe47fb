// Unit tests of the `human_time_optimal` term: the CoHAN weight, r = √weight · ΔT of the window's
// human band, the robot `time_optimal` residual for weight 1, the Jacobian, degenerate and NaN steps.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "human_time_optimal_term.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"
#include "time_optimal_term.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::HumanTimeOptimalTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

struct Configured {
  explicit Configured(std::initializer_list<hanav::testing::ParamOverride> overrides = {}) {
    EXPECT_TRUE(term.configure(hanav::testing::params_from_schema(HumanTimeOptimalTerm::schema(), overrides), host));
  }
  hanav::testing::FakeHost host;
  HumanTimeOptimalTerm term;
};

TEST(HumanTimeOptimalTerm, SignatureAndCohanWeight) {
  EXPECT_EQ(std::get<double>(*HumanTimeOptimalTerm::schema().find("weight_optimaltime")->default_value), 3.0);
  const Configured configured;
  const HumanTimeOptimalTerm& term = configured.term;
  const hanav::TermSignature s = term.signature();
  EXPECT_EQ(s.bands, hanav::TermBands::kHuman);
  EXPECT_EQ(s.window, 2);
  EXPECT_EQ(s.residuals, 1);
  EXPECT_EQ(s.placement, hanav::TermPlacement::kEveryWindow);
  EXPECT_TRUE(s.analytic_jacobian);
}

TEST(HumanTimeOptimalTerm, ResidualIsTheScaledTimeStep) {
  const Configured configured;
  const HumanTimeOptimalTerm& term = configured.term;
  const TermWindow w{.human = {{1, 2, 0.3, 0.35}, {1.4, 2, 0.3, 0.2}}};
  const auto e = evaluate(term, w.input(), true);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.residuals[0], std::sqrt(3.0) * 0.35, 1e-15);  // cost 3 · ΔT²
  for (int c = 0; c < 8; ++c) EXPECT_EQ(e.jacobian_at(0, c), c == 3 ? std::sqrt(3.0) : 0.0);
  const hanav::sdk::JacobianCheck check = hanav::sdk::check_jacobian(term, w.input());
  EXPECT_LT(check.max_abs_error, 1e-8) << check.describe();
}

TEST(HumanTimeOptimalTerm, WeightOneIsTheRobotTermBitForBit) {
  const Configured configured({{"weight_optimaltime", 1.0}});
  const HumanTimeOptimalTerm& human = configured.term;
  hanav::testing::FakeHost host;
  hanav::plugins::TimeOptimalTerm robot;
  ASSERT_TRUE(robot.configure(hanav::testing::params_from_schema(hanav::plugins::TimeOptimalTerm::schema()), host));
  hanav::testing::RandomKnots random(3);
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<Knot> knots = random.chain(2);
    const auto h = evaluate(human, TermWindow{.human = knots}.input(), true);
    const auto r = evaluate(robot, TermWindow{.robot = knots}.input(), true);
    EXPECT_EQ(h.residuals, r.residuals);
    EXPECT_EQ(h.jacobian, r.jacobian);
  }
}

TEST(HumanTimeOptimalTerm, DegenerateAndNanSteps) {
  const Configured configured;
  const HumanTimeOptimalTerm& term = configured.term;
  const auto zero = evaluate(term, TermWindow{.human = {{1, 1, 0, 0}, {1, 1, 0, 0}}}.input(), true);
  EXPECT_TRUE(zero.ok);
  EXPECT_EQ(zero.residuals[0], 0.0);
  EXPECT_TRUE(zero.all_finite());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(evaluate(term, TermWindow{.human = {{1, 1, 0, nan}, {1, 1, 0, 0}}}.input()).ok);
}

}  // namespace
