# issue 27's lock on the development hill, before any run at power: does a
# lock network trained on its own randomised data (lock_data) to predict the
# traction deficit lock where locking helps, and does the two-stage planner
# with it beat the same steering network never locking? The train hill only
# (it trains the networks and is the development world; the test hills are
# not driven or collected here), one planner, its lock rules beside the
# scripted drivers, on shared starts.
#   build/tcva run configs/ablations/lock_deficit_dev.yaml
include: ../icy_hill.yaml
name: lock_deficit_dev
# the train hill as it was when this ran: ice friction 0.15
worlds:
  - name: train
    generate:
      generator: hill
      seed: 21
      cell: 0.25
      hills: {amplitude: 0.6, wavelength: 30}
      classes:
        - name: dirt
          friction: 0.9
          roughness_amplitude: 0.01
          appearance: {color: [0.42, 0.33, 0.24], pattern: noise, scale: 1.0, contrast: 0.25}
        - name: ice
          friction: 0.15     # the hills before issue 27 (icy_hill.yaml now: 0.05)
          appearance: {color: [0.80, 0.86, 0.92], pattern: noise, scale: 2.0, contrast: 0.08}
      hill:
        size: 190
        height: 12
        radius: 45
        patch_wavelength: 1.5
        fractions: [1.0, 0.0]       # at the base: dirt
        fractions_top: [0.4, 0.6]   # on top: 60 % ice
        tree_density: 6
        rock_density: 5
        spawn_r_min: 72
        spawn_r_max: 82
  # three test hills: other arrangements of ice, trees, rocks and scenery, other colours
  - name: test_a
    from: train
    reseed: 31
    palette:
      trunk: [0.30, 0.22, 0.16]
      canopy: [0.05, 0.16, 0.09]
      canopy_shape: 2.4
      sky_zenith: [0.45, 0.50, 0.62]
      sky_horizon: [0.86, 0.80, 0.70]
  - name: test_b
    from: train
    reseed: 41
    palette:
      rock: [0.42, 0.30, 0.24]
      foliage: [0.22, 0.30, 0.08]
      outcrop: [0.45, 0.33, 0.26]
      sky_zenith: [0.30, 0.42, 0.70]
  - name: test_c
    from: train
    reseed: 51
    palette:
      trunk: [0.24, 0.20, 0.18]
      canopy: [0.12, 0.22, 0.07]
      canopy_shape: 1.8
      scenery_canopy: [0.10, 0.20, 0.06]
      sky_horizon: [0.75, 0.78, 0.84]
collect:
  worlds: [train]
# the scale it ran at (icy_hill.yaml has since grown to the paper's power)
train:
  test_world: ""
  epochs: 3
  patience: 0
experiment:
  paper: ""
  seeds: [1]
  fraction_seeds: [1]
  drive_seeds: [1]
  models: [trajectory_attention]
  fractions: []
  drive_fractions: []
  overlays: 0
  drive_worlds: [train]
  world_groups: [{name: train, worlds: [train]}]
  model_locks: [policy, off, on]
  references: [never_lock, always_lock, expert_lock]
  about: >-
    A development check of issue 27's lock on the train hill only: the trajectory-attention steering network and
    its own lock network (H = 2, the traction deficit, trained on lock_data, where the lock is a fair coin every
    step), driven two-stage (policy), never locked (off) and always locked (on), beside the scripted drivers, 24
    episodes of 60 s from shared starts. One training seed, 3 epochs, 72,000 steering and 36,000 lock samples. The
    train hill is where the networks were trained and epochs chosen: nothing here measures generalisation.
drive:
  episodes: 24
  frame_strips: 1
