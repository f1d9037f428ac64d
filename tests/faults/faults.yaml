# the fault-injection suite's run (tests/faults/fault_suite.sh): every stage of
# `tcva run` (worlds, collect, inspect, train, evaluate, drive, tune, report)
# at the smallest size that still has several shards, epochs, episodes and
# evaluations for a signal to fall between
include: ../pipelines/data/tiny.yaml
name: faults
collect: {samples: 100, shard_samples: 25}
model:
  events: [{name: terrain}, {name: collision}]
train: {epochs: 3, batch: 8, threads: 1}
experiment:
  models: [trajectory_attention]
  seeds: [1]
  overlays: 0
  drive_worlds: [train]
  drive_seeds: [1]
  references: [straight]
  tune: true
plan:
  cem: {samples: 32, iterations: 1}
  rewards: [{term: offroad, event: terrain, hazards: [collision]}]
drive: {episodes: 2, seconds: 2}
tune:
  world: train
  seeds: [101]
  seconds: 1.5
  evaluations: 3
  parameters: [{name: init_std, lo: 0.1, hi: 1.2}]
