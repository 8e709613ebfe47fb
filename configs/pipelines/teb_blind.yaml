# A lower bound: the same TEB as teb_baseline.yaml but blind to humans (no dynamic_obstacle term,
# humans are not in the costmap either). Every difference between this row and teb_baseline's in a
# table is what treating humans as moving obstacles buys, and what the CoHAN pipeline (cohan.yaml:
# human bands, social terms, modes) adds on top.
hanav_pipeline: 1
name: teb_blind
description: TEB that does not consider humans at all (a lower bound for the baseline)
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
  driver: {plugin: sim_base, inputs: {command: local_planner}}
