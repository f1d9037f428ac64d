# the paper's icy hill (IV-F, table III, fig. 9): climb a hill whose ice
# grows with height, steering and locking the differentials.
#   build/tcva run configs/icy_hill.yaml        (resumes; an estimated 23 hours of both cores here: about 13 of drives, 10 of training and evaluation)
# `build/tcva config --explain` documents every key and its range.
# What made the lock matter on these hills (docs/results/ablations/README.md):
# fine-grained ice (patch_wavelength 1.5 m, about three track widths) so that
# the wheels of an axle often stand on different ground, a dirt base growing
# to 60 % ice on top, and mu_ice 0.05. The scripted drivers that steer
# straight for the goal need the lock from 0.15 down; the learned planner's
# steering does not at 0.15 (its route always locked minus never locked: -5
# points, within noise) and does at 0.05 (+23), so Table III tests the lock
# only there. Chosen on the train hill (configs/ablations/lock_deficit_dev*.yaml).
name: icy_hill
seed: 1

worlds:
  # 190 x 190 m: a 12 m hill (Gaussian sigma 45 m) with small noise hills,
  # dirt at its base and more ice the higher it gets; trees and large rocks;
  # starts on a ring around the base facing the top, the goal on the top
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
          friction: 0.05     # issue 27: where the lock matters to the learned planner (was 0.15)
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

vehicle:
  no_load_speed: 2.7   # cruises at ~2.5 m/s on firm flat ground

sim:
  physics_rate: 120
  control_rate: 4

camera:
  width: 96
  height: 72
  hfov_deg: 90
  mount: {x: 0.2, z: 0.25, pitch_deg: 10}

collect:
  worlds: [train, test_a]   # the models are tested (fig. 9) on test_a's data; every test hill is driven
  samples: 72000            # per world (the paper: 72,000 train and 36,000 per test hill)
  shard_samples: 1000
  episode_seconds: 60
  exploration:
    steering: {mode: hold, hold_steps: 3}
    throttle: {mode: constant, value: 1.0}
    # the steering data: the expert lock in the background (paper IV-F), with a
    # random lock on about 20 % of the steps so that the steering network sees
    # both values: random_share is the chance per step of a random value held
    # for expert_hold_steps (4), so 4p / (1 + 3p) of the steps, 20 % at p = 0.06
    lock: {mode: expert, expert_hold_steps: 4, random_share: 0.06}

# the lock networks' own data (issue 27): the same kind of episodes with the
# lock a fair coin every step, so that lock and slip are not confounded (the
# expert locks right after a slip)
lock_data:
  samples: 36000            # per collected world
  lock: {mode: random, switch_prob: 0.5}

# the steering network: H = 16 at 4 Hz (4 s, ~10 m), eq. 12's events
model:
  horizon: 16
  hidden: 64
  history: 3             # the last 3 images through the history network (paper IV-F)
  events:
    - {name: collision}
    - {name: stuck}
    - {name: terrain, weight: 0.5}
    - {name: delta_position, weight: 0.5}

# the lock network: H = 2, the traction deficit (the driven axles' undelivered
# share of their demand, which locking lowers on split friction and not on
# uniform ice; docs/physics.md) given steering and lock
lock_model:
  horizon: 2
  hidden: 64
  history: 3             # what the wheels stand on now matters most to the lock
  events: [{name: traction_deficit}]

train:
  world: train
  test_world: test_a
  epochs: 20             # at most: each seed trains until its validation loss stops improving
  patience: 3            # (~80 s an epoch of the steering network, ~35 s of a lock network, on 2 cores)
  batch: 32
  test_samples: 4000     # the per-epoch test curve on a fixed seeded subsample (issue 24); the evaluation reads every test sample

plan:
  # N = 256: the 2-core machine's drive budget, not its per-step limit. `tcva bench plan --config
  # configs/icy_hill.yaml --set plan.cem.samples=N` (hidden 64, H = 16, 2 threads, the machine otherwise
  # idle, 2026-12-25): 6.3 ms a steering plan at N = 256, 20.5 at 1024, 38.8 at 2048 (the off-road
  # experiment's N, within issue 27's 90 ms a step); a drive step with the lock stage, rendering and physics
  # took 10-16 ms at 256, so N = 2048 (~45 ms a step) would make the ~13 hours of this run's drives about 45
  cem: {samples: 256, iterations: 2, elite_fraction: 0.05, init_std: 0.5}
  # eq. 12: predicted progress towards the goal weighted by no-collision, minus collision (stuck counts as one)
  rewards: [{term: hill, event: delta_position, hazards: [collision, stuck]}]
  lock: two_stage    # steering first, then the lock network over H = 2 given the planned steering
  # the lock stage: lock where it lowers the predicted deficit by more than 0.1 a step (not yet tuned)
  lock_stage:
    rewards: [{term: slip, event: traction_deficit}, {term: lock_usage, weight: 0.1}]

experiment:
  models: [no_attention, self_attention, trajectory_attention]
  seeds: [1, 2, 3]
  overlays: 8
  paper: table_III
  fractions: [0.5]
  fraction_seeds: [1, 2, 3]  # fig. 9 with three seeds
  drive_fractions: [0.5]   # table III: the planners of 50 % of the data drive too
  # each planner with its lock network, and the same steering never and always
  # locking (paired by start): what the lock network's choice is worth against
  # either constant rule given the same steering
  model_locks: [policy, off, on]
  lock_networks: each      # the paper's: a lock network per model type, seed and share, on lock_data
  drive_worlds: [train, test_a, test_b, test_c]
  drive_seeds: [1, 2, 3]   # the paired intervals resample these seeds and the shared starts
  world_groups:
    - {name: train, worlds: [train]}
    - {name: test, worlds: [test_a, test_b, test_c]}
  references: [never_lock, always_lock, expert_lock]
  about: >-
    The paper's icy-hill experiment (IV-F): steer up a hill and lock the differentials where the ice needs it,
    with a steering network (H = 16, eq. 12; its data collected with the expert lock, a random lock on 20 % of the
    steps) and a lock network per model (H = 2, the traction deficit, trained on its own data with the lock a fair
    coin every step), both with a history network over the last 3 images,
    planned in two stages, on hills whose ice has friction 0.05 (chosen on the train hill: where the lock matters
    to the learned planner's steering). The train hill trains the models and chooses every epoch; the three test
    hills are only ever measured. At the paper's power where the 2-core machine allows: the 190 m hills, 72,000
    training samples, H = 16 and 2, the 3-image history, three training seeds each trained until its validation
    loss has not improved for 3 epochs (at most 20), fig. 9 with three seeds, 90 closed-loop episodes of 60 s on
    the train hill and on each test hill from shared starts, every planner also driven never and always locking, and
    intervals over seeds and starts. Reduced, and marked so: 36,000 lock-network samples per hill, the test set of
    fig. 9 from one test hill (72,000 samples of test_a; the paper: 36,000 from each), CEM with N = 256 (N = 2048
    plans within 90 ms a step here, but would make the drives about 3.5 times as long).
drive:
  episodes: 90           # per hill, the paper's
  seconds: 60
  frame_strips: 2
