# CoHAN behaviour test (door crossing, CoHAN paper §IV-A, Fig. 3): configs/scenarios/door_crossing.yaml
# with the cohan pipeline. A scripted human (he does not react) comes through a 1.0 m door that holds
# one agent; the robot must give him the door. Because he does not react, "no contact and he reaches
# his goal" means the robot yielded; min_human_distance says it did so at CoHAN's safety distance,
# 1.24 m centre to centre = footprint 0.34 + human 0.3 + 0.6 m clearance (human_robot_safety
# min_human_robot_dist: the walking human has a band). teb_baseline keeps only 1.11 m here.
# Measured, seed 1 (no perception noise, so every seed gives this run; the same run after the
# layers' body and cohan.yaml's dynamic_obstacle 0.3 m of 2026-12-17): DualBand on the walking human
# from 0.1 s; the robot stops 2.8 m before the door (x 3.2, t 5 s) as he reaches it (5.6 s), backs
# 0.7 m down and away from his way while he passes (closest 1.41 m at 8.05 s), resumes at 9.5 s and
# goes through the door at 15.5 s; goal at 23.65 s, path 10.97 m. It waits in front of the door, not
# beside it (the baseline waits beside it, against the wall at (5.0, 5.35)).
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
  min_human_distance: 1.24      # measured 1.413 m
  modes_visited: [DualBand]
  modes_not_visited: [VelObs, Backoff]
  human_reached_goal: [1]
