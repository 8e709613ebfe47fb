# Open-space crossing (human-bands issue #8): a human walks across the robot's way at a right angle
# in a large free hall, so that they would meet if neither gave way. The human is `scripted`: it
# walks straight to its goal and does not react, so all avoidance is the robot's. With `hateb_local`
# the planner still plans a band for the human (the cooperative plan of HATEB), which bends away
# from the robot's, and keeps the robot's disc at least min_human_robot_dist (0.6 m) from the
# human's; teb_baseline passes closer. (An `ideal` human, which walks its planned band, drifts with
# it here: the constant-velocity prediction follows each new velocity. See wide_corridor.yaml.)
#
# Geometry: a 16 m x 12 m empty hall. The robot drives 9 m along +x at y = 6; the human starts 5.5 m
# to the side of the robot's line, 3.5 m ahead of the robot, and walks 10.5 m along +y. At 0.7 m/s
# and 1.0 m/s both would reach the crossing point (6.5, 6) after about 5.5 s.
hanav_scenario: 1
name: open_space_crossing
description: A human crosses the robot's way at a right angle in a large free hall.

world:
  geometry:
    bounds: [[0, 0], [16, 12]]
    resolution: 0.05

robot:
  profile: pr2_diff
  start: [3.0, 6.0, 0.0]
  goal: [12.0, 6.0, 0.0]

humans:
  - id: 1
    model: scripted
    start: [6.5, 0.5, 1.5708]
    goal: [6.5, 11.0, 1.5708]
    speed: 1.0

run:
  pipeline: ../pipelines/teb_baseline.yaml
  sim_dt: 0.05
  timeout: 60.0
  seed: 1

expect:
  success: true
  collisions: 0
  min_human_distance: 1.0       # centre to centre
  human_reached_goal: [1]
