// The human bands of the band planner (HATEB, mission_spec.md §2.1; issue #8): which humans are
// planned jointly with the robot this cycle, and one band per human.
//
// Selection: the mode policy's list when the request carries one, else the node's own rule — the
// `human_bands` nearest tracked humans within `human_band_radius` of the robot, only those in front
// of it (positive component along its heading) with `human_band_front_only`. Tracks with NaN or
// infinite values and repeated ids (the second and later) are skipped; a human without a prediction
// (or with an empty one) gets no band this cycle.
//
// A band is initialised from the human's prediction resampled at the robot band's knot times
// (human knot i paired with robot knot i), up to the prediction's end: a prediction shorter than the
// robot band gives a shorter human band (nothing is paired where nothing is predicted), at least two
// knots. Knot 0 is at the tracked pose, fixed; the last knot fixed or free (`human_band_free_goal`).
// Across cycles a band is warm-started per human id: the previous optimised band, advanced by the
// elapsed time and resampled the same way; it is rebuilt from the prediction when the tracked pose is
// farther than `human_band_jump_distance` from where that band expected the human. A band whose
// human left the list is dropped. The nominal speed of each human is the moving average of its
// tracked speed over the last `human_nominal_samples` cycles (CoHAN num_moving_avg).
#pragma once

#include <map>
#include <span>
#include <vector>

#include "framework/optim/band.hpp"
#include "framework/optim/band_problem.hpp"
#include "hanav/term.hpp"
#include "hanav/world.hpp"

namespace hanav::framework::optim {

inline constexpr int kMaxHumanBands = 8;

struct HumanBandSettings {
  int max_bands = 0;             // human_bands (0: the robot alone)
  double radius = 10.0;          // m, human_band_radius
  bool front_only = true;        // human_band_front_only
  bool free_goal = false;        // human_band_free_goal
  double jump_distance = 1.0;    // m, human_band_jump_distance
  int nominal_samples = 5;       // human_nominal_samples
};

class HumanBands {
 public:
  void configure(const HumanBandSettings& settings) { settings_ = settings; reset(); }
  void reset() {
    state_.clear();
    active_.clear();
    problem_.clear();
    banded_.clear();
  }

  // Cold, once per cycle after the robot band was initialised or warm-started. `requested`: the mode
  // policy's list (null: the node's own selection).
  void update(const WorldSnapshot& world, const std::vector<int>* requested, std::span<const HumanPrediction> predictions,
              const Band& robot_band);
  // The bands of this cycle, for the problem and for the terms (same order; valid until update()).
  std::span<HumanBand> problem_bands() { return problem_; }
  std::span<const BandedHuman> banded() const { return banded_; }
  // Resizes every human band as the robot band is (TEB autoResize per band, as HATEB does).
  void resize(const ResizeOptions& options);
  // The optimised human trajectories (t from now), in band order.
  void trajectories(std::vector<HumanPrediction>& out) const;
  [[nodiscard]] int count() const { return static_cast<int>(active_.size()); }
  [[nodiscard]] const HumanBandSettings& settings() const { return settings_; }

 private:
  struct State {
    Band band;                   // the last optimised band (knot 0 at the human's pose then)
    double time = 0.0;           // world time of knot 0
    std::vector<double> speeds;  // the last tracked speeds, oldest first
    bool seen = false;           // tracked this cycle
  };
  void select(const WorldSnapshot& world, const std::vector<int>* requested, std::vector<const HumanTrack*>& out) const;
  void initialise(const HumanTrack& h, const TimedPath& prediction, const Band& robot_band, double now, State& s);

  HumanBandSettings settings_;
  std::map<int, State> state_;                 // per human id
  struct Active {
    const HumanTrack* track = nullptr;
    const TimedPath* prediction = nullptr;
  };
  std::vector<Active> active_;               // the humans with a band this cycle, in band order
  std::vector<HumanBand> problem_;
  std::vector<BandedHuman> banded_;
  std::vector<const HumanTrack*> selected_;  // scratch
  TimedPath previous_;                       // scratch: a band as a timed path
};

// The pose of `path` at time `t` (linear in position, shortest arc in heading; clamped to its ends).
Pose2D pose_at(const TimedPath& path, double t);

}  // namespace hanav::framework::optim
