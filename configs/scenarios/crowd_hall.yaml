# Crowd hall (CoHAN paper, IROS 2021: §IV-C, Fig. 7(a)): the robot crosses a hall among a crowd of
# pedestrians (the paper used PedSim and ran the planner in VelObs mode there). Here 18
# `social_force` humans (Moussaïd et al. 2009) are drawn by `crowd:` from the run's seed: uniform
# starts and goals over the whole hall, desired speeds from N(1.34, 0.26) m/s (the desired-speed
# distribution of Helbing, Farkas and Vicsek, Nature 2000), and a new goal each time one arrives
# (`respawn`), so the hall stays busy.
#
# Geometry: a 24 m x 14 m hall with four pillars (radius 0.3 m) on a 8 m x 6 m grid. The robot
# crosses the hall lengthwise along its centre line (20 m); crowd humans are placed on free floor at
# least two radii clear of each other and of the robot's start.
hanav_scenario: 1
name: crowd_hall
description: The robot crosses a hall through a crowd of 18 social-force pedestrians.

world:
  geometry:
    bounds: [[0, 0], [24, 14]]
    resolution: 0.05
    circles:
      - {center: [8.0, 4.0], radius: 0.3}
      - {center: [8.0, 10.0], radius: 0.3}
      - {center: [16.0, 4.0], radius: 0.3}
      - {center: [16.0, 10.0], radius: 0.3}

robot:
  profile: pr2_diff
  start: [2.0, 7.0, 0.0]
  goal: [22.0, 7.0, 0.0]

crowd:
  count: 18
  model: social_force
  region: [[1.0, 1.0], [23.0, 13.0]]
  speed: {mean: 1.34, std: 0.26}
  respawn: true

run:
  pipeline: ../pipelines/teb_baseline.yaml
  sim_dt: 0.05
  timeout: 120.0                # ~29 s unhindered
  seed: 1

expect:
  success: true
  collisions: 0
