# Open space (CoHAN paper, IROS 2021: §IV-C, Fig. 7(d), Table I): a large free floor where the robot
# has room to avoid a human well in advance and to show its intention early. The robot and the
# human walk towards each other and each one's goal lies behind the other (the paper: "human and
# robot goals are behind the other agent"); the human is the InHuS-like `conflict_aware` model.
#
# Geometry: a 16 m x 12 m empty hall (walls only on its border, far from the agents). The robot
# starts 6 m from the bottom wall and drives 9 m along +x (Table I: 9.2 m path); the human starts
# 10 m ahead of it, 0.4 m to the side of the robot's line, so the two meet near the middle of the
# hall with 5.6 m of free floor on either side.
hanav_scenario: 1
name: open_space
description: Robot and human cross each other head-on in a large free hall.

world:
  geometry:
    bounds: [[0, 0], [16, 12]]
    resolution: 0.05

robot:
  profile: pr2                  # holonomic, as CoHAN's PR2 (Table I: the same for every pipeline)
  start: [3.0, 6.0, 0.0]
  goal: [12.0, 6.0, 0.0]

humans:
  - id: 1
    model: conflict_aware
    start: [13.0, 6.4, 3.14159]
    goal: [2.0, 6.4, 3.14159]
    speed: 1.0
    params: {attitude: cooperative}

run:
  pipeline: ../pipelines/teb_baseline.yaml
  sim_dt: 0.05
  timeout: 60.0                 # ~13 s at 0.7 m/s; the paper's HATEB took 16 s
  seed: 1
  perception:                   # a tracker with a little noise: repetitions differ
    position_noise: 0.03
    velocity_noise: 0.05

expect:
  success: true
  collisions: 0
  min_human_distance: 1.0       # centre to centre; there is room to keep well away (paper: 1.29 m)
  human_reached_goal: [1]
