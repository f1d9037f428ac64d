# dirt friction varied (issue 12, §3): the trained models of
# configs/icy_hill.yaml and the reference drivers in copies of every hill
# whose dirt is less grippy. Re-drives only.
# Reduced, as first run: the models of training seed 1, each with its lock
# network, 24 episodes per hill (icy_hill.yaml at full power would be about
# 12 hours of driving here).
#   build/tcva run configs/ablations/dirt_friction.yaml   (after configs/icy_hill.yaml)
include: ../icy_hill.yaml
name: ablation_dirt_friction
experiment:
  models_from: icy_hill
  paper: ""
  drive_fractions: []
  drive_seeds: [1]
  model_locks: [policy]
  friction_sweep: {terrain: dirt, values: [0.4, 0.6]}
drive:
  episodes: 24
  frame_strips: 0
