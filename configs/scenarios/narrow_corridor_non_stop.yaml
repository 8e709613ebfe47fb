# Narrow corridor (CoHAN paper, IROS 2021: §IV-B, Figs. 5-6, Table I): a corridor only one agent can
# use at a time. This variant is not in Table I: the human never stops (`conflict_aware` with
# attitude non_stop), so the robot has to give way while the human keeps coming, step aside, let the
# human pass, and then go on. CoHAN enters VelObs and Backoff only for a still
# human; this tests what the policy does for a moving one with no room (narrow_corridor.yaml has
# the paper's waiting human).
#
# Geometry: two 5 m x 6 m and 6 m x 6 m rooms joined by a corridor 9 m long (x 5..14) and 1.1 m wide
# (y 2.45..3.55), the rest of the middle filled by two blocks. 1.1 m holds the robot (0.68 m) or the
# human (0.6 m), never both (1.28 m). The rooms at either end are where an agent can clear the way
# left or right. With the robot at 0.7 m/s and the human at 1.0 m/s the robot reaches the corridor's
# mouth as the human comes through: it retreats about 1 m into its room and to one side and lets him
# pass (cohan: DualBand only, 37 s with this non-stop human; the paper's Table I: 23.5 m path, 48 s). The deep-inside case,
# where the robot has to back off out of the corridor (Backoff), is narrow_corridor_insisting.yaml.
hanav_scenario: 1
name: narrow_corridor_non_stop
description: Robot and a human who never stops meet at a 1.1 m corridor; the robot gives way and lets the human pass.

world:
  geometry:
    bounds: [[0, 0], [20, 6]]
    resolution: 0.05
    boxes:
      - {center: [9.5, 1.225], size: [9.0, 2.45]}   # below the corridor: y 0 .. 2.45
      - {center: [9.5, 4.775], size: [9.0, 2.45]}   # above the corridor: y 3.55 .. 6

robot:
  profile: pr2                  # holonomic, as CoHAN's PR2 (Table I: the same for every pipeline)
  start: [2.0, 3.0, 0.0]
  goal: [18.0, 3.0, 0.0]

humans:
  - id: 1
    model: conflict_aware
    start: [17.0, 3.0, 3.14159]
    goal: [1.0, 3.0, 3.14159]
    speed: 1.0
    params: {attitude: non_stop}

run:
  pipeline: ../pipelines/teb_baseline.yaml
  sim_dt: 0.05
  timeout: 90.0                 # ~23 s unhindered (16 m at 0.7 m/s); the paper's CoHAN took 48 s
  seed: 1
  perception:                   # a tracker with a little noise: repetitions differ
    position_noise: 0.03
    velocity_noise: 0.05

expect:
  success: true
  collisions: 0
  human_reached_goal: [1]
