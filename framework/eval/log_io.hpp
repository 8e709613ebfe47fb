// An episode log written as CSV files for users (spreadsheets, pandas, gnuplot).
//
// What it is for: `hanav run --out DIR` and `hanav eval` leave one folder per run with
//   steps.csv   t,x,y,theta,vx,vy,omega,cmd_vx,cmd_vy,cmd_omega,mode   (robot; velocities body frame)
//   humans.csv  t,id,x,y,vx,vy,theta,radius                            (present humans; map frame)
//   events.csv  t,event,object,detail   event = mode | contact | human_goal | end, in time order
//               (at equal times in that order); object = human id, 0 for a map obstacle; a mode
//               change's detail: "From -> To [bands: ids]: the policy's reason"
//   timing.csv  t,cycle_ms,solver_iterations,status,mode,banded,reason   (one row per planning cycle;
//               banded: the ids planned jointly, space-separated; reason: the mode policy's line)
//   plans.csv   t,band,knot,x,y,theta,knot_t   every cycle's plans: band 0 is the robot's band, any
//               other value the id of a human with a band; knot_t is s after the cycle's time t
//   global_plan.csv t,knot,x,y,theta   the global path at the first cycle and whenever it changed
//   costmaps.csv t,name,origin_x,origin_y,resolution,size_x,size_y,png_base64   each costmap node
//               every sim::kCostmapLogPeriod s when it changed: the grid as a base64 PNG picture
//               (free white, lethal black, inflated and human costs blue, unknown grey)
//   run.json    what the run was: scenario, pipeline, seed, robot radius, start, goal, end and its
//               reason, the map's geometry (its picture: map.png); written by write_run_files
// All but timing.csv hold only simulated quantities, printed with a fixed number of decimals, so the
// same log gives the same bytes on every run and machine (diff them to compare runs). Wall-clock
// numbers (`cycle_ms`) are only in timing.csv.
#pragma once

#include <filesystem>
#include <string>

#include "framework/sim/episode_log.hpp"
#include "hanav/costmap.hpp"
#include "hanav/status.hpp"

namespace hanav::framework::eval {

inline constexpr int kCsvDecimals = 6;

std::string steps_csv(const sim::EpisodeLog& log);
std::string humans_csv(const sim::EpisodeLog& log);
std::string events_csv(const sim::EpisodeLog& log);
std::string timing_csv(const sim::EpisodeLog& log);
std::string plans_csv(const sim::EpisodeLog& log);
// t,human,goal_x,goal_y,probability: the goal posteriors of goal-inferring predictors, per cycle.
std::string beliefs_csv(const sim::EpisodeLog& log);

std::string global_plan_csv(const sim::EpisodeLog& log);
std::string costmaps_csv(const sim::EpisodeLog& log);
// run.json: `map` may be empty (no map entry).
std::string run_json(const sim::EpisodeLog& log, const Costmap& map);

// Writes the CSV files into `folder` (created when missing), replacing older ones.
Status write_log_files(const sim::EpisodeLog& log, const std::filesystem::path& folder);

// Writes `text` to `path` as is (binary, no newline translation) through PATH.tmp renamed over
// `path` (a hard link to the old file keeps its bytes; no reader sees half a file); a status naming
// the file on error.
Status write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace hanav::framework::eval
