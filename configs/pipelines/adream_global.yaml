# Global planning on the real LAAS ADREAM map: static map + inflation layers, A* planner, CSV log.
# Used by `hanav plan` (its `--help` example) and tests/unit/cli_test.cpp.
hanav_pipeline: 1
name: adream_global
description: Global costmap of the ADREAM lab and an A* path across it
rate_hz: 10
robot: {profile: pr2}
nodes:
  global_costmap:
    kind: costmap
    layers:
      - {plugin: static_map, params: {map: ../maps/laas_adream.yaml}}
      - {plugin: inflation, params: {inflation_radius: 0.6, cost_scaling_factor: 5.0}}
  global_planner:
    plugin: astar
    inputs: {costmap: global_costmap}
    params: {cost_factor: 3.0}
  log:
    plugin: run_log
    inputs: {plan: global_planner}
    params: {path: adream_plan.csv}   # relative to the working directory
