// Plugins built against the frozen ABI 1.1 headers (tests/fixtures/abi_1_1) load into the current
// host and run: a joint robot-and-human problem bound by the current BandProblem hands the 1.1 term
// the fields 1.1 defined, at the places 1.1 put them (abi.hpp's version rule).
#include <gtest/gtest.h>

#include <filesystem>

#include "framework/optim/band_problem.hpp"
#include "framework/plugin_host/plugin_registry.hpp"
#include "hanav/abi.hpp"

namespace hf = hanav::framework;
namespace opt = hanav::framework::optim;

namespace {

const std::filesystem::path kFrozen =
    std::filesystem::path(HANAV_FIXTURE_PLUGIN_DIR) / "abi_1_1" / "libfixture_abi_1_1.so";

TEST(AbiCompatibility, APluginBuiltAgainstTheFrozen11HeadersLoads) {
  hf::PluginRegistry registry;
  const hanav::Status loaded = registry.load_library(kFrozen);
  ASSERT_TRUE(loaded) << loaded.message();
  const hf::RegisteredPlugin* entry = registry.find(hanav::PluginKind::kTerm, "frozen_1_1_pair");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->descriptor.version, "1.1.0");
  EXPECT_GE(hanav::kAbiMinor, 1u);  // the host is 1.1 or a later minor of major 1
  EXPECT_EQ(hanav::kAbiMajor, 1u);
}

TEST(AbiCompatibility, AFrozen11TermRunsOnAJointProblemOfTheCurrentHost) {
  hf::PluginRegistry registry;
  ASSERT_TRUE(registry.load_library(kFrozen));
  hf::PluginPtr<hanav::Term> term;
  ASSERT_TRUE(registry.create<hanav::Term>("frozen_1_1_pair", term));
  struct NoHost final : hanav::PluginHost {
    void log(hanav::LogLevel, std::string_view) override {}
    const hanav::RobotLimits& robot() const override { return limits; }
    std::string_view instance_name() const override { return "frozen"; }
    hanav::RobotLimits limits;
  } host;
  ASSERT_TRUE(term->configure(hanav::Params{}, host));

  opt::Band robot, human_a, human_b;
  for (int i = 0; i < 5; ++i) {
    robot.push_back({0.3 * i, 0.0, 0.0, i < 4 ? 0.25 : 0.0});
    human_a.push_back({0.3 * i, 3.0, 0.0, i < 4 ? 0.25 : 0.0});
    human_b.push_back({0.3 * i, -4.0, 0.0, i < 4 ? 0.25 : 0.0});
  }
  opt::HumanBand bands[] = {{&human_a, 21, 0.3}, {&human_b, 22, 0.3}};
  const hanav::BandedHuman banded[] = {{21, 0.3, human_a, nullptr, {}, 0.9, hanav::HumanState::kMoving},
                                       {22, 0.3, human_b, nullptr, {}, 1.4, hanav::HumanState::kMoving}};
  hanav::TermCycle cycle;
  cycle.robot_band = robot;
  cycle.banded_humans = banded;
  cycle.mode = hanav::PlanningMode::kDualBand;
  ASSERT_TRUE(term->prepare(cycle));
  const opt::BoundTerm bound[] = {{term.get(), 1.0, false, "frozen"}};
  opt::BandProblem problem;
  problem.build(robot, bands, bound);
  ASSERT_EQ(problem.num_bound_windows(), 8);  // knots 0..3 (the goals are fixed) x 2 humans
  std::vector<double> r(static_cast<std::size_t>(problem.num_residuals()));
  ASSERT_TRUE(problem.residuals(r));
  for (int b = 0; b < problem.num_blocks(); ++b) {
    const hanav::ResidualBlock block = problem.block(b);
    const double* w = r.data() + block.residual_offset;
    const bool first = b < 4;  // windows human by human, knot by knot
    EXPECT_EQ(w[1], first ? 0.9 : 1.4) << "block " << b << ": nominal speed of the window's human";
    EXPECT_DOUBLE_EQ(w[0], first ? 3.0 : 4.0) << "block " << b;
    EXPECT_EQ(w[2], 5.0);
    EXPECT_NEAR(w[3], 0.25 * (b % 4), 1e-12) << "block " << b;
    EXPECT_EQ(w[4], 1.0);
  }
}

}  // namespace
