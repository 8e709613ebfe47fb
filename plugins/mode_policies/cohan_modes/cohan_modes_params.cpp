// The parameters of `cohan_modes` (README "Parameters"): schema and configure.
#include <algorithm>
#include <cmath>
#include <string>

#include "cohan_modes_policy.hpp"

namespace hanav::plugins {

namespace {

// allowed_modes names, indexed like PlanningMode.
constexpr const char* kModeNames[] = {"SingleBand", "DualBand", "VelObs", "Backoff"};

int integer(const Params& params, const char* name) { return static_cast<int>(params.integer(name)); }

}  // namespace

ParamSchema CohanModesPolicy::schema() {
  using S = ParamSpec;
  return {
      // Situation assessment (mission_spec.md §3.2).
      S::real("moving_speed", 0.1)
          .unit("m/s")
          .range(0.0, 10.0)
          .doc("a human whose mean speed over speed_samples observations exceeds this is MOVING (CoHAN 1e-4 on a "
               "noise-free tracker)"),
      S::integer("speed_samples", 5)
          .range(1, cohan_modes::kMaxSpeedSamples)
          .doc("observations in the speed's moving average (CoHAN num_moving_avg)"),
      S::string("speed_measure", "norm")
          .one_of({"norm", "cohan_sum"})
          .doc("speed of one observation: norm = hypot(vx, vy); cohan_sum = |vx| + |vy| + |omega| (CoHAN's MOVING "
               "test)"),
      S::real("still_distance", 0.1)
          .unit("m")
          .range(0.0, 10.0)
          .doc("a MOVING human that moved less than this since its previous observation, and is slow, is STOPPED "
               "(CoHAN 1e-4)"),
      S::real("forget_after_s", 5.0)
          .unit("s")
          .range(0.0, 1e6)
          .doc("a human absent from the world for longer loses its state; seen again it starts afresh"),
      S::real("planning_radius", 10.0)
          .unit("m")
          .range(0.0, 1000.0)
          .doc("candidates are closer than this and in front of the robot (CoHAN planning_radius)"),
      S::integer("ray_steps", 500).range(1, 100000).doc("samples of the visibility ray (CoHAN 500)"),
      S::integer("ray_steps_crowded", 100)
          .range(1, 100000)
          .doc("samples of the visibility ray with crowded_candidates or more candidates (CoHAN 100)"),
      S::integer("crowded_candidates", 5)
          .range(1, 100000)
          .doc("from this many candidates on, rays use ray_steps_crowded"),
      S::integer("max_bands", 2)
          .range(0, 64)
          .doc("bands for the non-static humans among this many nearest visible candidates (CoHAN 2)"),
      S::string("dual_band_predictor", "behind").doc("predictor instance id of DualBand humans (CoHAN BEHIND_ROBOT)"),
      S::string("velobs_predictor", "velocity").doc("predictor instance id of VelObs humans (CoHAN VELOCITY_OBSTACLE)"),
      // Stuck detection (§3.3 A).
      S::real("progress_distance", 0.06)
          .unit("m")
          .range(0.0, 10.0)
          .doc("the robot makes progress when it moved more than this since the previous cycle (CoHAN 0.06)"),
      S::string("progress_reference", "previous_cycle")
          .one_of({"previous_cycle", "last_progress"})
          .doc(
              "measure progress_distance from the previous cycle's pose (CoHAN) or from the pose of the last progress"),
      S::real("stuck_time", 2.0)
          .unit("s")
          .range(0.0, 1e6)
          .doc("no progress for this long near a still human: stuck (CoHAN 2.0)"),
      S::real("vicinity_distance", 2.5)
          .unit("m")
          .range(0.0, 1000.0)
          .doc("the still human must be this close (CoHAN dist_threshold 2.5)"),
      S::integer("velobs_cycles", 20)
          .range(0, 1000000)
          .doc("stuck cycles in VelObs before the human is BLOCKED and the robot backs off (CoHAN 20)"),
      S::integer("stuck_nearest_rank", 2)
          .range(1, 64)
          .doc("while backing off, the stuck human is still there while among this many nearest candidates (CoHAN 2)"),
      S::string("front_reference", "path")
          .one_of({"path", "heading"})
          .doc("\"in front of the robot\" (candidates, the backoff's \"passed\" test) is measured along: path = the "
               "global path's direction at the robot, or while backing off the one it had when the backoff began "
               "(hanav: a holonomic robot's heading need not point where it goes); heading = the robot's heading, "
               "while backing off the heading it began with (CoHAN)"),
      S::real("stuck_lost_after", 1.0)
          .unit("s")
          .range(0.0, 1e6)
          .doc("a stuck human the tracker stops reporting (occluded) has left after this long (CoHAN: at once)"),
      // Backoff (§3.4).
      S::real("backoff_lateral", 1.0)
          .unit("m")
          .range(0.0, 100.0)
          .doc("sideways offset of the left and right backoff poses"),
      S::real("backoff_back", 0.2)
          .unit("m")
          .range(0.0, 100.0)
          .doc("backward offset of the left and right backoff poses"),
      S::real("backoff_behind", 0.5).unit("m").range(0.0, 100.0).doc("backward offset of the behind backoff pose"),
      S::real("backoff_lateral_min", 0.7)
          .unit("m")
          .range(0.1, 100.0)
          .doc("where backoff_lateral is blocked, nearer side offsets down to this are tried (hanav; [C2] searches "
               "at 2 r_robot, 0.68 m for the PR2)"),
      S::real("backoff_search_back", 2.0)
          .unit("m")
          .range(0.0, 100.0)
          .doc("left and right poses are also searched up to this far back ([C2]'s search; CoHAN: backoff_back only)"),
      S::real("backoff_slide", 0.5)
          .unit("m")
          .range(0.0, 100.0)
          .doc("a free side pose is moved up to this much farther to its side while it stays free (hanav)"),
      S::real("backoff_search_step", 0.25)
          .unit("m")
          .range(0.01, 100.0)
          .doc("spacing of the backward distances searched"),
      S::integer("backoff_max_cost", 0)
          .range(0, 252)
          .doc("highest cost of a backoff pose's own cell (CoHAN FREE_SPACE, 0)"),
      S::boolean("backoff_check_footprint", true)
          .doc("also require no lethal cell within the footprint radius of a backoff pose (not in CoHAN)"),
      S::real("backoff_timeout", 30.0)
          .unit("s")
          .range(0.0, 1e6)
          .doc("give up backing off after this long ([C2] 30, CoHAN 120)"),
      S::real("new_goal_distance", 0.01)
          .unit("m")
          .range(0.0, 100.0)
          .doc("a goal moved farther than this is a new goal"),
      S::real("new_goal_angle", 0.01).unit("rad").range(0.0, 3.15).doc("a goal turned more than this is a new goal"),
      S::string_list("allowed_modes", {"SingleBand", "DualBand", "VelObs", "Backoff"})
          .doc("modes the policy may choose; a mode not listed falls back (README); SingleBand is always possible"),
  };
}

Status CohanModesPolicy::configure(const Params& params, PluginHost& host) {
  std::string problems;
  const auto problem = [&](const std::string& p) { problems += (problems.empty() ? "" : "; ") + p; };

  state_options_.moving_speed = params.real("moving_speed");
  state_options_.speed_samples = integer(params, "speed_samples");
  state_options_.cohan_speed_sum = params.string("speed_measure") == "cohan_sum";
  state_options_.still_distance = params.real("still_distance");
  state_options_.forget_after_s = params.real("forget_after_s");
  planning_radius_ = params.real("planning_radius");
  ray_steps_ = integer(params, "ray_steps");
  ray_steps_crowded_ = integer(params, "ray_steps_crowded");
  crowded_candidates_ = integer(params, "crowded_candidates");
  max_bands_ = integer(params, "max_bands");
  dual_band_predictor_ = params.string("dual_band_predictor");
  velobs_predictor_ = params.string("velobs_predictor");
  stuck_nearest_rank_ = integer(params, "stuck_nearest_rank");
  stuck_lost_after_ = params.real("stuck_lost_after");
  front_from_path_ = params.string("front_reference") == "path";

  cohan_modes::StuckOptions& s = stuck_options_;
  s.progress_distance = params.real("progress_distance");
  s.since_last_progress = params.string("progress_reference") == "last_progress";
  s.stuck_time = params.real("stuck_time");
  s.vicinity_distance = params.real("vicinity_distance");
  s.velobs_cycles = integer(params, "velobs_cycles");
  s.lateral = params.real("backoff_lateral");
  s.lateral_min = std::min(params.real("backoff_lateral_min"), s.lateral);
  s.back = params.real("backoff_back");
  s.behind = params.real("backoff_behind");
  s.search_back = params.real("backoff_search_back");
  s.search_step = params.real("backoff_search_step");
  s.slide = params.real("backoff_slide");
  s.max_cost = integer(params, "backoff_max_cost");
  s.check_footprint = params.boolean("backoff_check_footprint");
  s.timeout = params.real("backoff_timeout");
  s.new_goal_distance = params.real("new_goal_distance");
  s.new_goal_angle = params.real("new_goal_angle");
  footprint_radius_ = host.robot().footprint_radius;
  s.footprint_radius = footprint_radius_;

  for (const char* name : {"moving_speed", "still_distance", "forget_after_s", "planning_radius", "progress_distance",
                           "stuck_time", "vicinity_distance", "backoff_lateral", "backoff_lateral_min", "backoff_back", "backoff_behind",
                           "backoff_search_back", "backoff_search_step", "backoff_slide", "stuck_lost_after",
                           "backoff_timeout", "new_goal_distance", "new_goal_angle"})
    if (!std::isfinite(params.real(name))) problem(std::string(name) + " is not finite");
  if (!std::isfinite(footprint_radius_) || footprint_radius_ < 0.0)
    problem("the robot's footprint_radius must be finite and >= 0");
  if (dual_band_predictor_.empty()) problem("dual_band_predictor is empty: name a predictor instance");
  if (velobs_predictor_.empty()) problem("velobs_predictor is empty: name a predictor instance");

  const auto& modes = params.string_list("allowed_modes");
  if (modes.empty()) problem("allowed_modes is empty: list at least SingleBand");
  allowed_ = {true, false, false, false};  // SingleBand (no bands) is always possible
  for (const std::string& name : modes) {
    bool known = false;
    for (int m = 0; m < kModeCount; ++m) {
      if (name == kModeNames[m]) {
        allowed_[static_cast<std::size_t>(m)] = true;
        known = true;
      }
    }
    if (!known) problem("allowed_modes: '" + name + "' is not a mode (SingleBand, DualBand, VelObs, Backoff)");
  }
  if (!problems.empty()) return Status::invalid(problems);

  states_.configure(state_options_, mode_policies::kReservedHumans);
  stuck_.configure(stuck_options_);
  placements_.reserve(mode_policies::kReservedHumans);
  candidates_.reserve(mode_policies::kReservedHumans);
  visible_.reserve(mode_policies::kReservedHumans);
  visible_human_.reserve(mode_policies::kReservedHumans);
  started_ = false;
  last_goal_.reset();
  return Status::ok();
}

}  // namespace hanav::plugins
