// Status and result types shared by every plugin kind.
//
// What it is for: cold calls (configure, update, plan, predict, solve) report their outcome as a
// `Status`; hot numeric paths report failure with `false`. No exception crosses the plugin boundary
// (ARCHITECTURE.md §3): the host converts anything a plugin throws into a `Status` naming the plugin.
#pragma once

#include <string>
#include <utility>

namespace hanav {

enum class StatusCode {
  kOk = 0,
  kInvalidArgument,   // bad configuration or input
  kNotFound,          // a file, plugin, node or key that does not exist
  kFailedPrecondition,// called in the wrong state (e.g. before configure)
  kNoSolution,        // the algorithm ran but found nothing (no path, infeasible plan)
  kNumericalFailure,  // NaN, divergence
  kDeadlineExceeded,  // ran out of its time budget
  kNotImplemented,    // honest "not built yet"
  kInternal,          // broken assumption or an exception caught at the plugin boundary
  kStalled,           // the planner makes no progress and has no reason to wait (liveness guard)
  kOscillating,       // the planner's commands alternate in sign without getting anywhere
};

constexpr const char* to_string(StatusCode code) {
  switch (code) {
    case StatusCode::kOk: return "ok";
    case StatusCode::kInvalidArgument: return "invalid_argument";
    case StatusCode::kNotFound: return "not_found";
    case StatusCode::kFailedPrecondition: return "failed_precondition";
    case StatusCode::kNoSolution: return "no_solution";
    case StatusCode::kNumericalFailure: return "numerical_failure";
    case StatusCode::kDeadlineExceeded: return "deadline_exceeded";
    case StatusCode::kNotImplemented: return "not_implemented";
    case StatusCode::kInternal: return "internal";
    case StatusCode::kStalled: return "stalled";
    case StatusCode::kOscillating: return "oscillating";
  }
  return "unknown";
}

class Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status ok() { return {}; }
  static Status invalid(std::string message) { return {StatusCode::kInvalidArgument, std::move(message)}; }
  static Status not_found(std::string message) { return {StatusCode::kNotFound, std::move(message)}; }
  static Status no_solution(std::string message) { return {StatusCode::kNoSolution, std::move(message)}; }
  static Status internal(std::string message) { return {StatusCode::kInternal, std::move(message)}; }
  static Status not_implemented(std::string message) {
    return {StatusCode::kNotImplemented, std::move(message)};
  }

  [[nodiscard]] bool is_ok() const { return code_ == StatusCode::kOk; }
  explicit operator bool() const { return is_ok(); }
  [[nodiscard]] StatusCode code() const { return code_; }
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

}  // namespace hanav
