# HATEB: the band planner plans the robot and the two nearest humans jointly (one band each), with
# the human-band terms and the social terms of the published CoHAN configuration (mission_spec.md
# §2.4, §2.5): human-robot safety, human-human safety, relative velocity and visibility on; TTC and
# TTC-plus off. Humans without a band stay constant-velocity dynamic obstacles. No planning modes
# (cohan.yaml adds the `cohan_modes` policy): the band planner itself gives bands to the `human_bands`
# nearest humans in front of the robot within `human_band_radius` (docs/band_planner.md).
#
# The robot side is teb_baseline's (min_obstacle_dist 0.1 for the paper's 1.0-1.1 m doors, max_samples
# 100). Term weights are 1: every term carries its CoHAN component weight as a parameter (the one
# weight convention, docs/pipelines.md). penalty_epsilon stays 0.1 (TEB / the HATEB cfg): CoHAN's yaml
# uses 0.01, with which the robot drives at its limits and the social penalties start later; try
# --set nodes.local_planner.params.penalty_epsilon=0.01.
hanav_pipeline: 1
name: hateb_local
description: HATEB - robot and the two nearest humans planned jointly with CoHAN's social terms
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
  # CoHAN's four predictors (mission_spec.md §4). `velocity` serves every human unless the band
  # planner's `predictor` names another instance (try
  # --set pipeline.nodes.local_planner.params.predictor=goal).
  # Planning predictors use the global planner on the global costmap.
  predictions:
    kind: predictors
    params: {horizon_s: 5.0, dt_s: 0.1, history_s: 3.2, default: velocity}
    predictors:
      velocity: {plugin: constant_velocity}
      # Candidate goals: the scenario's (WorldSnapshot::candidate_goals); on the real ADREAM lab add
      # CoHAN's list: goals_x: [1.5, 7.0, 9.0, 10.5, 1.5, 10.3, 8.5], goals_y: [2.0, 8.0, 12.5, 15.0, 15.0, 1.5, -4.5]
      goal: {plugin: goal_bayes}
      behind: {plugin: behind_robot}
      external: {plugin: external}   # simulation: the scenario's waypoints and goal of each human
  local_planner:
    kind: band_planner
    inputs: {costmap: local_costmap, path: global_planner, predictions: predictions}
    params:
      dt_ref: 0.3
      dt_hysteresis: 0.1
      max_samples: 100
      inner_iterations: 5
      outer_iterations: 4
      penalty_epsilon: 0.1
      human_bands: 2
      human_band_radius: 10.0
    solver: {plugin: lm}
    terms:
      # the robot (teb_baseline)
      - {plugin: velocity}
      - {plugin: acceleration}
      - {plugin: acceleration_start}
      - {plugin: kinematics_diff_drive}
      - {plugin: time_optimal}
      - {plugin: obstacle, adaptive_weight: true, params: {min_obstacle_dist: 0.1}}
      - {plugin: dynamic_obstacle, params: {min_obstacle_dist: 0.6}}   # humans without a band
      # the human bands (HATEB human edges)
      - {plugin: human_velocity}
      - {plugin: human_acceleration}
      - {plugin: human_acceleration_start}
      - {plugin: human_time_optimal}
      - {plugin: human_via_point}
      - {plugin: human_obstacle, params: {min_obstacle_dist: 0.1}}
      - {plugin: human_kinematics}
      # social terms (CoHAN PR2 yaml)
      - {plugin: human_robot_safety}
      - {plugin: human_human_safety}
      - {plugin: relative_velocity}
      - {plugin: visibility}
      - {plugin: ttc, enabled: false}
      - {plugin: ttc_plus, enabled: false}
  driver: {plugin: sim_base, inputs: {command: local_planner}}
