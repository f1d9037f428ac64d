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
  about: >-
    Ablation of the icy hill's dirt: the main run's networks of training seed 1 (every model, 100 % of the data,
    each with its own lock network) and the reference drivers re-driven in copies of every hill whose dirt has
    friction 0.4 or 0.6 instead of 0.9, 24 episodes of 60 s per hill and value from the main run's starts. The
    networks learned on the configured dirt, so this asks how a fixed planner copes with less grip, not what it
    would learn on it. The train hill chose every epoch; the test hills were only measured.
drive:
  episodes: 24
  frame_strips: 0
