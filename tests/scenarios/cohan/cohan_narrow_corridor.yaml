# CoHAN behaviour test (issue #10): configs/scenarios/narrow_corridor.yaml with the cohan pipeline: the
# robot gives the 1.1 m corridor to the InHuS-like human and completes with no contact. The issue asks
# for DualBand -> VelObs -> Backoff with an insisting human: that is cohan_narrow_corridor_insisting.yaml;
# here the robot meets the human early and retreats in DualBand (the human band pushes it back).
hanav_scenario: 1
name: cohan_narrow_corridor
description: Robot and human meet at a 1.1 m corridor; the robot gives way and lets the human pass.

world:
  geometry:
    bounds: [[0, 0], [20, 6]]
    resolution: 0.05
    boxes:
      - {center: [9.5, 1.225], size: [9.0, 2.45]}   # below the corridor: y 0 .. 2.45
      - {center: [9.5, 4.775], size: [9.0, 2.45]}   # above the corridor: y 3.55 .. 6

robot:
  profile: pr2                  # holonomic, as CoHAN's PR2 (Table I: the same for every pipeline)
  start: [2.0, 3.0, 0.0]
  goal: [18.0, 3.0, 0.0]

humans:
  - id: 1
    model: conflict_aware
    start: [17.0, 3.0, 3.14159]
    goal: [1.0, 3.0, 3.14159]
    speed: 1.0
    params: {attitude: cooperative}

run:
  pipeline: ../../../configs/pipelines/cohan.yaml
  sim_dt: 0.05
  timeout: 90.0                 # backing off and waiting take time (paper: 48 s)
  seed: 1
  perception:                   # a tracker with a little noise: repetitions differ
    position_noise: 0.03
    velocity_noise: 0.05

expect:
  success: true
  collisions: 0
  modes_visited: [DualBand]
  human_reached_goal: [1]
