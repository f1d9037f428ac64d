# the short-section toy at test size: every stage of configs/toy_short.yaml
# (worlds with 10-15 m sections and the swapped twin, collect, train the three
# models, evaluate with the changed-step metric and the boundary-distance
# figure, overlays, the report) in a few minutes on two cores, on a trail seed
# no reported experiment or development pair uses. It exercises the code; it
# does not reproduce table I.
#   build/tcva run configs/toy_short_tiny.yaml
name: toy_short_tiny
seed: 1

worlds:
  - name: train
    generate:
      generator: trail
      seed: 41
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
          appearance: {color: [0.42, 0.36, 0.27], pattern: cobble, scale: 0.8, contrast: 0.45}
      trail:
        length: 60
        width: 20
        sections: [smooth, rough]
        section_length: [10, 15]
  - name: test
    from: train
    swap_classes: [1, 0]

vehicle:
  no_load_speed: 7.5

sim:
  physics_rate: 120
  control_rate: 6

camera:   # the toy camera of configs/toy_short.yaml
  width: 96
  height: 72
  hfov_deg: 90
  mount: {x: 0.2, z: 0.8, pitch_deg: 14}

collect:
  samples: 240
  shard_samples: 120
  episode_seconds: 10
  exploration:
    steering: {mode: hold, hold_steps: 3}
    throttle: {mode: constant, value: 1.0}

model:
  horizon: 12
  hidden: 16
  events: [{name: terrain}]

train:
  world: train
  test_world: test
  epochs: 2
  batch: 16
  test_every: 2          # as toy_short, thinned: epoch 1 leaves its test cells empty (the report skips them)
  test_samples: 100

experiment:
  models: [no_attention, self_attention, trajectory_attention]
  seeds: [1]
  overlays: 2
