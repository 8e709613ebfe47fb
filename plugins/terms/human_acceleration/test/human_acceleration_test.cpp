// Unit tests of the `human_acceleration` / `human_acceleration_start` terms: CoHAN defaults, the two
// signatures, the variant rule, hand-computed interior and start penalties (the start velocity turned
// from the map frame into the first knot's frame), the same rows as the robot `acceleration` term for
// the same limits, the analytic Jacobian against central differences, degenerate knots.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include "acceleration_term.hpp"
#include "human_acceleration_term.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"
#include "testing/term_harness.hpp"

namespace {

using hanav::Knot;
using hanav::plugins::HumanAccelerationTerm;
using hanav::testing::evaluate;
using hanav::testing::TermWindow;
using Part = hanav::plugins::terms::AccelerationPart;

constexpr double kEpsilon = 0.1;

std::unique_ptr<HumanAccelerationTerm> make(Part part) {
  if (part == Part::kStart) return std::make_unique<hanav::plugins::HumanAccelerationStartTerm>();
  return std::make_unique<hanav::plugins::HumanAccelerationInteriorTerm>();
}

// Human band 0 starts at heading `start_heading` with map-frame start velocity `start`.
struct Fixture {
  Fixture(Part part, std::initializer_list<hanav::testing::ParamOverride> overrides = {}, hanav::Twist2D start = {},
          double start_heading = 0.0)
      : term(make(part)) {
    const hanav::Status s =
        term->configure(hanav::testing::params_from_schema(HumanAccelerationTerm::schema(), overrides), host);
    EXPECT_TRUE(s) << s.message();
    band = {{0, 0, start_heading, 0.5}, {0.5, 0, start_heading, 0.5}, {1.0, 0, start_heading, 0}};
    humans[0].band = band;
    humans[0].start_velocity = start;
    hanav::TermCycle cycle;
    cycle.penalty_epsilon = kEpsilon;
    cycle.banded_humans = humans;
    EXPECT_TRUE(term->prepare(cycle));
  }
  hanav::testing::Evaluation at(std::vector<Knot> knots, bool with_jacobian = false) const {
    const TermWindow w{.human = std::move(knots), .first_index = 0};
    hanav::TermInput in = w.input();
    in.human_index = 0;
    return evaluate(*term, in, with_jacobian);
  }
  hanav::testing::FakeHost host;
  std::vector<Knot> band;
  std::vector<hanav::BandedHuman> humans = std::vector<hanav::BandedHuman>(1);
  std::unique_ptr<HumanAccelerationTerm> term;
};

TEST(HumanAccelerationTerm, SchemaDefaultsAreCohanValues) {
  const hanav::ParamSchema schema = HumanAccelerationTerm::schema();
  const auto real = [&](const char* key) { return std::get<double>(*schema.find(key)->default_value); };
  EXPECT_EQ(real("human_acc_lim_x"), 0.6);
  EXPECT_EQ(real("human_acc_lim_y"), 0.3);
  EXPECT_EQ(real("human_acc_lim_theta"), 0.8);
  EXPECT_EQ(real("max_human_vel_y"), 0.4);
  EXPECT_EQ(real("weight_x"), 2.0);
  EXPECT_EQ(real("weight_y"), 2.0);
  EXPECT_EQ(real("weight_theta"), 2.0);
}

TEST(HumanAccelerationTerm, TwoPartsTwoSignaturesAndTheVariantRule) {
  const Fixture interior(Part::kInterior);
  const Fixture start(Part::kStart);
  EXPECT_EQ(interior.term->signature().bands, hanav::TermBands::kHuman);
  EXPECT_EQ(interior.term->signature().window, 3);
  EXPECT_EQ(interior.term->signature().placement, hanav::TermPlacement::kEveryWindow);
  EXPECT_EQ(start.term->signature().window, 2);
  EXPECT_EQ(start.term->signature().placement, hanav::TermPlacement::kStart);
  EXPECT_EQ(start.term->signature().bands, hanav::TermBands::kHuman);
  // CoHAN values are holonomic (max_human_vel_y 0.4, human_acc_lim_y 0.3); either at 0 is not.
  EXPECT_EQ(interior.term->variant(), HumanAccelerationTerm::Variant::kHolonomic);
  EXPECT_EQ(interior.term->signature().residuals, 3);
  EXPECT_EQ(interior.term->signature().constraint_rows, 6);
  EXPECT_EQ(Fixture(Part::kInterior, {{"max_human_vel_y", 0.0}}).term->variant(),
            HumanAccelerationTerm::Variant::kDiffDrive);
  EXPECT_EQ(Fixture(Part::kInterior, {{"human_acc_lim_y", 0.0}}).term->variant(),
            HumanAccelerationTerm::Variant::kDiffDrive);
  EXPECT_EQ(Fixture(Part::kStart, {{"variant", std::string("diff_drive")}}).term->signature().residuals, 2);
}

TEST(HumanAccelerationTerm, InteriorSpeedingUp) {
  const Fixture f(Part::kInterior, {{"variant", std::string("diff_drive")}});
  // 0.5 m then 1.5 m, 1 s each: v1 = 0.5 σ(50), v2 = 1.5 σ(150), a = 2 (v2 − v1) / 2.
  const auto e = f.at({{0, 0, 0, 1.0}, {0.5, 0, 0, 1.0}, {2.0, 0, 0, 0}});
  ASSERT_TRUE(e.ok);
  const double a = 1.5 * 150.0 / 151.0 - 0.5 * 50.0 / 51.0;
  EXPECT_NEAR(e.residuals[0], std::sqrt(2.0) * (a - 0.5), 1e-12);  // acc_lim_x 0.6 − ε
  EXPECT_EQ(e.residuals[1], 0.0);
}

TEST(HumanAccelerationTerm, StartVelocityIsTurnedIntoTheFirstKnotsFrame) {
  // Map frame: the human walks +y at 0.8 m/s, heading +y. In its frame that is 0.8 m/s forward.
  const Fixture f(Part::kStart, {{"variant", std::string("diff_drive")}}, {0.0, 0.8, 0.0}, std::numbers::pi / 2);
  EXPECT_NEAR(f.term->start_velocity(0).vx, 0.8, 1e-12);
  EXPECT_NEAR(f.term->start_velocity(0).vy, 0.0, 1e-12);
  EXPECT_EQ(f.term->start_velocity(1).vx, 0.0);  // unknown band
  // Keeping 0.8 m/s (0.4 m in 0.5 s, σ(40) ≈ 1): a ≈ 0, no penalty; read as map vx = 0 it would be 1.56 m/s².
  const double h = std::numbers::pi / 2;
  const auto keep = f.at({{0, 0, h, 0.5}, {0, 0.4, h, 0}});
  EXPECT_EQ(keep.residuals[0], 0.0);
  // Stopping: v2 = 0, a = (0 − 0.8) / 0.5 = −1.6: r0 = √2 (1.6 − 0.5).
  const auto stop = f.at({{0, 0, h, 0.5}, {0, 0, h, 0}});
  EXPECT_NEAR(stop.residuals[0], std::sqrt(2.0) * (1.6 - 0.5), 1e-12);
}

TEST(HumanAccelerationTerm, HolonomicStartUsesTheSidewaysComponent) {
  // Heading 0, map velocity (0, 0.5): body vy = 0.5. Sidestepping 0.25 m in 0.5 s keeps it.
  const Fixture f(Part::kStart, {}, {0.0, 0.5, 0.0}, 0.0);
  const auto keep = f.at({{0, 0, 0, 0.5}, {0, 0.25, 0, 0}});
  EXPECT_NEAR(keep.residuals[1], 0.0, 1e-12);
  // Standing still: a_y = −0.5 / 0.5 = −1: r1 = √2 (1 − (0.3 − ε)).
  const auto stop = f.at({{0, 0, 0, 0.5}, {0, 0, 0, 0}});
  EXPECT_NEAR(stop.residuals[1], std::sqrt(2.0) * (1.0 - 0.2), 1e-12);
}

TEST(HumanAccelerationTerm, SameRowsAsTheRobotTermForTheSameLimits) {
  for (const bool holonomic : {false, true}) {
    const std::string variant = holonomic ? "holonomic" : "diff_drive";
    const Fixture human(Part::kInterior, {{"variant", variant}, {"weight_theta", 3.0}});
    hanav::testing::FakeHost host;
    host.robot_limits.acc_lim_x = 0.6;
    host.robot_limits.acc_lim_y = 0.3;
    host.robot_limits.acc_lim_theta = 0.8;
    hanav::plugins::AccelerationInteriorTerm robot;
    ASSERT_TRUE(
        robot.configure(hanav::testing::params_from_schema(
                            hanav::plugins::AccelerationTerm::schema(),
                            {{"variant", variant}, {"weight_x", 2.0}, {"weight_y", 2.0}, {"weight_theta", 3.0}}),
                        host));
    hanav::TermCycle cycle;
    cycle.penalty_epsilon = kEpsilon;
    ASSERT_TRUE(robot.prepare(cycle));
    hanav::testing::RandomKnots random(31);
    for (int trial = 0; trial < 100; ++trial) {
      const std::vector<Knot> knots = random.chain(3, random.uniform(0.0, 0.8), random.uniform(-3.0, 3.0));
      const auto h = human.at(knots, true);
      const auto r = evaluate(robot, TermWindow{.robot = knots}.input(), true);
      for (std::size_t i = 0; i < r.residuals.size(); ++i) EXPECT_EQ(h.residuals[i], r.residuals[i]);
      for (std::size_t i = 0; i < r.jacobian.size(); ++i) EXPECT_EQ(h.jacobian[i], r.jacobian[i]);
    }
  }
}

TEST(HumanAccelerationTerm, AnalyticJacobianMatchesCentralDifferences) {
  hanav::testing::RandomKnots random(555);
  int active = 0;
  for (const Part part : {Part::kInterior, Part::kStart}) {
    for (const char* variant : {"diff_drive", "holonomic"}) {
      const Fixture f(part, {{"variant", std::string(variant)}}, {0.4, -0.2, 0.3}, 0.7);
      const int window = f.term->signature().window;
      for (int trial = 0; trial < 150; ++trial) {
        const std::vector<Knot> knots = random.chain(window, random.uniform(0.0, 0.6), random.uniform(-3.0, 3.0));
        const TermWindow w{.human = knots, .first_index = 0};
        hanav::TermInput in = w.input();
        in.human_index = 0;
        const hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(*f.term, in);
        ASSERT_TRUE(c.evaluated);
        EXPECT_LT(c.max_abs_error, 1e-6) << variant << " trial " << trial << ": " << c.describe();
        for (const double r : evaluate(*f.term, in).residuals) active += r != 0.0 ? 1 : 0;
        std::vector<double> g(static_cast<std::size_t>(f.term->signature().constraint_rows));
        EXPECT_TRUE(f.term->evaluate_constraints(in, g, nullptr));
      }
    }
  }
  EXPECT_GT(active, 400);
}

TEST(HumanAccelerationTerm, DegenerateKnotsGiveFiniteOutput) {
  for (const Part part : {Part::kInterior, Part::kStart}) {
    for (const char* variant : {"diff_drive", "holonomic"}) {
      const Fixture f(part, {{"variant", std::string(variant)}, {"exact_arc_length", true}}, {0.5, 0.1, 0.2});
      const int window = f.term->signature().window;
      for (const double dt : {0.0, 0.4}) {
        std::vector<Knot> knots(static_cast<std::size_t>(window), Knot{1.0, 2.0, 0.3, dt});
        knots.back().dt = 0.0;
        const auto e = f.at(knots, true);
        EXPECT_TRUE(e.ok);
        EXPECT_TRUE(e.all_finite());
      }
      const double nan = std::numeric_limits<double>::quiet_NaN();
      std::vector<Knot> bad(static_cast<std::size_t>(window), Knot{0, 0, 0, 0.5});
      bad[1].x = nan;
      EXPECT_FALSE(f.at(bad).ok);
    }
  }
}

}  // namespace
