// A timed elastic band: poses (x, y, theta) and time steps dt (mission_spec.md §1.1), and the
// TEB operations on it: initialisation from a path, auto-resize, total time.
#pragma once

#include <vector>

#include "hanav/term.hpp"
#include "hanav/types.hpp"

namespace hanav::framework::optim {

using Band = std::vector<Knot>;  // knot i holds pose i and dt_i (from i to i+1); the last dt is 0

struct BandInitOptions {
  double dt_ref = 0.3;              // s, time step given to every new segment
  double skip_distance = 0.4;       // m, path points closer than this to the last kept one are skipped
  int min_samples = 3;
  bool backwards = false;           // TEB allow_init_with_backwards_motion: goal behind the start → yaw + π
};

// HATEB initTEBtoGoal (mission_spec.md §1.3): first path pose with its own yaw; intermediate points
// farther than `skip_distance` from the last kept pose with yaw along the path; poses inserted
// halfway to the goal until `min_samples`; the goal with its yaw. Requires path.size() >= 2.
void init_band_from_path(const Path& path, const BandInitOptions& options, Band& band);

struct ResizeOptions {
  double dt_ref = 0.3;
  double dt_hysteresis = 0.1;
  int min_samples = 3;
  int max_samples = 500;
};

// TEB autoResize (upstream version with max_samples, mission_spec.md §1.3), repeated until nothing
// changes (at most 100 passes): a segment longer than dt_ref + hysteresis is split at its midpoint
// (while below max_samples); one shorter than dt_ref - hysteresis is merged into its neighbour
// (while above min_samples). Returns true when the band changed.
bool auto_resize(Band& band, const ResizeOptions& options);

// Midpoint of two poses with the average heading (TEB PoseSE2::average).
Knot average(const Knot& a, const Knot& b);

double band_duration(const Band& band);
double band_length(const Band& band);

}  // namespace hanav::framework::optim
