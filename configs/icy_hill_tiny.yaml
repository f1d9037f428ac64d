# the icy-hill experiment at toy size: every stage of configs/icy_hill.yaml
# (worlds, collect, the steering and lock networks with their history network,
# evaluate, two-stage drives at 100 % and 50 % of the data beside the reference
# drivers, a lock-rule and a friction ablation, the report with table III) in
# minutes on two cores. It exercises the code; it does not reproduce table III.
#   build/tcva run configs/icy_hill_tiny.yaml
include: icy_hill.yaml
name: icy_hill_tiny
collect:
  samples: 400
  shard_samples: 200
  episode_seconds: 30
model: {horizon: 4, hidden: 16}
lock_model: {hidden: 16}
lock_data: {samples: 200}
train: {epochs: 1, patience: 0}
plan:
  cem: {samples: 64, iterations: 1}
  lock_stage: {cem: {samples: 16}}
experiment:
  seeds: [1]
  fraction_seeds: [1]
  drive_seeds: [1]
  overlays: 2
  drive_worlds: [train, test_a]
  world_groups:
    - {name: train, worlds: [train]}
    - {name: test, worlds: [test_a]}
  model_locks: [policy, expert, on]
  lock_networks: each      # the paper's lock network per model, as icy_hill.yaml (the test runs shared too)
  friction_sweep: {terrain: ice, values: [0.3]}
drive:
  episodes: 2
  seconds: 6
  frame_strips: 1
  strip_frames: 2
  strip_every: 4
