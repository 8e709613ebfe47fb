# CoHAN behaviour test (door crossing, CoHAN paper §IV-A, Figs. 3-4): configs/scenarios/
# door_crossing_away.yaml with the cohan pipeline. The robot gives the 1.0 m door to the scripted
# walking human (see cohan_door_crossing.yaml), then passes a standing human (id 2, `static`, at
# (9, 1.5)) who has his back to the door, keeping CoHAN's safety distance: 1.24 m centre to centre
# = footprint 0.34 + human 0.3 + 0.6 m clearance (dynamic_obstacle min_obstacle_dist).
# Measured, seed 1 (no perception noise, so every seed gives this run): the same run as
# cohan_door_crossing_facing.yaml, step for step (steps.csv byte-identical): round him on the door
# side (y 3.13 at x = 9), closest 1.33 m at (10.24, 1.97), goal at 26.2 s, path 11.575 m.
# Not expressed here, and not what the run does: "takes the longer route that stays in his sight
# when he faces away" (Fig. 4). The expect keys hold no path length or passing side; and the
# human_visibility layer's half-disc is cut off at the same 1.254 m as human_safety's full disc, so
# his heading changes costs only within 1.254 m of him, which this run never comes (the band keeps
# 0.6 m clearance = 1.24 m, and sees only lethal cells): both headings give the same run. The route
# taken passes behind him (37 % of the time within 2 m of him is in his rear half-plane; facing: 63 %).
hanav_scenario: 1
name: cohan_door_crossing_away
description: Door crossing, then a standing human who has his back to the robot as it enters.

world:
  geometry:
    bounds: [[0, 0], [12, 8]]
    resolution: 0.05
    boxes:
      - {center: [6.0, 1.75], size: [0.2, 3.5]}     # wall below the door: y 0 .. 3.5
      - {center: [6.0, 6.25], size: [0.2, 3.5]}     # wall above the door: y 4.5 .. 8

robot:
  profile: pr2_diff
  start: [2.0, 4.0, 0.0]
  goal: [10.5, 0.8, 0.0]

humans:
  - id: 1
    model: scripted
    start: [11.0, 4.2, 3.14159]
    waypoints: [[7.0, 4.0], [5.0, 4.0], [1.5, 5.5]]
    speed: 0.9
  - id: 2
    model: static
    start: [9.0, 1.5, -0.69]     # back to the door

run:
  pipeline: ../../../configs/pipelines/cohan.yaml
  sim_dt: 0.05
  timeout: 60.0                 # ~14 s unhindered
  seed: 1

expect:
  success: true
  collisions: 0
  min_human_distance: 1.24      # measured 1.328 m (human 2; human 1: 1.413 m)
  modes_visited: [DualBand]
  modes_not_visited: [Backoff]
  human_reached_goal: [1]
