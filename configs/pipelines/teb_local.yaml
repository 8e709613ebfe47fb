# A classic TEB local planner on a rolling local costmap (robot band only, no humans): the band
# planner with the robot terms and the lm solver. Term weights are 1: each term carries TEB's own
# component weights as parameters (weight_max_vel_x 2, weight_kinematics_nh 1000, weight_obstacle 50,
# ...; mission_spec.md §1.8). Swap the solver with --set nodes.local_planner.solver.plugin=ceres.
hanav_pipeline: 1
name: teb_local
description: TEB local planner (robot only) with lm, on the ADREAM map
rate_hz: 10
robot: {profile: pr2_diff}
nodes:
  global_costmap:
    kind: costmap
    layers:
      - {plugin: static_map, params: {map: ../maps/laas_adream.yaml}}
      - {plugin: inflation, params: {inflation_radius: 0.6, cost_scaling_factor: 5.0}}
  global_planner: {plugin: astar, inputs: {costmap: global_costmap}}
  local_costmap:
    kind: costmap
    params: {rolling_window: true, width: 15, height: 15, resolution: 0.1}
    layers:
      - {plugin: static_map, params: {map: ../maps/laas_adream.yaml}}
      - {plugin: inflation, params: {inflation_radius: 0.4}}
  local_planner:
    kind: band_planner
    inputs: {costmap: local_costmap, path: global_planner}
    params: {dt_ref: 0.3, dt_hysteresis: 0.1, inner_iterations: 5, outer_iterations: 4, penalty_epsilon: 0.1}
    solver: {plugin: lm}
    terms:
      - {plugin: velocity}
      - {plugin: acceleration}
      - {plugin: acceleration_start}
      - {plugin: kinematics_diff_drive}
      - {plugin: time_optimal}
      - {plugin: obstacle, adaptive_weight: true, params: {min_obstacle_dist: 0.3}}
      - {plugin: dynamic_obstacle, params: {min_obstacle_dist: 0.3}}
      - {plugin: via_point, enabled: false}
  log: {plugin: run_log, inputs: {plan: local_planner}, params: {path: teb_local.csv}}
