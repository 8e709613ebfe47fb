# Door crossing, static human with his back to the robot (CoHAN paper, IROS 2021: §IV-A, Figs. 3-4).
# A door two agents cannot cross together: a human walks through it from the other room while the
# robot approaches, so one of them has to wait on the side (the paper: the robot "waits on the side
# of the door ... until the human crosses"). The walking human is `scripted` (the paper's human was
# driven by a joystick and does not react to the robot). Then the robot meets the paper's second
# human, who stands still where the robot has to pass close to him.
#
# Geometry: a 13 m x 8 m floor split by a 0.2 m wall at x = 6 with a 1.0 m door (y 5.5..6.5). In the
# other room a 1.6 m thick partition at x = 8.7..10.3 leaves a 2.8 m opening (y 1.6..4.4), and the
# standing human (id 2) stands in its middle, at (9.5, 3.0): 1.1 m of floor on each side of him, so
# the robot (radius 0.34 m) passes him within about 1 m on either side, inside the reach of the human
# layers (1.254 m). The goal (12, 1.6) is below the opening: the way above him is the shorter one
# (with cohan the whole run is 13.34 m passing above him, 13.57 m passing below). He has his back to the door (yaw -0.79, down and to the right):
# the way above him is behind him, the way below in front of him. door_crossing_facing.yaml has him
# facing the door; the human_visibility layer is what tells the two apart (Fig. 4).
#
# The walking human (id 1) starts behind the partition, comes through the opening above the standing
# human, and walks through the door to (1.5, 7.3) at 0.9 m/s; he reaches the door about when the
# robot does. The robot sees him only once he is in line with the door (about 3.5 s in).
#
# The robot is the holonomic PR2 (profile `pr2`), as CoHAN's: it steps aside at the door.
hanav_scenario: 1
name: door_crossing_away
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
  pipeline: ../pipelines/cohan.yaml     # the baseline (teb_baseline) stops in front of the opening
  sim_dt: 0.05
  timeout: 60.0                 # ~17 s unhindered
  seed: 1

expect:
  success: true
  collisions: 0
  human_reached_goal: [1]
