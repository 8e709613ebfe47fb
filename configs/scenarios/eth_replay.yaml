# ETH replay: real pedestrians (BIWI Walking Pedestrians, ETH scene, Pellegrini et al. ICCV 2009;
# data/eth_ucy/README.md) walk past the robot as they were recorded, without reacting to it. A test
# of prediction and reaction among people who do not cooperate, in the spirit of the paper's crowd
# context (CoHAN paper, IROS 2021: §IV-C).
#
# Data: biwi_eth.txt from frame 4800 on (frames are 0.04 s apart, a sample every 10 frames): the
# first 20 people who appear after it, entering between 0.4 s and 16.8 s and gone by 21.2 s. Most
# walk along the data's x axis at y 4..7.
#
# Geometry: the recording has no obstacle map, so the floor is an empty 20 m x 13.5 m area; the
# transform (no rotation, shift by (5, 1.5)) puts every selected track on it (data x -3.1..13.5,
# y -0.5..10.8 become 1.9..18.5 and 1.0..12.3). The robot crosses the scene along x = 8, across
# the main flow (15 of the 20 tracks cross that line); its start and goal are more than 2.3 m from
# every recorded position.
hanav_scenario: 1
name: eth_replay
description: The robot crosses the flow of 20 replayed ETH pedestrians.

world:
  geometry:
    bounds: [[0, 0], [20, 13.5]]
    resolution: 0.05

robot:
  profile: pr2_diff
  start: [8.0, 0.8, 1.5708]
  goal: [8.0, 12.7, 1.5708]

replay:
  file: data/eth_ucy/biwi_eth.txt
  frame_period: 0.04
  start_frame: 4800
  transform: {translate: [5.0, 1.5], rotate: 0.0}
  max_humans: 20

run:
  pipeline: ../pipelines/teb_baseline.yaml
  sim_dt: 0.05
  timeout: 90.0                 # ~17 s unhindered
  seed: 1

expect:
  success: true
  collisions: 0
