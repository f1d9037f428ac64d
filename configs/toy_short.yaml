# the toy experiment with sections shorter than the horizon (issue 23):
#   build/tcva run configs/toy_short.yaml
# The classes, scenery and swapped twin of configs/toy_swap.yaml, on a 150 m
# trail whose sections are 10-15 m long (drawn from the world's seed), so that
# most 14 m horizons cross a boundary and "the terrain stays the same" stops
# being a good guess: the constant-class oracle falls, and only a model that
# reads the ground along its path can score on the changed steps. 14,000
# samples per world, 6 seeds, the three models. Designed on development worlds
# (scripts/attention_ablation.sh: trail seed 31, another section pattern),
# never on these.
name: toy_short
seed: 1

worlds:
  - name: train
    generate:
      generator: trail
      seed: 8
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
        sections: [smooth, rough]
        section_length: [10, 15]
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
  samples: 14000         # per world, as in the paper
  shard_samples: 1000
  episode_seconds: 30
  exploration:
    steering: {mode: hold, hold_steps: 3}
    throttle: {mode: constant, value: 1.0}   # the paper: throttle constant, steering explored

model:
  horizon: 12            # 2 s at 6 Hz, ~14 m at 6.9 m/s
  hidden: 64
  events: [{name: terrain}]

train:
  world: train
  test_world: test
  epochs: 15
  batch: 32
  test_samples: 2000     # the per-epoch test curve on a fixed seeded subsample (issue 24); the evaluation reads every test sample
  validation_fraction: 0.2

experiment:
  models: [no_attention, self_attention, trajectory_attention]
  seeds: [1, 2, 3, 4, 5, 6]
  overlays: 8
  paper: ""             # not the paper's experiment: its table I is the long-section toy (configs/toy_swap.yaml)
