// Parameter schemas of the built-in pipeline nodes.
#include "framework/config/pipeline.hpp"

namespace hanav::framework {

const ParamSchema& costmap_node_schema() {
  static const ParamSchema schema{
      ParamSpec::real("resolution", 0.05).unit("m").range(0.005, 10.0).doc("cell size"),
      ParamSpec::boolean("rolling_window", false).doc("a window centred on the robot (local costmap)"),
      ParamSpec::real("width", 10.0).unit("m").range(0.1, 10000.0).doc("size when no layer defines the map"),
      ParamSpec::real("height", 10.0).unit("m").range(0.1, 10000.0).doc("size when no layer defines the map"),
      ParamSpec::real("origin_x", 0.0).unit("m").doc("lower-left corner when no layer defines the map"),
      ParamSpec::real("origin_y", 0.0).unit("m").doc("lower-left corner when no layer defines the map"),
  };
  return schema;
}

const ParamSchema& predictors_node_schema() {
  static const ParamSchema schema{
      ParamSpec::real("horizon_s", 5.0).unit("s").range(0.1, 60.0).doc("how far ahead humans are predicted"),
      ParamSpec::real("dt_s", 0.1).unit("s").range(0.01, 5.0).doc("time step of predicted paths"),
      ParamSpec::real("history_s", 3.2).unit("s").range(0.0, 60.0)
          .doc("observed history kept per human for the predictors (turn rate, goal inference)"),
      ParamSpec::string("default", "").doc("predictor instance used when neither the mode policy nor the band planner names one"),
  };
  return schema;
}

// Defaults follow the CoHAN PR2 configuration where it differs from TEB (mission_spec.md §1.8).
const ParamSchema& band_planner_node_schema() {
  static const ParamSchema schema{
      ParamSpec::real("dt_ref", 0.3).unit("s").range(0.01, 5.0).doc("desired time step between poses"),
      ParamSpec::real("dt_hysteresis", 0.1).unit("s").range(0.0, 5.0).doc("resize hysteresis around dt_ref"),
      ParamSpec::integer("min_samples", 3).range(3, 1000).doc("minimum poses of a band"),
      ParamSpec::integer("max_samples", 500).range(3, 10000).doc("maximum poses of a band"),
      ParamSpec::real("init_skip_distance", 0.4).unit("m").range(0.0, 10.0).doc("skip path points closer than this"),
      ParamSpec::boolean("allow_init_with_backwards_motion", false)
          .doc("a new band to a goal behind the robot faces back along the path (TEB; default false)"),
      ParamSpec::integer("inner_iterations", 5).range(1, 1000).doc("solver iterations per outer iteration"),
      ParamSpec::integer("outer_iterations", 4).range(1, 100).doc("resize-and-rebuild iterations"),
      ParamSpec::real("penalty_epsilon", 0.1).range(0.0, 10.0).doc("safety margin of penalty functions"),
      ParamSpec::real("weight_adapt_factor", 2.0).range(1.0, 100.0).doc("obstacle weight growth per outer iteration"),
      ParamSpec::boolean("warm_start", true).doc("reuse the previous band when the goal did not move much"),
      ParamSpec::real("force_reinit_new_goal_dist", 1.0).unit("m").range(0.0, 100.0).doc("re-initialise beyond this goal jump"),
      ParamSpec::real("force_reinit_new_goal_angular", 0.78).unit("rad").range(0.0, 7.0).doc("re-initialise beyond this goal turn"),
      ParamSpec::real("max_global_plan_lookahead_dist", 3.0).unit("m").range(0.1, 1000.0).doc("local goal distance along the path"),
      ParamSpec::real("xy_goal_tolerance", 0.2).unit("m").range(0.0, 10.0).doc("goal reached within this distance"),
      ParamSpec::real("yaw_goal_tolerance", 0.1).unit("rad").range(0.0, 7.0).doc("goal reached within this heading error (CoHAN cfg 0.1; metrics.md success)"),
      ParamSpec::integer("feasibility_check_poses", 5).range(0, 1000).doc("first poses checked on the costmap"),
      ParamSpec::integer("control_look_ahead_poses", 1).range(1, 100).doc("poses used to compute the command"),
      ParamSpec::real("global_plan_viapoint_sep", -0.1).unit("m").range(-1.0, 100.0)
          .doc("via points for the via_point term every this far along the global path (<= 0: none; TEB)"),
      ParamSpec::real("solve_budget_ms", 50.0).unit("ms").range(0.1, 10000.0).doc("deadline of one solve"),
      // The liveness guard (framework/optim/liveness.hpp; docs/band_planner.md).
      ParamSpec::boolean("liveness_guard", true).doc("report stalled / oscillating plans and re-initialise the band"),
      ParamSpec::real("stall_timeout_s", 10.0).unit("s").range(0.5, 1e4).doc("no progress for this long is a stall"),
      ParamSpec::real("stall_progress_distance", 0.2).unit("m").range(0.01, 100.0).doc("path shortening that counts as progress"),
      ParamSpec::real("wait_human_distance", 2.5).unit("m").range(0.0, 100.0)
          .doc("a human this close to the robot or its band is a reason to wait (no stall, no oscillation)"),
      ParamSpec::real("oscillation_window_s", 10.0).unit("s").range(0.5, 1e4).doc("commands looked at for oscillation"),
      ParamSpec::real("oscillation_v_eps", 0.1).range(0.0, 1.0).doc("oscillating below this mean |v| / max_vel_x"),
      ParamSpec::real("oscillation_omega_eps", 0.1).range(0.0, 1.0).doc("and below this mean |omega| / max_vel_theta"),
      ParamSpec::integer("oscillation_sign_changes", 2).range(1, 1000).doc("with at least this many sign changes"),
      // Human bands (framework/optim/human_bands.hpp; docs/band_planner.md). Until a mode policy
      // chooses them, the node plans the `human_bands` nearest humans jointly with the robot.
      ParamSpec::integer("human_bands", 0).range(0, 8).doc("humans planned jointly with the robot (0: the robot alone)"),
      ParamSpec::real("human_band_radius", 10.0).unit("m").range(0.0, 1000.0).doc("only humans this close get a band"),
      ParamSpec::boolean("human_band_front_only", true).doc("only humans in front of the robot get a band"),
      ParamSpec::boolean("human_band_free_goal", false).doc("the last pose of a human band is optimised (else fixed)"),
      ParamSpec::real("human_band_jump_distance", 1.0).unit("m").range(0.0, 1000.0)
          .doc("a human this far from where its band expected it gets a new band from its prediction"),
      ParamSpec::string("predictor", "")
          .doc("predictor instance (of the `predictions` input) for humans the mode policy assigns none; empty: the predictors node's default"),
      ParamSpec::integer("human_nominal_samples", 5).range(1, 1000).doc("cycles averaged for a human's nominal speed"),
  };
  return schema;
}

}  // namespace hanav::framework
