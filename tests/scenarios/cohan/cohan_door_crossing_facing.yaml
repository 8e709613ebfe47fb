# CoHAN behaviour test (door crossing, CoHAN paper §IV-A, Figs. 3-4): configs/scenarios/
# door_crossing_facing.yaml with the cohan pipeline. The robot gives the 1.0 m door to the scripted
# walking human (see cohan_door_crossing.yaml), then passes a standing human (id 2, `static`, at
# (9, 1.5)) who faces the door, keeping CoHAN's safety distance: 1.24 m centre to centre = footprint
# 0.34 + human 0.3 + 0.6 m clearance (dynamic_obstacle min_obstacle_dist).
# Measured, seed 1 (no perception noise, so every seed gives this run): the door part as in
# cohan_door_crossing (closest to the walking human 1.41 m, through the door at 15.5 s); in the room
# the robot goes round the standing human on his door side (y 3.13 at x = 9, 1.6 m above him), never
# through the 1.2 m gap between him and the bottom wall, and reaches the goal from his right: closest
# 1.33 m at (10.24, 1.97), goal at 26.2 s, path 11.575 m (6.20 m of it beyond the door). VelObs for
# the last 0.7 s ("stuck behind human 2 at 1.8 m": the goal is 1.65 m from him), not claimed.
# This run is identical, step for step, to cohan_door_crossing_away.yaml: see that file.
hanav_scenario: 1
name: cohan_door_crossing_facing
description: Door crossing, then a standing human who faces the robot as it enters the room.

world:
  geometry:
    bounds: [[0, 0], [12, 8]]
    resolution: 0.05
    boxes:
      - {center: [6.0, 1.75], size: [0.2, 3.5]}     # wall below the door: y 0 .. 3.5
      - {center: [6.0, 6.25], size: [0.2, 3.5]}     # wall above the door: y 4.5 .. 8

robot:
  profile: pr2_diff
  start: [2.0, 4.0, 0.0]
  goal: [10.5, 0.8, 0.0]

humans:
  - id: 1
    model: scripted
    start: [11.0, 4.2, 3.14159]
    waypoints: [[7.0, 4.0], [5.0, 4.0], [1.5, 5.5]]
    speed: 0.9
  - id: 2
    model: static
    start: [9.0, 1.5, 2.45]      # facing the door

run:
  pipeline: ../../../configs/pipelines/cohan.yaml
  sim_dt: 0.05
  timeout: 60.0                 # ~14 s unhindered
  seed: 1

expect:
  success: true
  collisions: 0
  min_human_distance: 1.24      # measured 1.328 m (human 2; human 1: 1.413 m)
  modes_visited: [DualBand]
  modes_not_visited: [Backoff]
  human_reached_goal: [1]
