// `cohan_modes` mode policy: CoHAN's situation assessment and planning-mode logic (mission_spec.md §3;
// [CP] hateb_local_planner_ros.cpp humansCB / computeVelocityCommands, backoff.cpp), cycle by cycle:
//
//   1. human states (human_states.hpp, §3.2 steps 1–2);
//   2. candidates: within `planning_radius`, in front, nearest first (§3.2 step 3); visibility by
//      CoHAN's ray trace on the local costmap (§3.2 step 5; no costmap: every candidate visible);
//   3. backoff exit, robot progress, stuck detection and backoff (stuck_backoff.hpp, §3.3 A, §3.4);
//   4. bands: of the first `max_bands` visible candidates, those not STATIC (§3.3 B5); DualBand with
//      `dual_band_predictor` ("behind", CoHAN's BEHIND_ROBOT), or VelObs with `velobs_predictor`
//      once stuck detection has fired (§3.3 B6); none: SingleBand. While backing off: Backoff, no
//      bands, the backoff pose as goal_override, goal_reached_reportable false.
//
// `allowed_modes` restricts the modes (README "allowed_modes"): SingleBand is always possible;
// DualBand and VelObs stand in for each other, the lower first; without Backoff the robot stays
// in the VelObs stage. Every field of the decision is written each cycle; `assess` does not allocate
// after its first cycle (up to 64 humans; more grow the buffers once), throw or log.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "hanav/mode_policy.hpp"
#include "human_states.hpp"
#include "mode_policies/common/decision_buffers.hpp"
#include "mode_policies/common/human_candidates.hpp"
#include "stuck_backoff.hpp"

namespace hanav::plugins {

class CohanModesPolicy final : public ModePolicy {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status assess(const ModeInput& input, ModeDecision& decision) override;

 private:
  static constexpr int kModeCount = 4;

  // A new episode (first cycle, or the clock went back), a new goal, a backoff exit.
  void start_episode(const WorldSnapshot& world);
  void assess_visibility(const WorldSnapshot& world, const Costmap* costmap);
  bool stuck_human_near(const WorldSnapshot& world);
  // The direction of `path` about 1 m on from its pose nearest the robot (the robot's heading
  // without a usable path).
  static double path_direction(const Path* path, const Pose2D& robot);
  void leave_backoff(const WorldSnapshot& world);
  // Bands of this cycle; `fired`: the stuck condition held.
  void choose_bands(const WorldSnapshot& world, bool fired, ModeDecision& decision);
  void write_backoff(const WorldSnapshot& world, const Costmap* costmap, ModeDecision& decision);
  void write_assessments(const WorldSnapshot& world, ModeDecision& decision) const;
  void append_notes(const WorldSnapshot& world, bool has_goal);
  [[nodiscard]] bool allowed(PlanningMode mode) const { return allowed_[static_cast<int>(mode)]; }
  // The band mode of this cycle after allowed_modes (kSingleBand: no bands at all).
  [[nodiscard]] PlanningMode band_mode() const;

  // Parameters.
  cohan_modes::StateOptions state_options_;
  cohan_modes::StuckOptions stuck_options_;
  double planning_radius_ = 10.0;
  int ray_steps_ = 500;
  int ray_steps_crowded_ = 100;
  int crowded_candidates_ = 5;
  int max_bands_ = 2;
  int stuck_nearest_rank_ = 2;
  double stuck_lost_after_ = 1.0;  // s
  bool front_from_path_ = true;    // front_reference: path (else heading)
  double stuck_seen_ = 0.0;        // when the stuck human was last tracked
  double backoff_frame_ = 0.0;     // rad: "forward" of the backoff offsets (path_direction)
  std::string dual_band_predictor_ = "behind";
  std::string velobs_predictor_ = "velocity";
  std::array<bool, kModeCount> allowed_{true, true, true, true};
  double footprint_radius_ = 0.34;

  // Warm state.
  cohan_modes::HumanStates states_;
  cohan_modes::StuckBackoff stuck_;
  bool started_ = false;
  double last_time_ = 0.0;
  std::optional<Pose2D> last_goal_;
  cohan_modes::BackoffExit exit_ = cohan_modes::BackoffExit::kNone;  // this cycle's
  int exited_human_ = -1;

  // Scratch, reserved in configure.
  std::vector<mode_policies::Placement> placements_;
  std::vector<mode_policies::Candidate> candidates_;
  std::vector<std::size_t> visible_;          // indices into candidates_, nearest first
  std::vector<unsigned char> visible_human_;  // per world.humans index (1: visible)
  mode_policies::ReasonText text_;
};

}  // namespace hanav::plugins
