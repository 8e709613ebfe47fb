// The fixed, seeded planning problems of `hanav bench` and the Google Benchmark target
// (issue #3): straight, L-turn and a corridor with pillars; bands of about 50 and 100 poses;
// 0, 2 and 5 humans as constant-velocity dynamic obstacles. Joint problems (issue #8): the same
// layouts at about 50 poses with 1, 2, 3 and 5 humans planned as human bands ("<layout>/50/hb<k>"),
// each from a constant-velocity prediction, with every human and social term on; and "beside/30/hb1",
// "beside/30/hb3": 6 m of open floor with humans walking beside the robot in its direction (one
// clear minimum, for comparisons at equal cost and the joint solver conformance suite).
#pragma once

#include <string>
#include <vector>

#include "hanav/costmap.hpp"
#include "hanav/world.hpp"

namespace hanav::framework::bench {

struct BenchProblem {
  std::string name;       // e.g. "corridor_pillars/100/5"
  std::string layout;     // straight | l_turn | corridor_pillars
  int target_poses = 50;  // approximate band size after optimisation
  int humans = 0;
  int human_bands = 0;    // humans planned jointly (their own bands); 0: robot-only problem
  Path path;              // global path, 0.1 m spacing
  Costmap costmap;        // lethal cells only, 0.1 m
  WorldSnapshot world;    // robot at the path's start, humans walking towards it
  std::vector<HumanPrediction> predictions;  // constant velocity over 6 s at 0.1 s (joint problems)
};

// All problems in a fixed order. Deterministic: no clock, a fixed-seed generator of our own.
std::vector<BenchProblem> make_bench_problems();

// Robot limits used by every bench problem (PR2 limits as a differential drive).
RobotLimits bench_robot();

}  // namespace hanav::framework::bench
