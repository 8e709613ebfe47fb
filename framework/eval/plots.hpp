// SVG figures of one episode, like the paper's figures (Singamaneni et al., IROS 2021, Figs. 5-6:
// robot velocity and human-robot distance over time, trajectories on the map).
//
// What it is for: `hanav eval` writes them next to each run's CSV files and the HTML report shows
// them. Both are plain SVG text (no scripts, no external references; the map is an embedded PNG),
// and a pure function of their inputs.
//   timeseries_svg   three stacked panels over time: the signed forward speed vx and the angular
//                    speed omega (body frame; actual coloured by the step's planning mode, command
//                    dashed grey), and the centre distance to each of the 8 humans that came
//                    nearest, with lines at contact (robot + human radius) and Hall's intimate,
//                    personal and social distances, range 0 to at most 5 m; the legend lists the
//                    modes present; contacts (dashed) and planner events (dotted) as vertical lines.
//   beliefs_svg      the goal posteriors of goal-inferring predictors over time, per human.
//   trajectory_svg   the map with axes in metres and a scale bar; the robot (filled circles of
//                    robot_radius with a heading tick, blues from light to dark over time) and each
//                    human (dashed circles of its radius with a heading tick, oranges) every ~0.5 s,
//                    time labels every few seconds (beside the humans when at most four), the end
//                    poses outlined in black, the robot's start (square) and goal (cross), the path
//                    coloured by planning mode, and the plans of three cycles with human bands (as
//                    the CoHAN paper's Fig. 3: the robot's band as dots, human bands as squares,
//                    each knot coloured by the time it is planned for, viridis; <g class="plan">).
//                    With TrajectoryOptions::snapshots: the poses and plans at chosen times only.
#pragma once

#include <string>
#include <vector>

#include "framework/sim/episode_log.hpp"
#include "hanav/costmap.hpp"

namespace hanav::framework::eval {

// "#1f77b4" SingleBand, "#2ca02c" DualBand, "#ff7f0e" VelObs, "#d62728" Backoff.
const char* mode_colour(PlanningMode mode);

// A colour of the viridis ramp for `fraction` in [0, 1] (clamped), as "#rrggbb".
std::string time_colour(double fraction);

std::string timeseries_svg(const sim::EpisodeLog& log);

// The goal posteriors of the log (goal_bayes): one panel per human (the first four), P(goal) over
// time, one line per candidate goal with its position in the legend. Written only when the log has
// posteriors.
std::string beliefs_svg(const sim::EpisodeLog& log);

struct TrajectoryOptions {
  // Empty: the robot and the humans every 0.5 s and the plans of three cycles with human bands.
  // Else the robot and the humans only at these times (s), each labelled, with the plans of the
  // cycle at or before each (as the CoHAN paper's snapshot figures); `hanav run --snapshots`.
  std::vector<double> snapshots;
};

// `map` may be empty (no cells): the extent then comes from the trajectories.
std::string trajectory_svg(const sim::EpisodeLog& log, const Costmap& map, const TrajectoryOptions& options = {});

}  // namespace hanav::framework::eval
