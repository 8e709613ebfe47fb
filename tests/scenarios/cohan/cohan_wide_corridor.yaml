# CoHAN behaviour test (issue #10): configs/scenarios/wide_corridor.yaml with the cohan pipeline; the
# ideal human walks the band the planner plans for it. Room to pass: no Backoff, 1 m kept.
# Measured 2026-12-24: goal at 31.05 s, closest 1.40 m; DualBand from 4.7 s, and at 14.5 s 0.5 s of
# VelObs: the two slow to a near stop face to face (the robot moves < 0.4 m from 8 to 11 s) and the
# stuck test fires once. That stall is there with the A* of before too (30.95 s, no VelObs); which
# side of the stuck threshold it ends on changes with a 1 cm shift of the start (none at
# y = 1.73, 1.74, 1.76, 1.77), so VelObs is not excluded here.
hanav_scenario: 1
name: cohan_wide_corridor
description: Robot and an ideal human cross each other in a 3.5 m wide corridor.

world:
  geometry:
    bounds: [[0, 0], [20, 3.5]]
    resolution: 0.05

robot:
  profile: pr2_diff
  start: [1.5, 1.75, 0.0]
  goal: [17.5, 1.75, 0.0]

humans:
  - id: 1
    model: ideal
    start: [18.5, 1.75, 3.14159]
    goal: [2.5, 1.75, 3.14159]
    speed: 1.0

run:
  pipeline: ../../../configs/pipelines/cohan.yaml
  sim_dt: 0.05
  timeout: 80.0                 # ~23 s unhindered
  seed: 1

expect:
  success: true
  collisions: 0
  min_human_distance: 1.0
  modes_visited: [DualBand]
  modes_not_visited: [Backoff]
  human_reached_goal: [1]
