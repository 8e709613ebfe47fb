# CoHAN bad-input behaviour test: a goal inside an obstacle. The loader refuses a goal whose footprint
# disc holds a lethal cell ("the robot's goal ... is inside an obstacle"), so the goal here is the free
# centre of a closed box: four walls enclose a 1.2 m square interior around it, nothing can get in.
# No path exists; a human walks past on the robot's side so the policy still has someone to assess.
# Expected: the global planner finds no path, the robot does not drive into the walls, the mode stays
# defined, commands within the pr2 limits; the run ends on its timeout: success false, no contact.
hanav_scenario: 1
name: cohan_bad_goal_in_obstacle
description: The goal lies inside a closed box of walls; there is no path to it.

world:
  geometry:
    bounds: [[0, 0], [12, 6]]
    resolution: 0.05
    walls:                        # a closed box around the goal (8, 3): interior x 7.4..8.6, y 2.4..3.6
      - {from: [7.3, 2.3], to: [8.7, 2.3], thickness: 0.2}
      - {from: [8.7, 2.3], to: [8.7, 3.7], thickness: 0.2}
      - {from: [8.7, 3.7], to: [7.3, 3.7], thickness: 0.2}
      - {from: [7.3, 3.7], to: [7.3, 2.3], thickness: 0.2}

robot:
  profile: pr2
  start: [2.0, 3.0, 0.0]
  goal: [8.0, 3.0, 0.0]           # free, but enclosed

humans:
  - id: 1
    model: conflict_aware
    start: [11.0, 1.0, 3.14159]
    goal: [1.0, 1.0, 3.14159]
    speed: 1.0
    params: {attitude: cooperative}

run:
  pipeline: ../../../configs/pipelines/cohan.yaml
  sim_dt: 0.05
  timeout: 30.0
  seed: 1

expect:
  success: false
  collisions: 0
  human_reached_goal: [1]
