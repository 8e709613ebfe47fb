# The baseline every table compares against: a classic TEB local planner that sees humans only as
# constant-velocity dynamic obstacles (TEB's dynamic_obstacle edge, mission_spec.md §1.4), with no
# social terms, no human bands and no planning modes — the planner a user would pick without hanav's
# human-aware parts.
#
# In a scenario (`hanav run` / `hanav eval`) the simulator replaces the robot with the scenario's and
# every static_map layer's `map` with the scenario's world; the ADREAM map below is only used when
# the pipeline runs on its own (`hanav plan`).
#
# min_obstacle_dist 0.1 m is CoHAN's "close_indoors" setting (mission_spec.md §1.8): the paper's
# scenarios have 1.0-1.1 m doors and gaps, which the default 0.3 m (a 1.28 m opening for a 0.34 m
# robot) cannot pass at all. max_samples 100 (TEB's default is 500) caps the band at a 30 s horizon at
# dt_ref 0.3 s, far beyond the 3 m look-ahead: a robot that must wait a long time (the band stretches
# in time) keeps 3-5 ms cycles instead of 15-20 ms.
hanav_pipeline: 1
name: teb_baseline
description: TEB with humans as constant-velocity dynamic obstacles (no social terms, no modes)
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
    params: {rolling_window: true, width: 10, height: 10, resolution: 0.05}
    layers:
      - {plugin: static_map, params: {map: ../maps/laas_adream.yaml}}
      - {plugin: inflation, params: {inflation_radius: 0.4}}
  local_planner:
    kind: band_planner
    inputs: {costmap: local_costmap, path: global_planner}
    params: {dt_ref: 0.3, dt_hysteresis: 0.1, max_samples: 100, inner_iterations: 5, outer_iterations: 4, penalty_epsilon: 0.1}
    solver: {plugin: lm}
    terms:
      - {plugin: velocity}
      - {plugin: acceleration}
      - {plugin: acceleration_start}
      - {plugin: kinematics_diff_drive}
      - {plugin: time_optimal}
      - {plugin: obstacle, adaptive_weight: true, params: {min_obstacle_dist: 0.1}}
      - {plugin: dynamic_obstacle, params: {min_obstacle_dist: 0.6}}
  driver: {plugin: sim_base, inputs: {command: local_planner}}
