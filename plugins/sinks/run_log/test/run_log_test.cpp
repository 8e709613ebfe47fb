// Unit tests of the `run_log` sink: header, exact row contents, flushing, errors, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "run_log_sink.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

namespace fs = std::filesystem;
using hanav::CycleOutput;
using hanav::HumanTrack;
using hanav::Path;
using hanav::Status;
using hanav::plugins::RunLogSink;

const std::string kHeader =
    "time,robot_x,robot_y,robot_theta,robot_vx,robot_vy,robot_omega,cmd_vx,cmd_vy,cmd_omega,mode,status,humans,"
    "min_human_distance,global_path_length,global_path_points,solve_time_ms";

class RunLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hanav_run_log_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  [[nodiscard]] std::string file(const std::string& name) const { return (dir_ / name).string(); }
  static std::string read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  Status configure(RunLogSink& sink, const std::string& path, std::int64_t flush_every = 50) {
    return sink.configure(hanav::testing::params_from_schema(RunLogSink::schema(),
                                                             {{"path", path}, {"flush_every", flush_every}}),
                          host_);
  }

  // A cycle with two humans and a three-pose global path.
  CycleOutput busy_cycle() {
    humans_ = {HumanTrack{}, HumanTrack{}};
    humans_[0].id = 1;
    humans_[0].pose = {4.0, 6.0, 0.0};  // 5 m from the robot
    humans_[1].id = 2;
    humans_[1].pose = {1.0, 3.5, 0.0};  // 1.5 m
    path_ = {{1.0, 2.0, 0.0}, {4.0, 6.0, 0.0}, {4.0, 7.0, 0.0}};  // 5 + 1 m
    CycleOutput c;
    c.time = 1.5;
    c.robot.pose = {1.0, 2.0, 0.5};
    c.robot.velocity = {0.3, 0.0, 0.1};
    c.command = {0.25, 0.0, -0.05};
    c.mode = hanav::PlanningMode::kDualBand;
    c.global_path = &path_;
    c.humans = humans_;
    c.solve_time_ms = 12.345;
    return c;
  }
  static CycleOutput quiet_cycle() {
    CycleOutput c;
    c.time = 2.0;
    c.robot.pose = {-1.25, 0.0, -3.0};
    c.status = Status::no_solution("no path");
    return c;
  }

  static constexpr const char* kBusyRow =
      "1.500000,1.000000,2.000000,0.500000,0.300000,0.000000,0.100000,0.250000,0.000000,-0.050000,DualBand,ok,2,"
      "1.500000,6.000000,3,12.345000\n";
  static constexpr const char* kQuietRow =
      "2.000000,-1.250000,0.000000,-3.000000,0.000000,0.000000,0.000000,0.000000,0.000000,0.000000,SingleBand,"
      "no_solution,0,,,0,0.000000\n";

  hanav::testing::FakeHost host_;
  fs::path dir_;
  std::vector<HumanTrack> humans_;
  Path path_;
};

TEST_F(RunLogTest, WritesHeaderAndExactRows) {
  RunLogSink sink;
  const std::string path = file("log.csv");
  ASSERT_TRUE(configure(sink, path));
  EXPECT_EQ(RunLogSink::kHeader, kHeader);
  ASSERT_TRUE(sink.consume(busy_cycle()));
  ASSERT_TRUE(sink.consume(quiet_cycle()));
  ASSERT_TRUE(sink.flush());
  EXPECT_EQ(read(path), kHeader + "\n" + kBusyRow + kQuietRow);
}

TEST_F(RunLogTest, EmptyPathCountsAsNoPath) {
  RunLogSink sink;
  const std::string path = file("log.csv");
  ASSERT_TRUE(configure(sink, path));
  CycleOutput c = quiet_cycle();
  const Path empty;
  c.global_path = &empty;
  ASSERT_TRUE(sink.consume(c));
  ASSERT_TRUE(sink.flush());
  EXPECT_EQ(read(path), kHeader + "\n" + kQuietRow);
}

TEST_F(RunLogTest, RowsReachTheFileEveryFlushEveryCycles) {
  RunLogSink sink;
  const std::string path = file("log.csv");
  ASSERT_TRUE(configure(sink, path, 2));
  ASSERT_TRUE(sink.consume(busy_cycle()));
  ASSERT_TRUE(sink.consume(quiet_cycle()));
  // No flush() call: the second row triggered the periodic flush.
  EXPECT_EQ(read(path), kHeader + "\n" + kBusyRow + kQuietRow);
}

TEST_F(RunLogTest, DestructorFlushes) {
  const std::string path = file("log.csv");
  {
    RunLogSink sink;
    ASSERT_TRUE(configure(sink, path));
    ASSERT_TRUE(sink.consume(quiet_cycle()));
  }
  EXPECT_EQ(read(path), kHeader + "\n" + kQuietRow);
}

TEST_F(RunLogTest, MissingFoldersAreCreated) {
  RunLogSink sink;
  const std::string path = file("new_dir/deeper/log.csv");
  ASSERT_TRUE(configure(sink, path));
  ASSERT_TRUE(sink.consume(quiet_cycle()));
  ASSERT_TRUE(sink.flush());
  EXPECT_EQ(read(path), kHeader + "\n" + kQuietRow);
}

TEST_F(RunLogTest, UncreatablePathIsAnErrorNamingThePath) {
  RunLogSink sink;
  const std::string blocker = file("a_file");
  std::ofstream(blocker) << "x";
  const std::string path = blocker + "/log.csv";  // a folder cannot be made under a regular file
  const Status s = configure(sink, path);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.message().rfind(path + ": cannot create the folder of the run log", 0), 0u) << s.message();
  EXPECT_EQ(sink.consume(quiet_cycle()).code(), hanav::StatusCode::kFailedPrecondition);
}

TEST_F(RunLogTest, SameInputSameBytes) {
  const std::string a = file("a.csv");
  const std::string b = file("b.csv");
  for (const std::string& path : {a, b}) {
    RunLogSink sink;
    ASSERT_TRUE(configure(sink, path, 3));
    for (int i = 0; i < 10; ++i) {
      CycleOutput c = i % 3 == 0 ? quiet_cycle() : busy_cycle();
      c.time = 0.1 * i;
      c.robot.pose.x = 1.0 / 3.0 + i;
      ASSERT_TRUE(sink.consume(c));
    }
    ASSERT_TRUE(sink.flush());
  }
  const std::string bytes = read(a);
  EXPECT_EQ(bytes, read(b));
  EXPECT_NE(bytes.find("\n0.300000,3.333333,"), std::string::npos) << bytes;
  EXPECT_EQ(std::count(bytes.begin(), bytes.end(), '\n'), 11);
}

TEST_F(RunLogTest, ReconfigureTruncates) {
  const std::string path = file("log.csv");
  RunLogSink sink;
  ASSERT_TRUE(configure(sink, path));
  ASSERT_TRUE(sink.consume(busy_cycle()));
  ASSERT_TRUE(configure(sink, path));
  ASSERT_TRUE(sink.flush());
  EXPECT_EQ(read(path), kHeader + "\n");
}

}  // namespace
