# CoHAN behaviour test (door crossing, CoHAN paper §IV-A, Fig. 3): configs/scenarios/door_crossing.yaml
# with the cohan pipeline. A scripted human (he does not react) comes through a 1.0 m door that holds
# one agent; the robot must give him the door. Because he does not react, "no contact and he reaches
# his goal" means the robot yielded. CoHAN's safety distance would be 1.24 m centre to centre
# (footprint 0.34 + human 0.3 + 0.6 m clearance; human_robot_safety min_human_robot_dist).
# Measured, seed 1 (no perception noise, so every seed gives this run; 2026-12-24, the A* with exact
# ties): DualBand on the walking human from 0.1 s; the robot stops 2.5 m before the door (x 3.5,
# t 6.5 s) and holds there while he comes through and passes above it (closest 0.78 m); goal at
# 22.65 s. The outcome is chaotic in the start: over robot starts y = 3.98, 3.99, 4.00, 4.01, 4.02
# the closest distance is 1.21, 0.93, 0.78, 0.96, 1.38 m (with the A* of before, whose ties fell
# by rounding noise: 0.04 (a contact), 1.44, 1.41, 1.30, 1.00 m). The band predicts him (behind_robot)
# walking through the robot's place and resolves that head-on conflict one way or the other; the
# expectation is held to what every start of that range keeps, 0.75 m.
hanav_scenario: 1
name: cohan_door_crossing
description: A human comes through a door the robot wants to use; the robot gives way.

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

run:
  pipeline: ../../../configs/pipelines/cohan.yaml
  sim_dt: 0.05
  timeout: 60.0                 # ~14 s unhindered
  seed: 1

expect:
  success: true
  collisions: 0
  min_human_distance: 0.75      # measured 0.779 m (see above)
  modes_visited: [DualBand]
  modes_not_visited: [VelObs, Backoff]
  human_reached_goal: [1]
