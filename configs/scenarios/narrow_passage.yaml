# Narrow passage (CoHAN paper, IROS 2021: §IV-D, Table I; "similar to the one in" the HATEB paper,
# RO-MAN 2020): two obstacles leave a gap the robot and a human can use at the same time only with
# care, and the human comes through it from the other side. Each agent's goal is behind the other.
#
# Geometry: a 13 m x 8 m room. Two 2 m deep blocks at x 5.5..7.5 fill the room above and below a
# 1.7 m gap (y 3.15..4.85). The robot (0.68 m wide) and the human (0.6 m) together take 1.28 m, so
# passing each other in the gap leaves about 0.2 m on each side: possible, but only by slowing down
# and keeping to one side. The robot drives 9 m along y = 4 (Table I: 9.7 m path); the human walks
# the other way 0.2 m to the side of that line.
hanav_scenario: 1
name: narrow_passage
description: Robot and human pass each other in a 1.7 m gap between two obstacles.

world:
  geometry:
    bounds: [[0, 0], [13, 8]]
    resolution: 0.05
    boxes:
      - {center: [6.5, 1.575], size: [2.0, 3.15]}   # y 0 .. 3.15
      - {center: [6.5, 6.425], size: [2.0, 3.15]}   # y 4.85 .. 8

robot:
  profile: pr2                  # holonomic, as CoHAN's PR2 (Table I: the same for every pipeline)
  start: [2.0, 4.0, 0.0]
  goal: [11.0, 4.0, 0.0]

humans:
  - id: 1
    model: conflict_aware
    start: [12.0, 4.2, 3.14159]
    goal: [1.0, 4.2, 3.14159]
    speed: 1.0
    params: {attitude: cooperative}

run:
  pipeline: ../pipelines/teb_baseline.yaml
  sim_dt: 0.05
  timeout: 60.0                 # ~13 s unhindered; the paper's HATEB took 18 s
  seed: 1
  perception:                   # a tracker with a little noise: repetitions differ
    position_noise: 0.03
    velocity_noise: 0.05

expect:
  success: true
  collisions: 0
  human_reached_goal: [1]
