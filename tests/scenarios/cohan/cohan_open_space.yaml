# CoHAN behaviour test (issue #10): configs/scenarios/open_space.yaml with the cohan pipeline. There is
# room to give way early, so the policy never needs VelObs or Backoff, and the robot keeps at least
# 1 m from the human (the paper's HATEB: 1.29 m). Run by ctest (tests/scenarios/CMakeLists.txt).
hanav_scenario: 1
name: cohan_open_space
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
  pipeline: ../../../configs/pipelines/cohan.yaml
  sim_dt: 0.05
  timeout: 60.0                 # ~13 s at 0.7 m/s; the paper's HATEB took 16 s
  seed: 1
  perception:                   # a tracker with a little noise: repetitions differ
    position_noise: 0.03
    velocity_noise: 0.05

expect:
  success: true
  collisions: 0
  min_human_distance: 1.0
  modes_visited: [DualBand]
  modes_not_visited: [VelObs, Backoff]
  human_reached_goal: [1]
