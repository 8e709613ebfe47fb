# Pillar corridor (CoHAN paper, IROS 2021: §IV-C, Fig. 7(b), Table I): a corridor with pillars along
# one wall; beside each pillar there is room for one agent only, between pillars there is room for
# two. The human comes the other way, so one of them has to wait behind a pillar for the other (the
# paper: the robot's velocity "almost reaches zero ... as the robot has to wait behind the pillar").
#
# Geometry: a corridor 23 m long and 2.0 m wide. Four pillars of radius 0.45 m stand against the
# bottom wall (centres at y 0.45, x 5, 9, 13, 17), leaving a 1.1 m gap beside each: enough for the
# robot (0.68 m) or the human (0.6 m), not for both (1.28 m). Between pillars the full 2.0 m is free,
# so the robot can step into the 3.1 m bay behind a pillar and let the human by. The robot drives
# 19 m (Table I: 19.1 m path); the two meet near the second pillar.
hanav_scenario: 1
name: pillar_corridor
description: Robot and human meet in a corridor whose pillars leave room for one agent at a time.

world:
  geometry:
    bounds: [[0, 0], [23, 2.0]]
    resolution: 0.05
    circles:
      - {center: [5.0, 0.45], radius: 0.45}
      - {center: [9.0, 0.45], radius: 0.45}
      - {center: [13.0, 0.45], radius: 0.45}
      - {center: [17.0, 0.45], radius: 0.45}

robot:
  profile: pr2                  # holonomic, as CoHAN's PR2 (Table I: the same for every pipeline)
  start: [1.5, 1.2, 0.0]
  goal: [20.5, 1.2, 0.0]

humans:
  - id: 1
    model: conflict_aware
    start: [21.5, 1.4, 3.14159]
    goal: [0.8, 1.4, 3.14159]
    speed: 1.0
    params: {attitude: cooperative}

run:
  pipeline: ../pipelines/teb_baseline.yaml
  sim_dt: 0.05
  timeout: 100.0                # ~27 s unhindered; the paper's HATEB took 31 s
  seed: 1
  perception:                   # a tracker with a little noise: repetitions differ
    position_noise: 0.03
    velocity_noise: 0.05

expect:
  success: true
  collisions: 0
  human_reached_goal: [1]
