# Narrow corridor with an insisting human (issue #10; the demo): the robot is 3 m into
# the 1.1 m corridor when the InHuS-like human enters 4 m ahead of it, walks up and waits in front of it
# (cooperative: it does not step aside). The robot cannot pass: it plans with the human's band and
# backs out of the corridor in front of him (DualBand), is stuck at its mouth (VelObs), backs off to
# the side of the room (Backoff), lets the human pass, and completes; no contact, the human reaches its goal.
# tests/scenarios/cohan/cohan_narrow_corridor_insisting.yaml is this file with the modes checked (keep them alike).
# Geometry as configs/scenarios/narrow_corridor.yaml (corridor x 5..14, y 2.45..3.55).
hanav_scenario: 1
name: narrow_corridor_insisting
description: The robot is inside a 1.1 m corridor when a human enters and insists; the robot backs off.

world:
  geometry:
    bounds: [[0, 0], [20, 6]]
    resolution: 0.05
    boxes:
      - {center: [9.5, 1.225], size: [9.0, 2.45]}   # below the corridor: y 0 .. 2.45
      - {center: [9.5, 4.775], size: [9.0, 2.45]}   # above the corridor: y 3.55 .. 6

robot:
  profile: pr2                  # holonomic, as CoHAN's PR2
  start: [8.0, 3.0, 0.0]
  goal: [18.0, 3.0, 0.0]

humans:
  - id: 1
    model: conflict_aware
    start: [12.0, 3.0, 3.14159]
    goal: [1.0, 3.0, 3.14159]
    speed: 1.0
    params: {attitude: cooperative}

run:
  pipeline: ../pipelines/cohan.yaml     # the demo also runs teb_baseline (46.8 s, cohan 47.8 s)
  sim_dt: 0.05
  timeout: 90.0
  seed: 1
  perception:
    position_noise: 0.03
    velocity_noise: 0.05

expect:
  success: true
  collisions: 0
  human_reached_goal: [1]
