# CoHAN behaviour test (door crossing, CoHAN paper §IV-A, Figs. 3-4): configs/scenarios/
# door_crossing_away.yaml with the cohan pipeline (the geometry is explained there). The robot steps
# aside at the door for the walking human (id 1), then passes the standing human (id 2) in the
# opening, keeping CoHAN's clearance (dynamic_obstacle min_obstacle_dist 0.3 m: 0.34 + 0.3 + 0.3 =
# 0.94 m centre to centre; the band's penalty is soft, so a little less at the closest).
# He has his back to the door, so the way above him is behind him (the human_visibility layer): the
# robot takes the longer way below him, in front of him, as the paper's Fig. 4.
# Measured, seed 1 (no perception noise, so every seed gives this run):
# closest 0.912 m (human 2; human 1: 1.00 m), goal at 24.5 s, path 13.57 m (2026-12-24, after A*'s
# exact ties; before: 0.913 m, 23.8 s, 13.24 m).
# tests/scenarios/hateb_scenarios_test.cpp (CohanDoorCrossing) runs this file and its twin and checks
# the side each passes him on and that the run with his back turned is the longer one.
hanav_scenario: 1
name: cohan_door_crossing_away
description: Door crossing, then a standing human in an opening who has his back to the robot as it enters the room.

world:
  geometry:
    bounds: [[0, 0], [13, 8]]
    resolution: 0.05
    boxes:
      - {center: [6.0, 2.75], size: [0.2, 5.5]}     # wall below the door: y 0 .. 5.5
      - {center: [6.0, 7.25], size: [0.2, 1.5]}     # wall above the door: y 6.5 .. 8
      - {center: [9.5, 0.8], size: [1.6, 1.6]}      # partition below the opening: y 0 .. 1.6
      - {center: [9.5, 6.2], size: [1.6, 3.6]}      # partition above the opening: y 4.4 .. 8

robot:
  profile: pr2
  start: [2.0, 6.0, 0.0]
  goal: [12.0, 1.6, 0.0]

humans:
  - id: 1
    model: scripted
    start: [10.8, 3.9, 3.14159]
    waypoints: [[9.5, 3.9], [7.0, 6.0], [5.0, 6.0], [1.5, 7.3]]
    speed: 0.9
  - id: 2
    model: static
    start: [9.5, 3.0, -0.79]     # back to the door

run:
  pipeline: ../../../configs/pipelines/cohan.yaml
  sim_dt: 0.05
  timeout: 60.0                 # ~17 s unhindered
  seed: 1

expect:
  success: true
  collisions: 0
  min_human_distance: 0.9       # measured 0.912
  modes_visited: [DualBand]
  modes_not_visited: [VelObs, Backoff]
  human_reached_goal: [1]
