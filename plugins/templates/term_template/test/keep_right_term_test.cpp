// Unit tests of the `keep_right` term: the analytic Jacobian against central differences at random
// knots (hanav/sdk/jacobian.hpp), and the residual on either side of the start-goal line.
#include "keep_right_term.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string_view>
#include <vector>

#include "hanav/sdk/jacobian.hpp"

namespace {

using hanav::Knot;
using my_hanav_terms::KeepRightTerm;

// The host services a term may use in `configure`; the real host provides them in a pipeline.
class TestHost final : public hanav::PluginHost {
 public:
  void log(hanav::LogLevel /*level*/, std::string_view /*message*/) override {}
  [[nodiscard]] const hanav::RobotLimits& robot() const override { return limits_; }
  [[nodiscard]] std::string_view instance_name() const override { return "local_planner.terms.0"; }

 private:
  hanav::RobotLimits limits_;
};

// A configured term whose line runs from `start` to `goal`.
class KeepRight {
 public:
  KeepRight(double offset_m, Knot start, Knot goal) {
    hanav::Params params;
    params.set("offset_m", offset_m);
    EXPECT_TRUE(term.configure(params, host));
    band = {start, Knot{}, goal};
    hanav::TermCycle cycle;
    cycle.robot_band = band;
    EXPECT_TRUE(term.prepare(cycle));
  }

  // The residual (and, when asked, the Jacobian) at one interior knot.
  double residual(Knot knot, std::array<double, 4>* jacobian = nullptr) const {
    std::array<double, 1> r{};
    EXPECT_TRUE(term.evaluate(input(knot), r, jacobian ? jacobian->data() : nullptr));
    return r[0];
  }

  hanav::TermInput input(const Knot& knot) const {
    knot_ = knot;
    hanav::TermInput in;
    in.robot = std::span<const Knot>(&knot_, 1);
    in.first_index = 1;
    in.band_size = static_cast<int>(band.size());
    return in;
  }

  TestHost host;
  KeepRightTerm term;
  std::vector<Knot> band;

 private:
  mutable Knot knot_;
};

TEST(KeepRightTerm, DeclaresAnAnalyticRobotTermOverOneInteriorKnot) {
  KeepRightTerm term;
  const hanav::TermSignature s = term.signature();
  EXPECT_EQ(s.bands, hanav::TermBands::kRobot);
  EXPECT_EQ(s.window, 1);
  EXPECT_EQ(s.residuals, 1);
  EXPECT_EQ(s.placement, hanav::TermPlacement::kInterior);
  EXPECT_TRUE(s.analytic_jacobian);
}

TEST(KeepRightTerm, SchemaDeclaresOffsetInMetresWithinZeroToFive) {
  const hanav::ParamSchema schema = KeepRightTerm::schema();
  const hanav::ParamSpec* offset = schema.find("offset_m");
  ASSERT_NE(offset, nullptr);
  EXPECT_EQ(offset->type, hanav::ParamType::kReal);
  EXPECT_EQ(std::get<double>(*offset->default_value), 0.3);
  EXPECT_EQ(offset->units, "m");
  EXPECT_EQ(*offset->min, 0.0);
  EXPECT_EQ(*offset->max, 5.0);
  EXPECT_EQ(schema.specs().size(), 1u);
}

TEST(KeepRightTerm, ResidualIsZeroRightOfTheLineByAtLeastTheOffset) {
  const KeepRight k(0.3, {0.0, 0.0, 0.0, 0.3}, {4.0, 0.0, 0.0, 0.0});  // line along +x: right is -y
  std::array<double, 4> jacobian{};
  EXPECT_EQ(k.residual({2.0, -0.5, 1.0, 0.3}, &jacobian), 0.0);
  EXPECT_EQ(jacobian, (std::array<double, 4>{0.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(k.residual({2.0, -0.3, 0.0, 0.3}), 0.0);   // exactly on the boundary
  EXPECT_EQ(k.residual({-3.0, -2.0, 0.0, 0.3}), 0.0);  // beyond the segment's ends the line continues

  const KeepRight no_offset(0.0, {0.0, 0.0, 0.0, 0.3}, {4.0, 0.0, 0.0, 0.0});
  EXPECT_EQ(no_offset.residual({2.0, -0.01, 0.0, 0.3}), 0.0);
}

TEST(KeepRightTerm, ResidualGrowsLinearlyLeftOfTheLine) {
  const KeepRight k(0.3, {0.0, 0.0, 0.0, 0.3}, {4.0, 0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(k.residual({2.0, 0.0, 0.0, 0.3}), 0.3);  // on the line: short by the offset
  std::array<double, 4> jacobian{};
  EXPECT_DOUBLE_EQ(k.residual({2.0, 0.2, 0.0, 0.3}, &jacobian), 0.5);
  EXPECT_EQ(jacobian, (std::array<double, 4>{0.0, 1.0, 0.0, 0.0}));
}

TEST(KeepRightTerm, RightIsTakenLookingFromStartToGoal) {
  const KeepRight k(0.3, {4.0, 0.0, 0.0, 0.3}, {0.0, 0.0, 0.0, 0.0});  // line along -x: right is +y
  EXPECT_EQ(k.residual({2.0, 0.5, 0.0, 0.3}), 0.0);
  EXPECT_DOUBLE_EQ(k.residual({2.0, -0.5, 0.0, 0.3}), 0.8);
}

TEST(KeepRightTerm, CoincidentStartAndGoalUseTheStartHeading) {
  const double up = std::numbers::pi / 2.0;  // heading +y: right is +x
  const KeepRight k(0.3, {1.0, 1.0, up, 0.3}, {1.0, 1.0, up, 0.0});
  EXPECT_EQ(k.residual({2.0, 1.0, 0.0, 0.3}), 0.0);
  EXPECT_NEAR(k.residual({0.0, 1.0, 0.0, 0.3}), 1.3, 1e-12);
}

TEST(KeepRightTerm, PrepareRefusesAnEmptyBand) {
  KeepRightTerm term;
  hanav::TermCycle cycle;  // robot_band empty
  EXPECT_FALSE(term.prepare(cycle));
}

TEST(KeepRightTerm, AnalyticJacobianMatchesNumericAtRandomKnots) {
  std::mt19937 rng(20240611);  // seeded: the same knots on every run
  std::uniform_real_distribution<double> position(-5.0, 5.0);
  std::uniform_real_distribution<double> heading(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> step(0.05, 0.6);
  std::uniform_real_distribution<double> offset(0.0, 2.0);
  int checked = 0;
  int active = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Knot start{position(rng), position(rng), heading(rng), step(rng)};
    const Knot goal{position(rng), position(rng), heading(rng), 0.0};
    const double offset_m = offset(rng);
    const KeepRight k(offset_m, start, goal);
    const Knot knot{position(rng), position(rng), heading(rng), step(rng)};
    // The expected residual, from the cross product (positive left of start -> goal).
    const double length = std::hypot(goal.x - start.x, goal.y - start.y);
    if (length < 1e-2) continue;
    const double lateral = ((goal.x - start.x) * (knot.y - start.y) - (goal.y - start.y) * (knot.x - start.x)) / length;
    // The penalty has a kink at the boundary; central differences straddling it are meaningless.
    if (std::abs(lateral + offset_m) < 1e-4) continue;
    const double r = k.residual(knot);
    EXPECT_NEAR(r, std::max(0.0, lateral + offset_m), 1e-9) << "trial " << trial;
    const hanav::sdk::JacobianCheck check = hanav::sdk::check_jacobian(k.term, k.input(knot));
    ASSERT_TRUE(check.evaluated) << "trial " << trial;
    EXPECT_LT(check.max_abs_error, 1e-6) << "trial " << trial << ": " << check.describe();
    ++checked;
    if (r > 0.0) ++active;
  }
  // Both sides of the line were exercised.
  EXPECT_GT(checked, 150);
  EXPECT_GT(active, 20);
  EXPECT_GT(checked - active, 20);
}

}  // namespace
