# CoHAN bad-input behaviour test: a backoff pose that is itself blocked. The robot starts near the
# closed end of a 1.1 m dead-end corridor (x 0..6; the map border closes it at x = 0) with its goal in
# the room beyond the open end; a cooperative `conflict_aware` human (InHuS-like) walks in towards the
# dead end, comes up to the robot and waits for it (it never steps aside and cannot pass). Left and
# right are walls at every distance searched behind the robot, and behind it is the end wall, so the
# backoff finds no free side. Expected (cohan_modes README, "Behaviour on bad input"): DualBand, stuck
# beside the still human (VelObs), Backoff with both sides blocked: the step behind, into the 0.66 m
# of floor left (measured: "to (0.52, 3.00) behind" at 7.1 s), and waiting there;
# backoff_timeout (30 s) ends it, the robot is stuck again; the run ends on its timeout: success false,
# no contact, the robot keeps its distance, the mode always one of the four, commands within the limits.
#
# obstacle_sigma 0.1 (default 0.2): with the default wall force the human, standing between the walls
# of the 1.1 m corridor, oscillates sideways (vy +-0.15 m/s, 0.2 s period), the tracker reports it as
# walking (> moving_speed 0.1 m/s), the stuck detection never fires and the test never reaches Backoff
# (see the report of this test's issue; with the default and this start the robot also hits a wall).
hanav_scenario: 1
name: cohan_bad_backoff_blocked
description: A human blocks the robot at the end of a dead-end corridor; no backoff pose is free.

world:
  geometry:
    bounds: [[0, 0], [12, 6]]
    resolution: 0.05
    boxes:
      - {center: [3.0, 1.225], size: [6.0, 2.45]}   # below the dead end: x 0..6, y 0..2.45
      - {center: [3.0, 4.775], size: [6.0, 2.45]}   # above it: y 3.55..6

robot:
  profile: pr2
  start: [1.0, 3.0, 0.0]          # 0.66 m of floor behind its footprint
  goal: [10.5, 3.0, 0.0]          # in the room beyond the open end

humans:
  - id: 1
    model: conflict_aware
    start: [5.5, 3.0, 3.14159]    # inside the corridor, near its open end
    goal: [0.5, 3.0, 3.14159]     # the dead end, behind the robot: it walks up and waits
    speed: 1.0
    params: {attitude: cooperative, obstacle_sigma: 0.1}

run:
  pipeline: ../../../configs/pipelines/cohan.yaml
  sim_dt: 0.05
  timeout: 40.0                   # Backoff from 7.1 s; its 30 s timeout falls inside the run
  seed: 1

expect:
  success: false
  collisions: 0
  min_human_distance: 0.8
  modes_visited: [DualBand, VelObs, Backoff, SingleBand, VelObs]
