// Test helper: a `hanav::PluginHost` with settable robot limits that records what plugins log.
//
//   hanav::testing::FakeHost host;
//   host.robot_limits.footprint_radius = 0.25;
//   ASSERT_TRUE(layer.configure(params, host));
//   EXPECT_TRUE(host.logged(hanav::LogLevel::kWarn, "inscribed"));
//
// Only <hanav/...> headers are included, so any plugin's test may use it.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hanav/plugin.hpp"

namespace hanav::testing {

struct LogEntry {
  LogLevel level = LogLevel::kInfo;
  std::string message;
};

class FakeHost final : public PluginHost {
 public:
  explicit FakeHost(std::string instance = "test.instance") : instance_(std::move(instance)) {}

  void log(LogLevel level, std::string_view message) override { logs.push_back({level, std::string(message)}); }
  [[nodiscard]] const RobotLimits& robot() const override { return robot_limits; }
  [[nodiscard]] std::string_view instance_name() const override { return instance_; }

  // True when a message of `level` containing `fragment` was logged.
  [[nodiscard]] bool logged(LogLevel level, std::string_view fragment) const {
    for (const LogEntry& e : logs)
      if (e.level == level && e.message.find(fragment) != std::string::npos) return true;
    return false;
  }

  RobotLimits robot_limits;
  std::vector<LogEntry> logs;

 private:
  std::string instance_;
};

}  // namespace hanav::testing
