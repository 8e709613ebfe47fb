# ADREAM (CoHAN paper, IROS 2021: §V, Fig. 8): the real LAAS-CNRS ADREAM ground floor where the
# paper's robot experiments ran (configs/maps/laas_adream.yaml, the map of the CoHAN navigation
# configuration). The robot drives the length of the 2 m wide corridor on the east side of the
# building while a person comes the other way: a corridor crossing on a real map, with the map's
# unknown cells and uneven walls.
#
# Geometry (map frame, origin (-5, -10), 0.05 m cells): the corridor runs north-south between the
# central block (east face at x = 9.5) and the outer wall (x = 11.5) from y = 3 to y = 12.5, with
# the open hall south of it (y -6..2) and north of it (y 13..19). The robot starts in the south
# hall at (10, -1) and drives 16 m north to (10.5, 15); the human (`conflict_aware`, cooperative)
# starts 1.5 m beyond the robot's goal and walks to the south hall, so they cross in the corridor.
hanav_scenario: 1
name: adream
description: Robot and human cross in the east corridor of the LAAS ADREAM map.

world:
  map: ../maps/laas_adream.yaml

robot:
  profile: pr2_diff
  start: [10.0, -1.0, 1.5708]
  goal: [10.5, 15.0, 1.5708]

humans:
  - id: 1
    model: conflict_aware
    start: [10.5, 16.5, -1.5708]
    goal: [9.5, 0.5, -1.5708]
    speed: 1.0
    params: {attitude: cooperative}

run:
  pipeline: ../pipelines/teb_baseline.yaml
  sim_dt: 0.05
  timeout: 100.0                # ~23 s unhindered
  seed: 1

expect:
  success: true
  collisions: 0
  human_reached_goal: [1]
