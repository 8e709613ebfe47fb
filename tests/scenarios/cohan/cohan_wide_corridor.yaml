# CoHAN behaviour test (issue #10): configs/scenarios/wide_corridor.yaml with the cohan pipeline; the
# ideal human walks the band the planner plans for it. Room to pass: DualBand at most, 1 m kept.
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
  modes_not_visited: [VelObs, Backoff]
  human_reached_goal: [1]
