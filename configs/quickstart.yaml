# quickstart: every stage at toy size, minutes on two cores.
#   build/tcva run configs/quickstart.yaml
# `build/tcva config --explain` documents every key and its range.
name: quickstart
seed: 1

worlds:
  # the paper's toy (IV-C) on its own trail: a 150 m trail of long smooth and rough sections;
  # trees and foliage line the smooth ground, rocky outcrops and open sky the rough
  - name: train
    generate:
      generator: trail
      seed: 13           # used by no reported experiment (toy_swap 7, toy_short 8) and no development pair (21, 31)
      cell: 0.25
      hills: {amplitude: 0.3, wavelength: 40}
      classes:
        - name: smooth
          friction: 0.9
          scenery: forest
          appearance: {color: [0.42, 0.36, 0.27], pattern: noise, scale: 1.5, contrast: 0.15}
        - name: rough
          friction: 0.8
          roughness_amplitude: 0.04
          roughness_wavelength: 0.6
          scenery: rocky
          # cobbles of 0.8 m (0.35 m until issue 23) stay legible 10 m ahead from the mast (docs/attention.md)
          appearance: {color: [0.42, 0.36, 0.27], pattern: cobble, scale: 0.8, contrast: 0.45}
      trail:
        length: 150
        width: 20
        sections: [smooth, rough, smooth]
  # the generalisation twin: the classes trade places, the scenery stays
  - name: test
    from: train
    swap_classes: [1, 0]

vehicle:
  no_load_speed: 7.5   # cruises at ~6.9 m/s on firm ground

sim:
  physics_rate: 120
  control_rate: 6

# the toy camera (docs/attention.md, chosen on development worlds): on a mast
# 0.99 m above the ground, pitched 14 degrees, so that trajectory attention's
# far steps weight feature cells that see only ground (10-11 of 12 steps; the
# landed camera 0.44 m up, pitched 10 degrees, let 3 read ground)
camera:
  width: 96
  height: 72
  hfov_deg: 90
  mount: {x: 0.2, z: 0.8, pitch_deg: 14}

collect:
  samples: 1200          # per world: 200 s of driving at 6 Hz
  shard_samples: 300
  episode_seconds: 30
  exploration:
    steering: {mode: hold, hold_steps: 3}
    throttle: {mode: constant, value: 1.0}

model:
  horizon: 12            # 2 s at 6 Hz, ~14 m at 6.9 m/s
  hidden: 64
  events: [{name: terrain}]

train:
  world: train
  test_world: test
  epochs: 3              # toy size: the quickstart exercises the stages, it does not reproduce table I
  batch: 32

experiment:
  models: [no_attention, self_attention, trajectory_attention]
  seeds: [1]
  overlays: 8
  paper: table_I         # the paper's figures beside ours (a toy-size run does not reproduce them)
  # the closed loop too, at toy size: every model and the random reference drive
  # drive.episodes short episodes in each world, then CEM is tuned (tune.evaluations)
  # and the models drive again with the tuned CEM
  drive_worlds: [train, test]
  drive_seeds: [1]
  references: [random]
  tune: true

# `tcva drive configs/quickstart.yaml --checkpoint runs/quickstart/models/<model>/best`
plan:
  cem: {samples: 2048, iterations: 2, elite_fraction: 0.05, init_std: 0.5}
  # the quickstart models predict the terrain class only (0 smooth, 1 rough): eq. 11 without collisions
  rewards: [{term: offroad, event: terrain, hazards: []}]

drive:
  world: test
  episodes: 2
  seconds: 5

tune:
  world: train
  seeds: [1]
  seconds: 3
  evaluations: 2
  parameters: [{name: samples, lo: 64, hi: 2048}, {name: init_std, lo: 0.1, hi: 1.5}]
