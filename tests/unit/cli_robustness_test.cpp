// Issue #12's defects, each as a user met it, run through the `hanav` binary: no crash (a signal
// would give exit code -1 here), a located error instead, and the work bounded.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_support.hpp"

namespace fs = std::filesystem;

namespace {

using hanav::testing::run_hanav;
const std::string kSource = HANAV_SOURCE_DIR;
const std::string kOpenSpace = kSource + "/configs/scenarios/open_space.yaml";

fs::path folder(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("cli_robust_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// A small scenario on an empty floor; `run` and `world` are spliced in.
std::string scenario(const std::string& world_extra, const std::string& run_extra, const std::string& goal = "[8.0, 2.0, 0.0]") {
  return "hanav_scenario: 1\nname: robust\nworld:\n  geometry:\n    bounds: [[0, 0], [10, 4]]\n    resolution: 0.05\n" +
         world_extra + "robot:\n  profile: pr2\n  start: [1.0, 2.0, 0.0]\n  goal: " + goal +
         "\nrun:\n  pipeline: " + kSource + "/configs/pipelines/teb_baseline.yaml\n" + run_extra;
}

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(Robustness, ADirectoryWhereAYamlFileIsExpectedIsALocatedError) {
  const fs::path dir = folder("dir");
  for (const std::string& args :
       {"validate " + dir.string(), "run " + dir.string(), "run " + kOpenSpace + " --pipeline " + dir.string(),
        "plan " + dir.string() + " --start 1 1 0 --goal 2 2 0", "eval " + dir.string() + " --out " + (dir / "out").string()}) {
    const auto r = run_hanav(args);
    EXPECT_GT(r.exit_code, 0) << args << "\n" << r.out;
    EXPECT_NE(r.exit_code, 134) << "aborted: " << args;
    EXPECT_NE(r.out.find("is a directory"), std::string::npos) << args << "\n" << r.out;
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "runs")) << "no half-written evaluation";
}

TEST(Robustness, AnEmptyFileSaysItIsEmpty) {
  const fs::path dir = folder("empty");
  const fs::path empty = write(dir, "empty.yaml", "");
  const auto r = run_hanav("validate " + empty.string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("the file is empty"), std::string::npos) << r.out;
}

TEST(Robustness, RunLengthsAreBoundedAtValidation) {
  const fs::path dir = folder("lengths");
  struct Case {
    std::string run;
    std::string key;
  };
  for (const Case& c : {Case{"  sim_dt: 1.0e-7\n", "run.sim_dt"}, Case{"  timeout: 1.0e20\n", "run.timeout"},
                        Case{"  sim_dt: 0.001\n  timeout: 500000\n", "run.timeout"}}) {
    const fs::path file = write(dir, "s.yaml", scenario("", c.run));
    const auto r = run_hanav("validate " + file.string());
    EXPECT_EQ(r.exit_code, 1) << c.run << r.out;
    EXPECT_NE(r.out.find(c.key), std::string::npos) << c.run << r.out;
    EXPECT_NE(r.out.find("s.yaml:"), std::string::npos) << "located: " << r.out;
  }
  // Just inside the limits: valid.
  const fs::path ok = write(dir, "ok.yaml", scenario("", "  sim_dt: 0.001\n  timeout: 2000\n"));
  const auto r = run_hanav("validate " + ok.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
}

TEST(Robustness, HugeCoordinatesAreRefusedWithTheirKey) {
  const fs::path dir = folder("coords");
  for (const char* world : {"    circles:\n      - {center: [1.0e300, 2.0], radius: 0.3}\n",
                                   "    walls:\n      - {from: [0, 1.0], to: [1.0e12, 1.0], thickness: 0.1}\n",
                                   "    boxes:\n      - {center: [5, 2], size: [1.0e300, 1.0], yaw: 0.0}\n"}) {
    const fs::path file = write(dir, "s.yaml", scenario(world, ""));
    const auto r = run_hanav("validate " + file.string());
    EXPECT_EQ(r.exit_code, 1) << world << r.out;
    EXPECT_NE(r.out.find("world.geometry."), std::string::npos) << world << r.out;
  }
}

TEST(Robustness, SeedsOutOfRangeAreRefusedInOurWords) {
  for (const char* seed : {"18446744073709551616", "-1", "1e3", "abc"}) {
    const auto r = run_hanav("run " + kOpenSpace + " --seed " + seed);
    EXPECT_EQ(r.exit_code, 2) << seed << "\n" << r.out;
    EXPECT_NE(r.out.find("--seed: must be a whole number from 0 to 9223372036854775807"), std::string::npos) << r.out;
    EXPECT_LT(r.out.size(), 400u) << "no 309-digit bound: " << r.out;
  }
}

TEST(Robustness, AnUnreachableGoalIsReportedAsNoPath) {
  const fs::path dir = folder("no_path");
  // A wall across the whole floor between the start and the goal.
  const fs::path file = write(dir, "s.yaml",
                              scenario("    walls:\n      - {from: [5, 0], to: [5, 4], thickness: 0.2}\n",
                                       "  timeout: 3.0\nexpect:\n  success: true\n"));
  const auto r = run_hanav("run " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("no path to the goal"), std::string::npos) << r.out;
  std::ifstream events(dir / "out" / "events.csv");
  const std::string text((std::istreambuf_iterator<char>(events)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("no_solution"), std::string::npos) << text;
  EXPECT_NE(text.find("no path"), std::string::npos) << text;
}

}  // namespace
