# the off-road experiment at toy size: every stage of configs/offroad.yaml
# (worlds, collect, train, evaluate, drive with the reference policies, tune,
# the training-set sweep, the report with table II, fig. 6 and the maps) in
# minutes on two cores. It exercises the code; it does not reproduce table II.
#   build/tcva run configs/offroad_tiny.yaml
name: offroad_tiny
seed: 1

worlds:
  # 190 x 190 m of noise hills and patches of three classes of increasing
  # turbulence; trees and rocks to avoid; a wall of trees and rocks along the
  # edge, the world's visible end (crossing its inner side ends the episode as a crash)
  - name: train
    generate:
      generator: patches
      seed: 11
      cell: 0.25
      hills: {amplitude: 1.2, wavelength: 45}
      classes:
        - name: smooth
          friction: 0.9
          appearance: {color: [0.46, 0.40, 0.30], pattern: noise, scale: 1.5, contrast: 0.12}
        - name: bumpy
          friction: 0.85
          roughness_amplitude: 0.035
          roughness_wavelength: 0.7
          appearance: {color: [0.40, 0.33, 0.24], pattern: cobble, scale: 0.5, contrast: 0.35}
        - name: rocky
          friction: 0.8
          roughness_amplitude: 0.11
          roughness_wavelength: 0.9
          appearance: {color: [0.36, 0.35, 0.33], pattern: speckle, scale: 0.35, contrast: 0.55}
      patches:
        size: 60
        patch_wavelength: 30
        tree_density: 14
        rock_density: 10
        foliage_density: 25
        outcrop_density: 3
        scenery_correlation: 0
        border: 4
  # the test world: another layout, other trees (conifers), rock colours and
  # sky; the same classes and physics
  - name: test
    from: train
    reseed: 12
    palette:
      trunk: [0.30, 0.22, 0.16]
      canopy: [0.05, 0.16, 0.09]
      canopy_shape: 2.4
      rock: [0.42, 0.30, 0.24]
      scenery_canopy: [0.05, 0.15, 0.08]
      foliage: [0.22, 0.30, 0.08]
      outcrop: [0.45, 0.33, 0.26]
      sky_zenith: [0.45, 0.50, 0.62]
      sky_horizon: [0.86, 0.80, 0.70]

vehicle:
  no_load_speed: 7.5   # cruises at ~6.9 m/s on firm ground

sim:
  physics_rate: 120
  control_rate: 6
  sensors:
    turbulence_bins: [1.0, 2.4]   # classes 0 (smooth) 1 2 (roughest); chosen on 4,000 train-world samples (report: per-class shares)

camera:
  width: 96
  height: 72
  hfov_deg: 90
  mount: {x: 0.2, z: 0.25, pitch_deg: 10}

collect:
  samples: 600
  shard_samples: 300
  episode_seconds: 30
  exploration:
    steering: {mode: hold, hold_steps: 3}
    throttle: {mode: constant, value: 1.0}

model:
  horizon: 12            # 2 s at 6 Hz, ~14 m at 6.9 m/s
  hidden: 64
  events:
    - {name: turbulence_class}
    - {name: collision, positive_weight: 10}   # rebalanced: collisions are rare (issue 26)
    - {name: delta_position, weight: 0.5}

train:
  world: train
  test_world: test
  epochs: 3
  patience: 1            # early stopping after an epoch without a better validation loss
  batch: 32

experiment:
  models: [no_attention, self_attention, trajectory_attention]
  seeds: [1, 2]
  overlays: 2
  paper: table_II
  # fig. 6: every model retrained on these shares of the training split
  fractions: [0.5]
  fraction_seeds: [1]
  # table II: every model of these seeds drives on these worlds, beside two reference policies
  drive_worlds: [train, test]
  drive_seeds: [1, 2]     # the paired intervals resample seeds and starts
  references: [random, straight]
  tune: true             # NLopt on tune.world, then drive again with the tuned CEM

plan:
  cem: {samples: 128, iterations: 2, elite_fraction: 0.05, init_std: 0.5}
  # eq. 11: predicted turbulence class weighted by no-collision, collision x number of classes
  rewards: [{term: offroad, event: turbulence_class, hazards: [collision]}]

drive:
  episodes: 2
  seconds: 3
  frame_strips: 1

tune:
  world: train
  seeds: [101]
  seconds: 2
  evaluations: 3
  parameters: [{name: init_std, lo: 0.1, hi: 1.2}, {name: elite_fraction, lo: 0.01, hi: 0.2}]
