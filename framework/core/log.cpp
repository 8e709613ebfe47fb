#include "framework/core/log.hpp"

#include <atomic>
#include <cstdio>

namespace hanav::framework::log {
namespace {
std::atomic<int> g_level{static_cast<int>(LogLevel::kInfo)};
constexpr const char* kNames[] = {"debug", "info", "warn", "error"};
}  // namespace

void set_level(LogLevel level) { g_level = static_cast<int>(level); }
LogLevel level() { return static_cast<LogLevel>(g_level.load()); }

bool parse_level(std::string_view text, LogLevel& out) {
  for (int i = 0; i < 4; ++i) {
    if (text == kNames[i]) {
      out = static_cast<LogLevel>(i);
      return true;
    }
  }
  return false;
}

void write(LogLevel level, std::string_view message) {
  if (level < log::level()) return;
  fmt::print(stderr, "[{}] {}\n", kNames[static_cast<int>(level)], message);
}

}  // namespace hanav::framework::log
