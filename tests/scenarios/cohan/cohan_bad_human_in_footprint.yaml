# CoHAN bad-input behaviour test: humans appearing inside the robot's footprint (a tracker ghost of the
# robot, or a person "teleported" onto it). Human 1 (`static`) stands on the robot's start from t = 0;
# human 2 (`scripted`) appears at t = 7 s exactly where the robot is at that moment (robot at
# (5.80, 3.49) in this run, seed 1, no noise; re-measured 2026-12-24) and walks off ahead of it to the lower right. Expected
# (cohan_modes README, "Behaviour on bad input"): a human inside the footprint is ignored (no candidate,
# no band; reason "human N inside the robot footprint: ignored"); once outside it is assessed normally
# (human 2 ahead: DualBand). The two overlaps are created by the input and each counts as one contact,
# so `success` is false by definition (metrics: success needs no collision) although the robot reaches
# its goal (end "goal reached"); it must add no contact of its own: collisions <= 2.
hanav_scenario: 1
name: cohan_bad_human_in_footprint
description: Humans appear inside the robot's footprint, at the start and in mid-run.

world:
  geometry:
    bounds: [[0, 0], [12, 6]]
    resolution: 0.05

robot:
  profile: pr2
  start: [2.0, 3.0, 0.0]
  goal: [10.0, 3.0, 0.0]

humans:
  - id: 1
    model: static
    start: [2.0, 3.0, 1.5708]     # on the robot's start, from t = 0
  - id: 2
    model: scripted
    start: [5.80, 3.49, -0.4]     # where the robot is at t = 7 s
    start_time: 7.0
    waypoints: [[11.5, 1.0]]
    speed: 1.0

run:
  pipeline: ../../../configs/pipelines/cohan.yaml
  sim_dt: 0.05
  timeout: 30.0
  seed: 1

expect:
  success: false                  # the input's two contacts; the end reason says "goal reached"
  collisions: 2
  modes_visited: [SingleBand, DualBand]
  human_reached_goal: [2]
