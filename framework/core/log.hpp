// Host-side logging through fmt, to standard error (standard output is kept for --json).
#pragma once

#include <fmt/format.h>

#include <string_view>

#include "hanav/plugin.hpp"

namespace hanav::framework::log {

void set_level(LogLevel level);
LogLevel level();
// Parses "debug" | "info" | "warn" | "error"; false when unknown.
bool parse_level(std::string_view text, LogLevel& out);
void write(LogLevel level, std::string_view message);

template <class... Args>
void debug(fmt::format_string<Args...> f, Args&&... args) {
  if (level() <= LogLevel::kDebug) write(LogLevel::kDebug, fmt::format(f, std::forward<Args>(args)...));
}
template <class... Args>
void info(fmt::format_string<Args...> f, Args&&... args) {
  if (level() <= LogLevel::kInfo) write(LogLevel::kInfo, fmt::format(f, std::forward<Args>(args)...));
}
template <class... Args>
void warn(fmt::format_string<Args...> f, Args&&... args) {
  if (level() <= LogLevel::kWarn) write(LogLevel::kWarn, fmt::format(f, std::forward<Args>(args)...));
}
template <class... Args>
void error(fmt::format_string<Args...> f, Args&&... args) {
  write(LogLevel::kError, fmt::format(f, std::forward<Args>(args)...));
}

}  // namespace hanav::framework::log
