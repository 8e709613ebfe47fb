// Every solver backend drives the robot in closed loop (issue #15, CI): `hanav run` of open_space and
// narrow_passage with teb_baseline and only the solver swapped must hold the scenarios' expectations
// (success, no contact, the distance kept, the human reaching its goal); `hanav eval --variant`
// labels rows pipeline/variant and records the overrides; `--jobs 2` with ipopt (not thread-safe)
// completes and gives the metrics of `--jobs 1`; bad variants are refused before anything runs.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "../unit/cli_support.hpp"

namespace fs = std::filesystem;
using hanav::testing::run_hanav;

namespace {

const std::string kSource = HANAV_SOURCE_DIR;
const std::string kSolverKey = "nodes.local_planner.solver.plugin";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("solver_scenarios_" + name);
  fs::remove_all(p);
  return p;
}

class SolverScenario : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(SolverScenario, HoldsTheScenarioExpectations) {
  const auto& [solver, scenario] = GetParam();
  const auto r = run_hanav("run " + kSource + "/configs/scenarios/" + scenario + ".yaml --set pipeline." + kSolverKey + "=" +
                           solver + " --out " + scratch(solver + "_" + scenario).string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("expect success              holds"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("expect collisions           holds"), std::string::npos) << r.out;
}

INSTANTIATE_TEST_SUITE_P(TebBaseline, SolverScenario,
                         ::testing::Combine(::testing::Values("lm", "ceres", "ipopt"),
                                            ::testing::Values("open_space", "narrow_passage")),
                         [](const auto& param) { return std::get<0>(param.param) + "_" + std::get<1>(param.param); });

// The simulated metrics of a summary.json record (the wall-clock cycle columns differ run to run).
nlohmann::json simulated(nlohmann::json record) {
  for (const char* key : {"cycle_ms_median", "cycle_ms_p95", "cycle_ms_p99", "cycle_ms_max"}) record.erase(key);
  return record;
}

TEST(EvalVariants, LabelRowsAndGiveTheSameMetricsOnOneOrTwoThreads) {
  const std::string args = "eval " + kSource + "/configs/scenarios/open_space.yaml --repetitions 2 --variant lm:" + kSolverKey +
                           "=lm --variant ipopt:pipeline." + kSolverKey + "=ipopt --json";
  const fs::path one = scratch("jobs1"), two = scratch("jobs2");
  const auto a = run_hanav(args + " --jobs 1 --out " + one.string() + " 2>/dev/null");
  const auto b = run_hanav(args + " --jobs 2 --out " + two.string() + " 2>/dev/null");
  ASSERT_EQ(a.exit_code, 0) << a.out;
  ASSERT_EQ(b.exit_code, 0) << b.out;
  const nlohmann::json ra = nlohmann::json::parse(a.out), rb = nlohmann::json::parse(b.out);
  ASSERT_EQ(ra.size(), 2u);
  EXPECT_EQ(ra[0]["pipeline"], "teb_baseline/lm");
  EXPECT_EQ(ra[1]["pipeline"], "teb_baseline/ipopt");
  EXPECT_EQ(ra[1]["overrides"], nlohmann::json::array({kSolverKey + "=ipopt"}));
  ASSERT_EQ(rb.size(), 2u);
  for (std::size_t i = 0; i < ra.size(); ++i) EXPECT_EQ(simulated(ra[i]), simulated(rb[i])) << i;
  EXPECT_TRUE(fs::exists(two / "runs/open_space/teb_baseline/ipopt/seed_2/steps.csv"));
}

TEST(EvalVariants, BadVariantsAreRefusedBeforeAnythingRuns) {
  const std::string eval = "eval " + kSource + "/configs/scenarios/open_space.yaml --repetitions 1 ";
  const fs::path out = scratch("bad");
  struct Case {
    std::string variants;
    std::string message;
  };
  for (const Case& c : {Case{"--variant a:" + kSolverKey + "=no_such_solver", "--variant a " + kSolverKey + "=no_such_solver"},
                        Case{"--variant a:" + kSolverKey + "=no_such_solver", "no solver plugin named 'no_such_solver'"},
                        Case{"--variant a:nodes.local_planner.params.no_such_key=1", "unknown parameter 'no_such_key'"},
                        Case{"--variant a:" + kSolverKey + "=lm --variant a:" + kSolverKey + "=ceres", "two variants are named 'a'"},
                        Case{"--variant a/b:" + kSolverKey + "=lm", "variant name 'a/b'"},
                        Case{"--variant nameonly", "expected NAME:KEY=VALUE"}}) {
    const auto r = run_hanav(eval + c.variants + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << c.variants << "\n" << r.out;
    EXPECT_NE(r.out.find(c.message), std::string::npos) << c.variants << "\n" << r.out;
    EXPECT_FALSE(fs::exists(out)) << c.variants;
  }
}

}  // namespace
