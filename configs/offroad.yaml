# the paper's off-road experiment (IV-D, table II, fig. 6): plan low-turbulence,
# collision-free paths in closed loop on a train world and a visually distinct
# test world, tune CEM with NLopt on the train world, and sweep the training-set size.
#   build/tcva run configs/offroad.yaml        (resumes; about 10 hours of both cores here, docs/results/offroad/README.md)
# `build/tcva config --explain` documents every key and its range.
name: offroad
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
        size: 190
        patch_wavelength: 30
        tree_density: 14
        rock_density: 10
        foliage_density: 25
        outcrop_density: 3
        scenery_correlation: 0
        border: 5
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
  samples: 60000         # per world: ~2.8 h of driving at 6 Hz
  shard_samples: 1000
  episode_seconds: 30
  exploration:
    steering: {mode: hold, hold_steps: 3}
    throttle: {mode: constant, value: 1.0}

model:
  horizon: 12            # 2 s at 6 Hz, ~14 m at 6.9 m/s
  hidden: 64
  events:
    - {name: turbulence_class}
    - {name: collision, positive_weight: 10}   # rebalanced: crashes are ~3 % of the scored steps; chosen on the train world's validation split (docs/results/offroad/README.md, scripts/collision_weight_check.sh)
    - {name: delta_position, weight: 0.5}

train:
  world: train
  test_world: test
  epochs: 30             # at most: each seed trains until its validation loss stops improving
  patience: 3
  batch: 32
  test_samples: 4000     # the per-epoch test curve on a fixed seeded subsample (issue 24); the evaluation reads every test sample

experiment:
  models: [no_attention, self_attention, trajectory_attention]
  seeds: [1, 2, 3]
  overlays: 8
  paper: table_II
  about: >-
    The paper's off-road experiment (IV-D) at the paper's power on this project's 2-core machine: the 190 m
    worlds, 60,000 + 60,000 samples, H = 12, CEM N = 2048 x 2 iterations; three training seeds, each trained
    until its validation loss has not improved for 3 epochs (at most 30); 90 closed-loop episodes of 30 s per
    world from shared starts for every seed's models and both reference policies, default and tuned CEM;
    fig. 6 with three seeds at 10 %, 25 % and 100 %. The collision loss weighs a crash step 10 times (chosen
    on the train world's validation split). The train world trains the models, chooses every epoch and tunes
    CEM; the visually distinct test world is only ever measured. Table II's intervals are 95 % bootstrap
    intervals over seeds and starts.
  # fig. 6: every model retrained on these shares of the training split
  fractions: [0.1, 0.25]   # and 100 %, the main run (the 2-core machine's budget; the issue suggests 50 % too)
  fraction_seeds: [1, 2, 3]
  # table II: every model of these seeds drives on these worlds, beside two reference policies
  drive_worlds: [train, test]
  drive_seeds: [1, 2, 3]  # table II's intervals resample these seeds and the shared starts
  references: [random, straight]
  tune: true             # NLopt on tune.world, then drive again with the tuned CEM

plan:
  cem: {samples: 2048, iterations: 2, elite_fraction: 0.05, init_std: 0.5}
  # eq. 11: predicted turbulence class weighted by no-collision, collision x number of classes
  rewards: [{term: offroad, event: turbulence_class, hazards: [collision]}]

drive:
  episodes: 90           # the paper's
  seconds: 30
  frame_strips: 2

tune:
  world: train
  seeds: [101, 102, 103]   # not drive's seeds: tuning never sees the table's episodes
  seconds: 15
  evaluations: 6
  parameters: [{name: init_std, lo: 0.1, hi: 1.2}, {name: elite_fraction, lo: 0.01, hi: 0.2}]
