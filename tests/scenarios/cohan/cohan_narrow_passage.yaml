# CoHAN behaviour test (issue #10): configs/scenarios/narrow_passage.yaml with the cohan pipeline.
hanav_scenario: 1
name: cohan_narrow_passage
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
  pipeline: ../../../configs/pipelines/cohan.yaml
  sim_dt: 0.05
  timeout: 60.0                 # ~13 s unhindered; the paper's HATEB took 18 s
  seed: 1
  perception:                   # a tracker with a little noise: repetitions differ
    position_noise: 0.03
    velocity_noise: 0.05

expect:
  success: true
  collisions: 0
  modes_visited: [DualBand]
  human_reached_goal: [1]
