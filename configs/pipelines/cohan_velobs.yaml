# CoHAN in crowds (the paper's VelObs-only configuration): every band is a VelObs band.
# As cohan.yaml, but the `cohan_modes` policy may choose only SingleBand (no human near) and VelObs
# (the nearest visible humans as constant-velocity bands); no Backoff-only terms. Static humans get no band: the human_safety and human_visibility layers draw them in the
# global and local costmaps (mission_spec.md §5). The social terms as published (§2.4): human-robot
# and human-human safety, relative velocity and visibility on; TTC and TTC-plus off.
#
# The robot side and the weights are hateb_local's (docs/pipelines.md: one weight convention).
hanav_pipeline: 1
name: cohan_velobs
description: CoHAN for crowds - VelObs only, the nearest visible humans as constant-velocity bands
rate_hz: 10
robot: {profile: pr2_diff}
nodes:
  global_costmap:
    kind: costmap
    layers:
      - {plugin: static_map, params: {map: ../maps/laas_adream.yaml}}
      - {plugin: inflation, params: {inflation_radius: 0.6, cost_scaling_factor: 5.0}}
      # static humans (the policy's marks of the previous cycle). body: the disc where the robot
      # would touch one is inscribed (253), so no global path runs through a standing person
      # (hanav; in CoHAN the Gaussian peaks at 150 and the laser does not see humans).
      - {plugin: human_safety, params: {body: true}}
      - {plugin: human_visibility}
  global_planner: {plugin: astar, inputs: {costmap: global_costmap}}
  local_costmap:
    kind: costmap
    params: {rolling_window: true, width: 10, height: 10, resolution: 0.05}
    layers:
      - {plugin: static_map, params: {map: ../maps/laas_adream.yaml}}
      - {plugin: inflation, params: {inflation_radius: 0.4}}
      - {plugin: human_safety, params: {body: true}}
      - {plugin: human_visibility}
  # The situation assessment (mission_spec.md §3): human states, visible candidates, the mode, the
  # bands (the two nearest visible non-static humans), the predictor per band, the backoff.
  modes:
    kind: mode_policy
    plugin: cohan_modes
    inputs: {costmap: local_costmap, path: global_planner}
    params: {dual_band_predictor: velocity, velobs_predictor: velocity, allowed_modes: [SingleBand, VelObs]}
  # CoHAN's four predictors (mission_spec.md §4). Each human gets the mode policy's predictor
  # (dual_band_predictor / velobs_predictor), else the band planner's `predictor` (try
  # --set pipeline.nodes.local_planner.params.predictor=goal), else `default: velocity`.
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
    inputs: {costmap: local_costmap, path: global_planner, modes: modes, predictions: predictions}
    params:
      dt_ref: 0.3
      dt_hysteresis: 0.1
      max_samples: 100
      inner_iterations: 5
      outer_iterations: 4
      penalty_epsilon: 0.1
      # the bands are the mode policy's (human_bands applies only without one)
    solver: {plugin: lm}
    terms:
      # the robot (teb_baseline)
      - {plugin: velocity}
      - {plugin: acceleration}
      - {plugin: acceleration_start}
      - {plugin: kinematics_diff_drive}
      - {plugin: time_optimal}
      - {plugin: obstacle, adaptive_weight: true, params: {min_obstacle_dist: 0.1}}
      - {plugin: dynamic_obstacle, params: {min_obstacle_dist: 0.3}}   # humans without a band; CoHAN PR2 min_obstacle_dist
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
