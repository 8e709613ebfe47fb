// `run_log` sink: one CSV row per control cycle.
//
// What it is for: the run's record for plots, benchmarks and regression checks. The file starts
// with the header line
//
//   time,robot_x,robot_y,robot_theta,robot_vx,robot_vy,robot_omega,cmd_vx,cmd_vy,cmd_omega,mode,
//   status,humans,min_human_distance,global_path_length,global_path_points,solve_time_ms
//
// (one line in the file). Reals are printed with "%.6f", so the same run gives the same bytes
// (this assumes the C numeric locale, which a program has unless it calls setlocale). `mode` is the planning mode's name (SingleBand, ...), `status` the cycle status
// code's name (ok, no_solution, ...). `min_human_distance` is the smallest centre-to-centre
// distance between the robot and the cycle's humans (m), empty when there are none;
// `global_path_length` is the path's Euclidean length (m), empty when there is no global path
// (null or empty), and then `global_path_points` is 0.
//
// `configure` creates (truncates) the file: a path whose folder does not exist is an error naming
// the path. `consume` formats a row into the stdio buffer and never throws; every `flush_every`
// rows the buffer goes to the operating system. `flush` also fsyncs. The destructor flushes and
// closes the file.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include "hanav/params.hpp"
#include "hanav/sink.hpp"

namespace hanav::plugins {

class RunLogSink final : public Sink {
 public:
  static ParamSchema schema();
  static constexpr const char* kHeader =
      "time,robot_x,robot_y,robot_theta,robot_vx,robot_vy,robot_omega,cmd_vx,cmd_vy,cmd_omega,mode,status,"
      "humans,min_human_distance,global_path_length,global_path_points,solve_time_ms";

  RunLogSink() = default;
  ~RunLogSink() override;

  Status configure(const Params& params, PluginHost& host) override;
  Status consume(const CycleOutput& cycle) override;
  Status flush() override;

  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  void close();

  std::string path_;
  std::FILE* file_ = nullptr;
  std::int64_t flush_every_ = 50;
  std::int64_t rows_since_flush_ = 0;
  bool write_failed_ = false;
};

}  // namespace hanav::plugins
