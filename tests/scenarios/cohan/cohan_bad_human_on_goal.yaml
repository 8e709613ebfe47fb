# CoHAN bad-input behaviour test: a human standing on the goal. A `scripted` human (does not react)
# walks onto the robot's goal before the robot gets there and stands on it for the rest of the run, so
# the goal cannot be reached without contact (robot 0.34 m + human 0.3 m, far more than the goal
# tolerance). Expected (cohan_modes README, "Behaviour on bad input"): the robot drives up, stops short
# of the human, is stuck beside a still human (VelObs), backs off to a free side (Backoff, arrival not
# reportable) and waits; the run ends on its timeout: success false, no contact, the mode always one
# of the four, commands within the pr2 limits. (A `static` human on the goal from t = 0 is a
# different case: the human layers' body puts the goal in a cost-253 disc, the global planner finds
# no path to it every cycle, status no_solution, and the robot never moves, whichever way he faces.)
hanav_scenario: 1
name: cohan_bad_human_on_goal
description: A human walks onto the robot's goal and stands there for the rest of the run.

world:
  geometry:
    bounds: [[0, 0], [12, 6]]
    resolution: 0.05

robot:
  profile: pr2
  start: [2.0, 3.0, 0.0]
  goal: [8.0, 3.0, 0.0]

humans:
  - id: 1
    model: scripted
    start: [10.0, 3.0, 3.14159]
    waypoints: [[8.0, 3.0]]       # the robot's goal; it stands there from 4 s on
    speed: 0.5

run:
  pipeline: ../../../configs/pipelines/cohan.yaml
  sim_dt: 0.05
  timeout: 40.0
  seed: 1

expect:
  success: false
  collisions: 0
  min_human_distance: 0.8
  modes_visited: [VelObs, Backoff]
