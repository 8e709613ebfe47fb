# CoHAN bad-input behaviour test: a tracker that stops reporting. The robot is 2.5 m into a 1.1 m
# corridor (x 5..14, y 2.45..3.55) with a 1.2 m side alcove in its upper wall (x 10..11.2). A `scripted`
# human (does not react) walks in from the far end and stands in the corridor 2 m ahead of the robot
# from 3 s to 14 s: the robot plans with its band (DualBand), is stuck beside the still human
# (VelObs) and backs off (Backoff, steps behind: no side is free in the corridor). At 14 s the human
# walks into the alcove; the upper wall hides it from the robot (occlusion), so the simulated tracker
# stops reporting the stuck human while it is still far away (5.8 m at 14.5 s). Expected (cohan_modes README, "Behaviour
# on bad input"): the vanished stuck human ends the backoff (after stuck_lost_after, 1 s); the policy
# returns to SingleBand (no stale band), the robot drives through and reaches its goal; when it passes
# the alcove the forgotten human is seen again (as a new, static one) without trouble. No contact.
# Control: with `--set run.perception.occlusion=false` the human stays tracked and the robot waits in
# Backoff until backoff_timeout (30 s) and the run times out.
hanav_scenario: 1
name: cohan_bad_tracker_stops
description: The stuck human steps into a side alcove, out of the tracker's sight, while the robot backs off.

world:
  geometry:
    bounds: [[0, 0], [18, 6]]
    resolution: 0.05
    boxes:
      - {center: [9.5, 1.225], size: [9.0, 2.45]}    # below the corridor: x 5..14, y 0..2.45
      - {center: [7.5, 4.775], size: [5.0, 2.45]}    # above it, x 5..10
      - {center: [12.6, 4.775], size: [2.8, 2.45]}   # above it, x 11.2..14 (alcove x 10..11.2)

robot:
  profile: pr2
  start: [7.5, 3.0, 0.0]
  goal: [16.5, 3.0, 0.0]

humans:
  - id: 1
    model: scripted
    start: [12.5, 3.0, 3.14159]
    waypoints: [[9.5, 3.0], [10.6, 3.0], [10.6, 5.0]]   # up to the robot, then back and into the alcove
    pauses: [{at: 3.0, duration: 11.0}]                 # stands at (9.5, 3) from 3 s to 14 s
    speed: 1.0

run:
  pipeline: ../../../configs/pipelines/cohan.yaml
  sim_dt: 0.05
  timeout: 40.0                   # goal reached at 37.4 s (2026-12-24)
  seed: 1

expect:
  success: true
  collisions: 0
  min_human_distance: 0.8
  modes_visited: [DualBand, VelObs, Backoff, SingleBand]
  human_reached_goal: [1]
