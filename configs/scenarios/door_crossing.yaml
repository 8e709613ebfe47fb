# Door crossing (CoHAN paper, IROS 2021: §IV-A, Fig. 3).
# A door two agents cannot cross together: a human walks through it from the other room while the
# robot approaches, so one of them has to wait on the side (the paper: the robot "waits on the side
# of the door ... until the human crosses"). The walking human is `scripted` (the paper's human was
# driven by a joystick and does not react to the robot).
#
# Geometry: a 12 m x 8 m floor split by a 0.2 m wall at x = 6 with a 1.0 m door (y 3.5..4.5). The
# door holds the robot (0.68 m) or the human (0.6 m), not both (1.28 m). The robot starts 4 m in
# front of the door and its goal is in the other room, near the bottom wall. The walking human starts at the far side of that room in line with
# the door, so the robot can see him through it from the start, and reaches the door at about the
# time the robot does (5 m at 0.9 m/s vs 3.7 m at 0.7 m/s).
#
# This file has only the walking human; door_crossing_facing.yaml and door_crossing_away.yaml have
# the paper's second, standing human too (Fig. 4), on a floor of their own.
hanav_scenario: 1
name: door_crossing
description: A human comes through a door the robot wants to use; the robot waits beside it.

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
  pipeline: ../pipelines/teb_baseline.yaml
  sim_dt: 0.05
  timeout: 60.0                 # ~14 s unhindered
  seed: 1

expect:
  success: true
  collisions: 0
  human_reached_goal: [1]
