# Wide corridor (CoHAN paper, IROS 2021: §IV-C, Fig. 7(c)): a corridor wide enough for the robot and
# a human to cross each other keeping safe distances. The human is the `ideal` model: it walks
# exactly the trajectory the planner predicts for it, the ideal case the paper uses here ("we use
# this planned human trajectory to control the human").
#
# Geometry: a corridor 20 m long and 3.5 m wide. The two agents start on its centre line 17 m apart,
# each with its goal 1 m short of the other's start: to cross they must both move aside, and 3.5 m
# leaves about 2.2 m of floor beyond their combined 1.28 m of width.
hanav_scenario: 1
name: wide_corridor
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
  pipeline: ../pipelines/teb_baseline.yaml
  sim_dt: 0.05
  timeout: 80.0                 # ~23 s unhindered
  seed: 1

expect:
  success: true
  collisions: 0
  min_human_distance: 0.8       # centre to centre: the corridor leaves room for a clear gap
  human_reached_goal: [1]
