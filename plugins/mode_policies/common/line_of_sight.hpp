// CoHAN's visibility test of a candidate human (mission_spec.md §3.2 step 5, [CP] ros.cpp::humansCB):
// the segment from the robot to the human is sampled at n + 1 equally spaced points
// p_i = r + (h − r)·i/n, i = 0..n, and the human is hidden when a sample falls on a LETHAL (254) cell
// of the local costmap. Samples off the map do not block (CoHAN does not advance them).
//
//   const bool seen = mode_policies::line_of_sight(costmap, robot_xy, human_xy, 500, 0.34, 0.3);
//
// hanav skips the samples inside the two bodies (within `from_clearance` of the start, within
// `to_clearance` of the end): the human's own cells may be lethal in the local costmap (CoHAN's
// visibility layer peaks at 254 on the human), and a human must not hide itself. This is not the
// framework's grid walk (framework/sim line_of_sight, Amanatides & Woo): it reproduces the
// planner's own n-step rule, whose n (500, or 100 when crowded) is a parameter of the policy.
#pragma once

#include "hanav/costmap.hpp"
#include "hanav/types.hpp"

namespace hanav::mode_policies {

// True when no sample of from→to (outside the clearances) lies on a lethal cell. `steps` ≥ 1.
bool line_of_sight(const Costmap& map, Point2D from, Point2D to, int steps, double from_clearance, double to_clearance);

}  // namespace hanav::mode_policies
