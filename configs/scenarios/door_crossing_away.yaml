# Door crossing, static human facing away (CoHAN paper, IROS 2021: §IV-A, Figs. 3-4).
# A door two agents cannot cross together: a human walks through it from the other room while the
# robot approaches, so one of them has to wait on the side (the paper: the robot "waits on the side
# of the door ... until the human crosses"). The walking human is `scripted` (the paper's human was
# driven by a joystick and does not react to the robot).
#
# Geometry: a 12 m x 8 m floor split by a 0.2 m wall at x = 6 with a 1.0 m door (y 3.5..4.5). The
# door holds the robot (0.68 m) or the human (0.6 m), not both (1.28 m). The robot starts 4 m in
# front of the door and its goal is in the other room, near the bottom wall, beside where the
# paper's second human stands. The walking human starts at the far side of that room in line with
# the door, so the robot can see him through it from the start, and reaches the door at about the
# time the robot does (5 m at 0.9 m/s vs 3.7 m at 0.7 m/s).
#
# The second human (`static`) stands at (9, 1.5), 1.2 m of floor between him and the bottom wall,
# facing away from the door: he cannot see the robot come in (the paper: the planner then prefers
# a longer path that stays in the human's sight, through the human_visibility layer).
hanav_scenario: 1
name: door_crossing_away
description: Door crossing, then a standing human who has his back to the robot as it enters.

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
    start: [9.0, 1.5, -0.69]     # back to the door

run:
  pipeline: ../pipelines/teb_baseline.yaml
  sim_dt: 0.05
  timeout: 60.0                 # ~14 s unhindered
  seed: 1

expect:
  success: true
  collisions: 0
  human_reached_goal: [1]
