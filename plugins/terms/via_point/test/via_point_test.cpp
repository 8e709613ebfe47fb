// Unit tests of the `via_point` term: TEB's association (nearest knot, skipping the start, clamping
// before the goal, the ordered search), one via point per knot (the nearest), the residual and its
// analytic Jacobian, and degenerate input.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"
#include "via_point_term.hpp"

namespace {

using hanav::Knot;
using hanav::Pose2D;
using hanav::plugins::ViaPointTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;

// Knots every 0.5 m along +x: x = 0, 0.5, ..., 2.5 (indices 0..5).
std::vector<Knot> straight_band(int count = 6) {
  std::vector<Knot> band;
  for (int i = 0; i < count; ++i) band.push_back({0.5 * i, 0.0, 0.0, i + 1 < count ? 0.5 : 0.0});
  return band;
}

struct Fixture {
  explicit Fixture(bool ordered = false) {
    EXPECT_TRUE(term.configure(
        hanav::testing::params_from_schema(ViaPointTerm::schema(), {{"via_points_ordered", ordered}}), host));
  }
  void prepare(std::vector<Pose2D> points, std::vector<Knot> knots = straight_band()) {
    via = std::move(points);
    band = std::move(knots);
    hanav::TermCycle cycle;
    cycle.via_points = via;
    cycle.robot_band = band;
    ASSERT_TRUE(term.prepare(cycle));
  }
  hanav::testing::Evaluation at(int index, Knot knot, bool with_jacobian = false) const {
    const TermWindow w{.robot = {knot}, .first_index = index, .band_size = static_cast<int>(band.size())};
    return evaluate(term, w.input(), with_jacobian);
  }
  // Which knots have a via point, and where.
  [[nodiscard]] std::vector<int> attached_knots() const {
    std::vector<int> out;
    for (int k = 0; k < static_cast<int>(band.size()); ++k)
      if (term.via_point_at(k)) out.push_back(k);
    return out;
  }
  hanav::testing::FakeHost host;
  ViaPointTerm term;
  std::vector<Pose2D> via;
  std::vector<Knot> band;
};

TEST(ViaPointTerm, Signature) {
  const Fixture f;
  EXPECT_EQ(f.term.signature().window, 1);
  EXPECT_EQ(f.term.signature().residuals, 1);
  EXPECT_EQ(f.term.signature().placement, hanav::TermPlacement::kInterior);
  EXPECT_TRUE(f.term.signature().analytic_jacobian);
  EXPECT_FALSE(std::get<bool>(*ViaPointTerm::schema().find("via_points_ordered")->default_value));
}

TEST(ViaPointTerm, AttachesTheNearestKnotAndPullsItThrough) {
  Fixture f;
  f.prepare({{1.1, 0.3, 0.0}});
  EXPECT_EQ(f.attached_knots(), (std::vector<int>{2}));
  const auto e = f.at(2, {1.0, 0.0, 0.5, 0.5}, true);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.residuals[0], std::hypot(0.1, 0.3), 1e-12);
  EXPECT_NEAR(e.jacobian_at(0, 0), -0.1 / std::hypot(0.1, 0.3), 1e-12);
  EXPECT_NEAR(e.jacobian_at(0, 1), -0.3 / std::hypot(0.1, 0.3), 1e-12);
  EXPECT_EQ(e.jacobian_at(0, 2), 0.0);
  EXPECT_EQ(f.at(2, {1.1, 0.3, 0.0, 0.5}).residuals[0], 0.0);  // on the via point
  for (const int k : {1, 3, 4}) EXPECT_EQ(f.at(k, f.band[static_cast<std::size_t>(k)]).residuals[0], 0.0);
}

TEST(ViaPointTerm, SkipsTheStartAndClampsBeforeTheGoal) {
  Fixture f;
  f.prepare({{-0.3, 0.0, 0.0}, {3.0, 0.1, 0.0}});
  EXPECT_EQ(f.attached_knots(), (std::vector<int>{4}));  // the first is skipped, the second moves to n-2
  EXPECT_NEAR(f.term.via_point_at(4)->x, 3.0, 1e-15);
  Fixture ordered(true);
  ordered.prepare({{-0.3, 0.0, 0.0}, {3.0, 0.1, 0.0}});
  EXPECT_EQ(ordered.attached_knots(), (std::vector<int>{1, 4}));  // ordered: the first goes to knot 1
}

TEST(ViaPointTerm, OneViaPointPerKnotTheNearest) {
  Fixture f;
  f.prepare({{1.1, 0.3, 0.0}, {0.95, 0.05, 0.0}});
  EXPECT_EQ(f.attached_knots(), (std::vector<int>{2}));
  EXPECT_NEAR(f.term.via_point_at(2)->x, 0.95, 1e-15);
}

TEST(ViaPointTerm, OrderedSearchStartsTwoKnotsAfterThePrevious) {
  Fixture unordered;
  unordered.prepare({{0.5, 0.1, 0.0}, {0.6, 0.1, 0.0}});
  EXPECT_EQ(unordered.attached_knots(), (std::vector<int>{1}));  // both nearest to knot 1; the nearer stays
  EXPECT_NEAR(unordered.term.via_point_at(1)->x, 0.5, 1e-15);
  Fixture ordered(true);
  ordered.prepare({{0.5, 0.1, 0.0}, {0.6, 0.1, 0.0}});
  EXPECT_EQ(ordered.attached_knots(), (std::vector<int>{1, 3}));
  // Past the band's end the search stays before the goal.
  Fixture past(true);
  past.prepare({{2.0, 0.0, 0.0}, {0.5, 0.0, 0.0}});
  EXPECT_EQ(past.attached_knots(), (std::vector<int>{4}));
  EXPECT_NEAR(past.term.via_point_at(4)->x, 2.0, 1e-15);
}

TEST(ViaPointTerm, ShortBandsAndNoViaPoints) {
  Fixture f;
  f.prepare({{0.5, 0.0, 0.0}}, straight_band(2));
  EXPECT_TRUE(f.attached_knots().empty());
  f.prepare({});
  EXPECT_TRUE(f.attached_knots().empty());
  EXPECT_EQ(f.at(2, {7.0, 7.0, 0.0, 0.5}).residuals[0], 0.0);
  EXPECT_EQ(f.at(17, {7.0, 7.0, 0.0, 0.5}).residuals[0], 0.0);  // beyond what prepare saw
}

TEST(ViaPointTerm, AnalyticJacobianMatchesCentralDifferences) {
  Fixture f;
  f.prepare({{0.6, 0.4, 0.0}, {1.4, -0.3, 0.0}, {2.1, 0.2, 0.0}});
  ASSERT_EQ(f.attached_knots(), (std::vector<int>{1, 3, 4}));
  hanav::testing::RandomKnots random(8);
  for (int trial = 0; trial < 150; ++trial) {
    const int index = std::vector<int>{1, 3, 4}[static_cast<std::size_t>(trial % 3)];
    const Knot& k = f.band[static_cast<std::size_t>(index)];
    const TermWindow w{.robot = {random.knot(k.x, k.y)}, .first_index = index, .band_size = 6};
    const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(f.term, w.input());
    ASSERT_TRUE(c.evaluated);
    EXPECT_LT(c.max_abs_error, 1e-6) << c.describe();
  }
}

TEST(ViaPointTerm, DegenerateInput) {
  Fixture f;
  f.prepare({{1.0, 0.0, 0.0}}, std::vector<Knot>(6, Knot{1.0, 0.0, 0.0, 0.0}));  // coincident knots
  const auto e = f.at(1, {1.0, 0.0, 0.0, 0.0}, true);                            // on the via point
  EXPECT_TRUE(e.ok);
  EXPECT_TRUE(e.all_finite());
  EXPECT_EQ(e.residuals[0], 0.0);
  EXPECT_FALSE(f.at(1, {std::nan(""), 0.0, 0.0, 0.0}).ok);
}

}  // namespace
