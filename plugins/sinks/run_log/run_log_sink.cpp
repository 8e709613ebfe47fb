#include "run_log_sink.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

namespace hanav::plugins {

namespace {

// Appends "%.6f" of `value`, or nothing when `present` is false, and a comma.
int append_optional(char* out, std::size_t size, bool present, double value) {
  return present ? std::snprintf(out, size, "%.6f,", value) : std::snprintf(out, size, ",");
}

}  // namespace

ParamSchema RunLogSink::schema() {
  ParamSchema schema;
  // An output: relative to the working directory, as users of loggers expect (inputs such as maps
  // are kPath, relative to the pipeline file).
  schema.add(ParamSpec::string("path", "run_log.csv").doc("CSV file to create (relative to the working directory)"));
  schema.add(ParamSpec::integer("flush_every", 50)
                 .unit("cycles")
                 .range(1, 1000000)
                 .doc("hand buffered rows to the operating system every this many cycles"));
  return schema;
}

RunLogSink::~RunLogSink() { close(); }

void RunLogSink::close() {
  if (file_ == nullptr) return;
  std::fflush(file_);
  std::fclose(file_);
  file_ = nullptr;
}

Status RunLogSink::configure(const Params& params, PluginHost& /*host*/) {
  close();
  path_ = params.string("path");
  flush_every_ = params.integer("flush_every");
  rows_since_flush_ = 0;
  write_failed_ = false;
  if (flush_every_ < 1) return Status::invalid(path_ + ": flush_every must be at least 1");
  // Like other loggers, create the folder the log goes into.
  std::error_code ec;
  const std::filesystem::path parent = std::filesystem::path(path_).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec) return Status::invalid(path_ + ": cannot create the folder of the run log (" + ec.message() + ")");
  file_ = std::fopen(path_.c_str(), "wb");
  if (file_ == nullptr) return Status::invalid(path_ + ": cannot create the run log (" + std::strerror(errno) + ")");
  if (std::fprintf(file_, "%s\n", kHeader) < 0) {
    close();
    return Status::invalid(path_ + ": cannot write the run log header (" + std::strerror(errno) + ")");
  }
  return Status::ok();
}

Status RunLogSink::consume(const CycleOutput& cycle) {
  if (file_ == nullptr) return {StatusCode::kFailedPrecondition, "run_log: consume called before configure"};

  double min_distance = std::numeric_limits<double>::infinity();
  for (const HumanTrack& human : cycle.humans)
    min_distance = std::min(min_distance, distance(cycle.robot.pose, human.pose));
  const bool has_path = cycle.global_path != nullptr && !cycle.global_path->empty();
  double path_length = 0.0;
  if (has_path) {
    const Path& path = *cycle.global_path;
    for (std::size_t i = 1; i < path.size(); ++i) path_length += distance(path[i - 1], path[i]);
  }

  // One row; the longest possible row (17 fields of at most ~320 characters for huge doubles) fits.
  char row[8192];
  std::size_t n = 0;
  const auto room = [&] { return sizeof row - n; };
  const auto advance = [&](int written) {
    if (written > 0) n = std::min(n + static_cast<std::size_t>(written), sizeof row - 1);
  };
  const RobotState& r = cycle.robot;
  advance(std::snprintf(row + n, room(), "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%s,%s,%zu,", cycle.time,
                        r.pose.x, r.pose.y, r.pose.theta, r.velocity.vx, r.velocity.vy, r.velocity.omega,
                        cycle.command.vx, cycle.command.vy, cycle.command.omega, to_string(cycle.mode),
                        to_string(cycle.status.code()), cycle.humans.size()));
  advance(append_optional(row + n, room(), !cycle.humans.empty(), min_distance));
  advance(append_optional(row + n, room(), has_path, path_length));
  advance(std::snprintf(row + n, room(), "%zu,%.6f\n", has_path ? cycle.global_path->size() : std::size_t{0},
                        cycle.solve_time_ms));

  if (std::fwrite(row, 1, n, file_) != n) write_failed_ = true;
  if (++rows_since_flush_ >= flush_every_) {
    rows_since_flush_ = 0;
    if (std::fflush(file_) != 0) write_failed_ = true;
  }
  if (write_failed_) return Status::internal(path_ + ": writing the run log failed (disk full?)");
  return Status::ok();
}

Status RunLogSink::flush() {
  if (file_ == nullptr) return Status::ok();
  rows_since_flush_ = 0;
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0 || write_failed_)
    return Status::internal(path_ + ": cannot flush the run log (" + std::strerror(errno) + ")");
  return Status::ok();
}

}  // namespace hanav::plugins
