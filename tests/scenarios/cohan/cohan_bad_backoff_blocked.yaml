# CoHAN bad-input behaviour test: a backoff pose that is itself blocked. The robot starts near the
# closed end of a 1.1 m dead-end corridor (x 0..6; the map border closes it at x = 0) with its goal in
# the room beyond the open end; a cooperative `conflict_aware` human (InHuS-like) walks in towards the
# dead end, comes up to the robot and waits for it (it never steps aside and cannot pass). Left and
# right are walls at every distance searched behind the robot, and behind it is the end wall, so the
# backoff finds no free pose. Expected (cohan_modes README, "Behaviour on bad input"): DualBand, stuck
# beside the still human (VelObs), Backoff with "left, right and behind are blocked, waiting in place"
# (hateb_scenarios_test `CohanBadInput` checks the event), backoff_timeout (30 s) ends it, the robot
# is stuck again; the run ends on its timeout: success false,
# no contact, the robot keeps its distance, the mode always one of the four, commands within the limits.
#
# obstacle_sigma 0.1 (default 0.2): with the default wall force a human standing between the walls
# of the 1.1 m corridor oscillates sideways (vy +-0.15 m/s, 0.2 s period) and the tracker may report
# it as walking (> moving_speed 0.1 m/s). Measured 2026-12-17 from the start (1.0, 3.0): the stuck
# detection never fired, the test never reached Backoff and the robot hit a wall; from this start
# with today's planner the default reaches Backoff too (2026-12-24), but 0.1 keeps the human still.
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
  start: [0.9, 3.0, 0.0]          # 0.56 m of floor behind its footprint; from 1.0 (0.66 m) the robot,
                                  # stuck a little farther in, found the step behind free (2026-12-24)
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
  timeout: 40.0                   # Backoff from ~7 s; its 30 s timeout falls inside the run
  seed: 1

expect:
  success: false
  collisions: 0
  min_human_distance: 0.8
  modes_visited: [DualBand, VelObs, Backoff, SingleBand, VelObs]
