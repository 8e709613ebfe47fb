// Issue #12's defects, each as a user met it, run through the `hanav` binary: no crash (a signal
// would give exit code -1 here), a located error instead, and the work bounded; and plugins that
// throw in hot calls (fault injection).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_support.hpp"

namespace fs = std::filesystem;

namespace {

using hanav::testing::run_hanav;
const std::string kSource = HANAV_SOURCE_DIR;
const std::string kOpenSpace = kSource + "/configs/scenarios/open_space.yaml";
const std::string kCohan = kSource + "/configs/pipelines/cohan.yaml";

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

TEST(Robustness, MoreHumansThanTheLimitAreRefusedAtValidation) {
  const fs::path dir = folder("humans");
  const std::string humans =
      "humans:\n  - {id: 1, model: social_force, start: [5.0, 1.0, 0.0], goal: [5.0, 3.0, 0.0]}\n"
      "crowd:\n  count: 1000\n  model: social_force\n  region: [[0.5, 0.5], [9.5, 3.5]]\n";
  const fs::path file = write(dir, "s.yaml", scenario("", "") + humans);
  const auto r = run_hanav("validate " + file.string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("1 listed and 1000 crowd humans: at most 1000 simulated humans in all"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("s.yaml:"), std::string::npos) << "located: " << r.out;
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

TEST(Robustness, CommandLineNumbersAreCheckedInOurWords) {
  struct Case {
    std::string args;
    std::string says;
  };
  for (const Case& c : {Case{"eval x.yaml --repetitions 1e9", "--repetitions: must be a whole number from 1 to 100000, got '1e9'"},
                        Case{"eval x.yaml --jobs abc", "--jobs: must be a whole number from 1 to 256, got 'abc'"},
                        Case{"live x.yaml --duration 1e400", "--duration: must be a number from 0 to 1e+07, got '1e400'"},
                        Case{"live x.yaml --goal 1 2 abc", "--goal: must be a number, got 'abc'"},
                        Case{"plan x.yaml --start 1 2 nan --goal 1 2 3", "--start: must be a number, got 'nan'"},
                        Case{"soak x.yaml --every 0", "--every: must be a number from 0.1 to 86400, got '0'"}}) {
    const auto r = run_hanav(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << c.args << "\n" << r.out;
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

TEST(Robustness, ABlockMadeBySetIsLocatedAtTheSetArgument) {
  // `--set nodes.foo.bar=1` makes a node `foo` the file does not have; its errors name the override.
  const auto r = run_hanav("validate " + kSource + "/configs/pipelines/cohan.yaml --set nodes.foo.bar=1");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("--set nodes.foo.bar=1 (applied to " + kSource + "/configs/pipelines/cohan.yaml, which made 'nodes.foo'): "
                       "error: node 'foo' needs `kind:`"),
            std::string::npos)
      << r.out;
  // A missing child of such a block (its key is the child's) names the override too.
  const auto m = run_hanav("validate " + kSource + "/configs/pipelines/cohan.yaml --set nodes.foo.kind=sink");
  EXPECT_EQ(m.exit_code, 1) << m.out;
  EXPECT_NE(m.out.find("--set nodes.foo.kind=sink (applied to "), std::string::npos) << m.out;
  EXPECT_EQ(m.out.find("cohan.yaml: error"), std::string::npos) << "no error without a place: " << m.out;
}

using hanav::testing::read_text;

// The last row of steps.csv: t,x,y,theta,vx,vy,omega,cmd_vx,cmd_vy,cmd_omega,mode.
std::string last_step(const fs::path& out) {
  const std::string text = read_text(out / "steps.csv");
  const auto end = text.find_last_not_of('\n');
  return text.substr(text.rfind('\n', end) + 1, end - text.rfind('\n', end));
}

// Fault injection (issue #12): a plugin that fails in a hot call - a layer's update, a term's
// evaluate, a solver's solve and a predictor's predict (a throw or NaN), a sink's consume, a human
// model's step (tests/fixtures/plugins/faulty_plugin.cpp) - gives a status naming it, in the run's
// events; the planner's faults give a zero command and the run goes on; a sink's leaves the command
// alone; a human model's ends the run cleanly.
struct Fault {
  std::string set;
  std::string pipeline;  // empty: the scenario's
  std::string named;     // what the event says
  bool robot_stops;      // the commands after it are zero
  std::string ended;     // the end reason starts so
};

TEST(Robustness, APluginThatFailsInAHotCallIsNamedAndTheRunGoesOnOrEndsCleanly) {
  const std::string faulty = std::string(HANAV_FIXTURE_PLUGIN_DIR) + "/faulty";
  for (const Fault& f : {
           Fault{"pipeline.nodes.local_costmap.layers.1={plugin: faulty_layer, params: {throw_after: 30}}", "",
                 "plugin 'nodes.local_costmap.layers.1' threw an exception: update_costs exploded on purpose", true,
                 "timeout"},
           Fault{"pipeline.nodes.local_planner.terms.6={plugin: faulty_term, params: {throw_after: 100}}", "",
                 "band planner: term 'nodes.local_planner.terms.6' threw an exception: evaluate exploded on purpose", true,
                 "timeout"},
           Fault{"pipeline.nodes.local_planner.terms.6={plugin: faulty_term, params: {throw_after: 10, throw_in: signature}}", "",
                 "'nodes.local_planner.terms.6' threw an exception: signature exploded on purpose",
                 true, "timeout"},
           Fault{"pipeline.nodes.boom={kind: sink, plugin: faulty_sink, params: {throw_after: 5}}", "",
                 "sink boom: plugin 'boom' threw an exception: consume exploded on purpose", false, "goal_reached"},
           Fault{"humans.0={id: 1, model: faulty_human, start: [13.0, 6.4, 3.14159], goal: [2.0, 6.4, 3.14159], params: "
                 "{throw_after: 20}}",
                 "", "plugin 'faulty_human' threw an exception: step exploded on purpose", false, "simulator_fault"},
           Fault{"pipeline.nodes.local_planner.solver={plugin: faulty_solver, params: {throw_after: 20}}", "",
                 "band planner: plugin 'faulty_solver' threw an exception: solve exploded on purpose", true, "timeout"},
           Fault{"pipeline.nodes.local_planner.solver={plugin: faulty_solver, params: {throw_after: 20, fault: nan}}", "",
                 "band planner: solver 'faulty_solver' left NaN or infinity in the band", true, "timeout"},
           Fault{"pipeline.nodes.predictions.predictors.velocity={plugin: faulty_predictor, params: {throw_after: 20}}",
                 kCohan, "predictor 'velocity': plugin 'velocity' threw an exception: predict exploded on purpose", true,
                 "timeout"},
           Fault{"pipeline.nodes.predictions.predictors.velocity={plugin: faulty_predictor, params: {throw_after: 20, "
                 "fault: nan}}",
                 kCohan, "predictor 'velocity': the prediction of human 1 is not finite (NaN or infinity)", true, "timeout"},
       }) {
    const fs::path out = folder("fault");
    const std::string pipeline = f.pipeline.empty() ? "" : " --pipeline " + f.pipeline;
    const auto r = run_hanav("--plugin-path " + faulty + " run " + kOpenSpace + pipeline + " --set '" + f.set + "' --out " +
                             out.string());
    EXPECT_GE(r.exit_code, 0) << "crashed: " << f.set << "\n" << r.out;
    EXPECT_LE(r.exit_code, 1) << f.set << "\n" << r.out;
    const std::string events = read_text(out / "events.csv");
    EXPECT_NE(events.find(f.named), std::string::npos) << f.set << "\n" << events;
    EXPECT_NE(events.find(",end,," + f.ended), std::string::npos) << f.set << "\n" << events;
    if (f.robot_stops) {  // cmd_vx, cmd_vy, cmd_omega (columns 7-9) of the last step
      std::vector<std::string> cols;
      std::stringstream row(last_step(out));
      for (std::string c; std::getline(row, c, ',');) cols.push_back(c);
      ASSERT_EQ(cols.size(), 11u) << last_step(out);
      EXPECT_EQ(cols[7] + cols[8] + cols[9], "0.0000000.0000000.000000") << last_step(out);
    }
  }
}

// Clean exits (issue #12): a run stopped by SIGINT, SIGTERM or SIGHUP removes its scratch folder
// (the scenario's rasterised map, $TMPDIR/hanav-PID) and dies of the signal, as a shell expects.
TEST(Robustness, ASignalledRunRemovesItsScratchFolder) {
  const std::string faulty = std::string(HANAV_FIXTURE_PLUGIN_DIR) + "/faulty";
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    const fs::path tmp = folder("signal_" + std::to_string(sig));
    // Everything the child needs is built before fork.
    std::vector<std::string> args = {HANAV_BINARY, "--plugin-path", faulty, "run", kOpenSpace, "--set",
                                     "pipeline.nodes.slow={kind: sink, plugin: slow_sink, params: {sleep_ms: 50}}"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> env = {"TMPDIR=" + tmp.string()};
    for (char** e = environ; *e != nullptr; ++e)
      if (std::string(*e).rfind("TMPDIR=", 0) != 0) env.emplace_back(*e);
    std::vector<char*> envp;
    for (std::string& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    const int devnull = ::open("/dev/null", O_WRONLY);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::dup2(devnull, 1);
      ::dup2(devnull, 2);
      ::execve(argv[0], argv.data(), envp.data());
      ::_exit(127);
    }
    ::close(devnull);
    // $TMPDIR/hanav-PID-XXXXXX: the one folder there.
    const std::string prefix = "hanav-" + std::to_string(pid) + "-";
    fs::path scratch;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < end) {
      for (const auto& e : fs::directory_iterator(tmp))
        if (e.path().filename().string().rfind(prefix, 0) == 0) scratch = e.path();
      if (!scratch.empty() && fs::exists(scratch / "open_space_map.yaml")) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_FALSE(scratch.empty()) << "no " << prefix << "* folder in " << tmp;
    EXPECT_TRUE(fs::exists(scratch / "open_space_map.yaml")) << "the run wrote no map into " << scratch;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // in the episode loop (each cycle sleeps 50 ms)
    ::kill(pid, sig);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "signal " << sig << ", wait status " << status;
    EXPECT_FALSE(fs::exists(scratch)) << "signal " << sig << " left " << scratch;
  }
}

// The soak (issue #12) finds a leak (a sink that keeps 64 KiB of every cycle: about 19 MiB per
// 30 s at 10 Hz) and a run that ends before its duration (a human model that throws).
TEST(Robustness, TheSoakFindsALeakAndARunThatEndsEarly) {
  const std::string faulty = std::string(HANAV_FIXTURE_PLUGIN_DIR) + "/faulty";
  const auto leak = run_hanav("--plugin-path " + faulty + " soak " + kOpenSpace +
                              " --duration 120 --every 20 --warmup 40 --leg 30 --set 'pipeline.nodes.leak={kind: sink, plugin: "
                              "leaky_sink, params: {leak_kib: 64}}' 2>/dev/null");
  EXPECT_EQ(leak.exit_code, 1) << leak.out;
  EXPECT_NE(leak.out.find("FAILED: memory grew after the warm-up"), std::string::npos) << leak.out;
  EXPECT_NE(leak.out.find("| 120 |"), std::string::npos) << "a row per sample up to the end: " << leak.out;
  const auto fault = run_hanav("--plugin-path " + faulty + " soak " + kOpenSpace +
                               " --duration 120 --every 20 --warmup 40 --set 'humans.0={id: 1, model: faulty_human, start: "
                               "[13.0, 6.4, 3.14159], goal: [2.0, 6.4, 3.14159], params: {throw_after: 500}}' 2>/dev/null");
  EXPECT_EQ(fault.exit_code, 1) << fault.out;
  EXPECT_NE(fault.out.find("FAILED: the run ended before its duration"), std::string::npos) << fault.out;
  // Healthy and short: flat memory, exit 0.
  const auto ok = run_hanav("soak " + kOpenSpace + " --duration 120 --every 20 --warmup 40 --leg 30 2>/dev/null");
  EXPECT_EQ(ok.exit_code, 0) << ok.out;
  EXPECT_NE(ok.out.find("\nok\n"), std::string::npos) << ok.out;
}

// A planner overrun (issue #12): `hanav live` with a sink that takes 150 ms of a 100 ms period
// counts the missed deadlines, skips the missed periods rather than running them late, and still
// drives the simulated base to its goal and stops cleanly.
TEST(Robustness, PlannerOverrunsAreCountedAndTheLiveRunGoesOn) {
  const std::string faulty = std::string(HANAV_FIXTURE_PLUGIN_DIR) + "/faulty";
  const auto r = run_hanav("--plugin-path " + faulty + " live " + kCohan +
                           " --start 1.5 2.0 0 --goal 2.5 2.0 0 --stop-at-goal --duration 60 --json "
                           "--set 'nodes.slow={kind: sink, plugin: slow_sink, params: {sleep_ms: 150}}' 2>/dev/null");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("\"end\":\"goal reached\""), std::string::npos) << r.out;
  const std::size_t at = r.out.find("\"overruns\":");
  ASSERT_NE(at, std::string::npos) << r.out;
  const long overruns = std::strtol(r.out.c_str() + at + 11, nullptr, 10);
  const std::size_t c = r.out.find("\"cycles\":");
  ASSERT_NE(c, std::string::npos) << r.out;
  const long cycles = std::strtol(r.out.c_str() + c + 9, nullptr, 10);
  EXPECT_GT(cycles, 0) << r.out;
  EXPECT_GE(overruns, cycles) << "every 150 ms cycle misses its 100 ms deadline: " << r.out;
}

}  // namespace
